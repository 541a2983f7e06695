// The campaign as a report Document, for summary.html (docs/regress.md "Outputs"): the same
// Document the paper report uses, so the page is self-contained and escaped the same way.
#include <fmt/format.h>

#include "bdda/regress/report.h"

namespace bdda::regress {

namespace {

std::string link(const std::string& file) {
  return file.empty() ? "-" : fmt::format("[`{}`]({})", file, file);
}

// "equal, N cases" (good) or "FAILED: k of N cases" (bad), as verdict_class() reads them.
std::string path_verdict(std::uint64_t cases, std::uint64_t failures) {
  if (failures == 0) return fmt::format("equal, {} case{}", cases, cases == 1 ? "" : "s");
  return fmt::format("FAILED: {} of {} case{}", failures, cases, cases == 1 ? "" : "s");
}

void add_paths(report::Document& doc, const nlohmann::json& s) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& [path, p] : s["per_path"].items())
    rows.push_back(
        {path, path_verdict(p["cases"].get<std::uint64_t>(), p["failures"].get<std::uint64_t>()),
         std::to_string(p["cases"].get<std::uint64_t>()),
         std::to_string(p["passes"].get<std::uint64_t>()),
         std::to_string(p["failures"].get<std::uint64_t>()),
         fmt::format("{:.1f}", p["seconds"].get<double>()),
         fmt::format("{:.2f}", p["cases_per_second"].get<double>())});
  doc.heading(2, "Verdict per path");
  doc.table({"path", "verdict", "cases", "passes", "failures", "seconds", "cases/s"}, rows, 1);
}

void add_failures(report::Document& doc, const std::vector<CaseRecord>& records) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : records)
    for (const auto& [path, v] : r.paths) {
      if (v.pass) continue;
      // A path fails by its class (docs/regress.md "Comparison") or, in the expected class,
      // by its trace.
      const std::string verdict = v.cls == v.expected_cls
                                      ? "FAILED: the trace differs, class " + v.cls
                                      : "FAILED: class " + v.cls + ", expected " + v.expected_cls;
      rows.push_back({r.c.name(), r.c.kind, path, verdict,
                      v.divergence.empty() ? "-" : v.divergence, link(r.case_file),
                      link(r.shrunk_file)});
    }
  if (rows.empty()) return;
  doc.heading(2, "Failures");
  doc.paragraph(
      "Replay a saved case with `bdda regress --replay FILE` (paths relative to this folder).");
  doc.table({"case", "kind", "path", "verdict", "first divergence", "case file", "shrunk case"},
            rows, 3);
}

void add_coverage(report::Document& doc, const nlohmann::json& cov) {
  if (cov.empty() || !(cov.contains("firmware") || cov.contains("protocol"))) return;
  std::vector<std::vector<std::string>> rows;
  if (cov.contains("firmware"))
    rows.push_back({"firmware instructions",
                    std::to_string(cov["firmware"]["executed"].get<std::uint64_t>()),
                    std::to_string(cov["firmware"]["instructions"].get<std::uint64_t>()),
                    fmt::format("{:.1f}", cov["firmware"]["percent"].get<double>())});
  if (cov.contains("protocol"))
    rows.push_back({"DPRAM protocol commands and error codes",
                    std::to_string(cov["protocol"]["covered"].get<std::uint64_t>()),
                    std::to_string(cov["protocol"]["items"].get<std::uint64_t>()),
                    fmt::format("{:.1f}", cov["protocol"]["percent"].get<double>())});
  doc.heading(2, "Coverage");
  doc.table({"what", "covered", "of", "%"}, rows);
  if (cov.contains("firmware") && !cov["firmware"]["uncovered"].empty()) {
    std::vector<std::string> items;
    for (const auto& u : cov["firmware"]["uncovered"])
      items.push_back("`" + u.get<std::string>() + "`");
    doc.paragraph("Uncovered firmware instructions:");
    doc.list(items);
  }
}

}  // namespace

void add_mutations(report::Document& doc, const nlohmann::json& m) {
  if (!m.is_object() || !m.contains("table")) return;
  std::vector<std::vector<std::string>> rows;
  for (const auto& t : m["table"]) {
    const bool caught = t.value("caught", false);
    rows.push_back(
        {t.value("mutation", ""), caught ? "caught" : "SURVIVED",
         std::to_string(t.value("cases_run", 0)), caught ? t["by_case"].get<std::string>() : "-",
         caught ? t["kind"].get<std::string>() : "-", caught ? t["how"].get<std::string>() : "-"});
  }
  doc.heading(2, "Firmware mutations");
  doc.paragraph(fmt::format("{} of {} mutations caught ({:.1f} %), seed {}, up to {} cases each.",
                            m.value("caught", 0), m.value("mutations", 0),
                            m.value("score_percent", 0.0), m.value("seed", 0),
                            m.value("count", 0)));
  doc.table({"mutation", "verdict", "cases run", "caught by", "kind", "how"}, rows, 1);
}

report::Document summary_document(const nlohmann::json& s, const std::vector<CaseRecord>& records,
                                  const nlohmann::json& mutations) {
  report::Document doc(fmt::format("bdda regress: seed {}, shard {}",
                                   s["seed"].get<std::uint64_t>(), s["shard"].get<std::string>()));
  const auto failures = s["failures"].get<std::uint64_t>();
  doc.paragraph(
      fmt::format("**{}**: {} cases, {} passed, {} failed in {:.1f} s ({:.2f} cases/s){}.",
                  failures == 0 ? "PASSED" : "FAILED", s["cases"].get<std::uint64_t>(),
                  s["passes"].get<std::uint64_t>(), failures, s["wall_seconds"].get<double>(),
                  s["cases_per_second"].get<double>(),
                  s["stopped_by_time_budget"].get<bool>() ? "; stopped by the time budget" : ""));
  add_paths(doc, s);
  add_failures(doc, records);
  add_coverage(doc, s["coverage"]);
  add_mutations(doc, mutations);
  return doc;
}

}  // namespace bdda::regress
