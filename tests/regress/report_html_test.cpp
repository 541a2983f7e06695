// summary.html and junit.xml of a hand-made campaign: one passing and one failing case, with
// markup characters in the divergence; the escapes are the one helper report::markup_escape.
#include <gtest/gtest.h>

#include <sstream>

#include "bdda/regress/report.h"

namespace bdda::regress {
namespace {

CampaignInfo info() {
  CampaignInfo i;
  i.seed = 5;
  i.count = 2;
  i.paths = {"golden", "rtl"};
  i.wall_seconds = 2;
  i.coverage = {{"firmware",
                 {{"executed", 9}, {"instructions", 10}, {"percent", 90.0}, {"uncovered", {"x"}}}}};
  return i;
}

std::vector<CaseRecord> records() {
  std::vector<CaseRecord> rs(2);
  for (std::uint64_t k = 0; k < 2; ++k) {
    rs[k].c.seed = 5;
    rs[k].c.index = k;
    rs[k].c.kind = "g01";
    for (const char* p : {"golden", "rtl"}) {
      Verdict v;
      v.pass = true;
      v.cls = v.expected_cls = "ok";
      v.seconds = 0.5;
      rs[k].paths[p] = v;
    }
  }
  Verdict& bad = rs[1].paths["rtl"];
  bad.pass = false;
  bad.divergence = "tick 3: x expected <1> & 'got' \"2\"";
  rs[1].case_file = "failures/case-5-1.json";
  rs[1].shrunk_file = "failures/case-5-1.shrunk.json";
  return rs;
}

std::string html() {
  const auto rs = records();
  return report::to_html(summary_document(summary_json(info(), rs), rs), ".");
}

TEST(RegressHtml, VerdictPerPath) {
  const std::string h = html();
  // golden: 2 cases, no failure; rtl: case 1 failed.
  EXPECT_NE(h.find("<td class=\"good\">equal, 2 cases</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td class=\"bad\">FAILED: 1 of 2 cases</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<strong>FAILED</strong>: 2 cases, 1 passed, 1 failed"), std::string::npos);
}

TEST(RegressHtml, FailureWithItsDivergenceEscapedAndItsReplayLinks) {
  const std::string h = html();
  EXPECT_NE(h.find("<td>rtl</td><td class=\"bad\">FAILED: the trace differs, class ok</td>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<td>tick 3: x expected &lt;1&gt; &amp; &#39;got&#39; &quot;2&quot;</td>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<a href=\"failures/case-5-1.json\"><code>failures/case-5-1.json</code></a>"),
            std::string::npos);
  EXPECT_NE(h.find("<a href=\"failures/case-5-1.shrunk.json\">"), std::string::npos);
  // Exactly one failure row: the passing case 0 is not listed.
  EXPECT_EQ(h.find("case-5-0"), std::string::npos);
}

TEST(RegressHtml, CoverageAndMutationTables) {
  const auto rs = records();
  const nlohmann::json m = {{"seed", 5},
                            {"count", 3},
                            {"mutations", 2},
                            {"caught", 1},
                            {"score_percent", 50.0},
                            {"table",
                             {{{"mutation", "MUT_A"},
                               {"caught", true},
                               {"cases_run", 1},
                               {"by_case", "case-5-0"},
                               {"kind", "g01"},
                               {"how", "class ok"}},
                              {{"mutation", "MUT_B"},
                               {"caught", false},
                               {"cases_run", 3},
                               {"by_case", nullptr},
                               {"kind", nullptr},
                               {"how", nullptr}}}}};
  const std::string h = report::to_html(summary_document(summary_json(info(), rs), rs, m), ".");
  EXPECT_NE(h.find("<tr><td>firmware instructions</td><td>9</td><td>10</td><td>90.0</td></tr>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<td>MUT_A</td><td class=\"good\">caught</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td>MUT_B</td><td class=\"bad\">SURVIVED</td>"), std::string::npos);
  EXPECT_NE(h.find("1 of 2 mutations caught (50.0 %)"), std::string::npos);
  // Without mutations.json no mutation section.
  EXPECT_EQ(html().find("Firmware mutations"), std::string::npos);
}

TEST(RegressJunit, UsesTheSharedEscape) {
  std::ostringstream out;
  write_junit(out, info(), records());
  EXPECT_NE(out.str().find("x expected &lt;1&gt; &amp; &#39;got&#39; &quot;2&quot;"),
            std::string::npos)
      << out.str();
}

}  // namespace
}  // namespace bdda::regress
