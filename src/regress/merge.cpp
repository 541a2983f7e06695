// Merging the shards of a campaign (docs/regress.md "On a Slurm cluster").
#include "bdda/regress/merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bdda/error.h"
#include "bdda/regress/generator.h"
#include "bdda/regress/report.h"

namespace bdda::regress {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json read_json(const fs::path& p) {
  try {
    return json::parse(slurp(p));
  } catch (const json::exception& e) {
    throw InputError(p.string(), 0, 0, std::string("not a JSON document: ") + e.what());
  }
}

Check check_from(const std::string& s, const std::string& file, int line) {
  for (Check c : {Check::kEqual, Check::kPrefix, Check::kHead, Check::kNone})
    if (s == to_string(c)) return c;
  throw InputError(file, line, 0, "unknown check '" + s + "'");
}

Verdict verdict_from(const json& j, const std::string& file, int line) {
  Verdict v;
  v.pass = j.at("pass").get<bool>();
  v.cls = j.at("class").get<std::string>();
  v.expected_cls = j.at("expected_class").get<std::string>();
  v.check = check_from(j.at("check").get<std::string>(), file, line);
  v.samples = j.at("samples").get<std::size_t>();
  v.reference_samples = j.at("golden_samples").get<std::size_t>();
  if (j.at("divergence").is_string()) v.divergence = j.at("divergence").get<std::string>();
  v.seconds = j.at("seconds").get<double>();
  v.detail = j.at("detail").get<std::string>();
  return v;
}

// The shard's folder is its own: files named in its records are relative to DIR/shard-i.
std::string under(const std::string& shard_dir, const json& f) {
  return f.is_string() ? shard_dir + "/" + f.get<std::string>() : std::string();
}

struct Shard {
  bool usable = false;
  json summary;
  std::vector<CaseRecord> records;
};

std::uint64_t share(std::uint64_t count, std::uint64_t i, std::uint64_t n) {
  return count > i ? (count - i + n - 1) / n : 0;
}

}  // namespace

MergeResult merge_shards(const std::string& dir_name, const CoverageJson& coverage_json) {
  const fs::path dir(dir_name);
  if (!fs::is_directory(dir)) throw InputError(dir_name, 0, 0, "not a folder");
  // The campaign: from scripts/regress-slurm's campaign.json, else from the shards' summaries.
  json campaign = json::object();
  if (fs::exists(dir / "campaign.json")) campaign = read_json(dir / "campaign.json");
  std::map<std::uint64_t, json> summaries;
  std::uint64_t shards = campaign.value("shards", std::uint64_t{0});
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.rfind("shard-", 0) != 0) continue;
    const fs::path summary = e.path() / "summary.json";
    if (!fs::exists(summary)) continue;
    json s = read_json(summary);
    const std::string tag = s.at("shard").get<std::string>();
    std::uint64_t i = 0, n = 0;
    if (std::sscanf(tag.c_str(), "%lu/%lu", &i, &n) != 2 || name != fmt::format("shard-{}", i))
      throw InputError(summary.string(), 0, 0,
                       "holds shard '" + tag + "', not the one its folder is named after");
    if (shards == 0) shards = n;
    if (n != shards)
      throw InputError(
          summary.string(), 0, 0,
          fmt::format("shard {} of a {}-shard campaign; this one has {}", tag, n, shards));
    summaries[i] = std::move(s);
  }
  if (shards == 0)
    throw InputError(dir_name, 0, 0,
                     "no shard results (shard-i/summary.json) and no campaign.json");
  // Every shard must be of the same campaign.
  json first = summaries.empty() ? json::object() : summaries.begin()->second;
  const std::uint64_t seed =
      campaign.contains("seed") ? campaign["seed"].get<std::uint64_t>() : first.value("seed", 0ull);
  const std::uint64_t count = campaign.contains("count") ? campaign["count"].get<std::uint64_t>()
                                                         : first.value("count", 0ull);
  for (const auto& [i, s] : summaries) {
    const std::string file = (dir / fmt::format("shard-{}", i) / "summary.json").string();
    if (s.at("seed").get<std::uint64_t>() != seed || s.at("count").get<std::uint64_t>() != count)
      throw InputError(file, 0, 0,
                       fmt::format("seed {} count {}; the campaign is seed {} count {}",
                                   s.at("seed").get<std::uint64_t>(),
                                   s.at("count").get<std::uint64_t>(), seed, count));
    if (s.at("paths") != first.at("paths"))
      throw InputError(file, 0, 0, "ran other paths than shard " + first.at("shard").dump());
  }

  MergeResult result;
  result.shards = shards;
  std::vector<Shard> parts(shards);
  MergedCoverage coverage;
  double wall = 0;
  bool budget_stop = false;
  for (std::uint64_t i = 0; i < shards; ++i) {
    const std::string rel = fmt::format("shard-{}", i);
    const fs::path sd = dir / rel;
    auto problem = [&](const std::string& what) { result.problems.push_back({i, what}); };
    if (!fs::is_directory(sd)) {
      problem("missing: no " + rel + "/ (never ran, or its results are lost)");
      continue;
    }
    if (fs::exists(sd / "exit_code")) {
      const int rc = std::atoi(slurp(sd / "exit_code").c_str());
      if (rc > 1) {
        problem(fmt::format("failed: bdda regress exited {} (see logs/{}.out)", rc, rel));
        continue;
      }
    }
    const auto it = summaries.find(i);
    if (it == summaries.end()) {
      problem("failed: no " + rel + "/summary.json (the shard did not finish)");
      continue;
    }
    const json& s = it->second;
    if (s.value("stopped_by_time_budget", false)) budget_stop = true;
    // Its records: exactly the cases k < count with k mod N = i, each once.
    Shard& part = parts[i];
    std::istringstream lines(slurp(sd / "cases.jsonl"));
    const std::string file = (sd / "cases.jsonl").string();
    std::set<std::uint64_t> seen;
    int n = 0;
    for (std::string line; std::getline(lines, line);) {
      ++n;
      if (line.empty()) continue;
      json j;
      try {
        j = json::parse(line);
      } catch (const json::exception& e) {
        throw InputError(file, n, 0, std::string("not JSON: ") + e.what());
      }
      const std::uint64_t k = j.at("index").get<std::uint64_t>();
      if (j.at("seed").get<std::uint64_t>() != seed || k >= count || !in_shard(k, i, shards))
        throw InputError(file, n, 0,
                         fmt::format("case {} of seed {} is not in shard {}/{} of seed {}, {} "
                                     "cases",
                                     k, j.at("seed").get<std::uint64_t>(), i, shards, seed, count));
      if (!seen.insert(k).second) throw InputError(file, n, 0, fmt::format("case {} twice", k));
      CaseRecord r;
      r.c = generate_case(seed, k);  // a case depends only on (seed, k) (docs/regress.md)
      if (r.c.kind != j.at("kind").get<std::string>())
        throw InputError(file, n, 0,
                         "case " + std::to_string(k) + " is of kind " + j.at("kind").dump() +
                             " here, '" + r.c.kind + "' for this bdda: another version wrote it");
      for (const auto& [path, v] : j.at("paths").items()) r.paths[path] = verdict_from(v, file, n);
      r.case_file = under(rel, j.at("case_file"));
      r.shrunk_file = under(rel, j.at("shrunk_file"));
      part.records.push_back(std::move(r));
    }
    const std::uint64_t expected = share(count, i, shards);
    if (part.records.size() != expected && !s.value("stopped_by_time_budget", false)) {
      problem(fmt::format("incomplete: {} of its {} cases in {}/cases.jsonl", part.records.size(),
                          expected, rel));
      continue;
    }
    if (part.records.size() != expected)
      problem(fmt::format("incomplete: stopped by its time budget after {} of {} cases",
                          part.records.size(), expected));
    part.usable = true;
    part.summary = s;
    wall = std::max(wall, s.value("wall_seconds", 0.0));
    // Coverage: union of addresses, sum of counts.
    std::istringstream pcs(slurp(sd / "coverage" / "firmware_pcs.txt"));
    for (std::string a; pcs >> a;)
      coverage.pcs.insert(static_cast<std::uint32_t>(std::stoul(a, nullptr, 16)));
    if (s.contains("coverage") && s["coverage"].contains("firmware")) coverage.firmware_ran = true;
    if (fs::exists(sd / "coverage" / "protocol.json")) {
      const json p = read_json(sd / "coverage" / "protocol.json");
      if (p.contains("counts"))
        for (const auto& [item, c] : p["counts"].items())
          coverage.protocol[item] += c.get<std::uint64_t>();
    }
  }

  // The merged campaign, in case order.
  std::vector<CaseRecord> records;
  for (auto& part : parts)
    if (part.usable)
      for (auto& r : part.records) records.push_back(std::move(r));
  std::sort(records.begin(), records.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.c.index < b.c.index; });
  CampaignInfo info;
  info.seed = seed;
  info.count = count;
  info.shard = 0;
  info.shards = 1;  // the whole campaign
  for (const auto& p : first.value("paths", json::array())) info.paths.push_back(p);
  info.wall_seconds = wall;  // the shards ran side by side: the longest one
  info.stopped_by_time_budget = budget_stop;
  info.coverage = coverage_json(coverage);

  // Resubmit only the problem shards.
  std::string only;
  for (const auto& p : result.problems) only += (only.empty() ? "" : ",") + std::to_string(p.shard);
  if (!only.empty()) {
    if (campaign.contains("resubmit"))
      result.resubmit = campaign["resubmit"].get<std::string>() + " --only " + only;
    else
      result.resubmit = fmt::format(
          "scripts/regress-slurm --out {} --shards {} --count {} --seed {} --paths {} --only {}",
          dir_name, shards, count, seed, fmt::join(info.paths, ","), only);
  }

  fs::create_directories(dir / "coverage");
  {
    std::ofstream jsonl(dir / "cases.jsonl");
    for (const auto& r : records) jsonl << to_json(r).dump() << "\n";
  }
  json summary = summary_json(info, records);
  json problems = json::array();
  for (const auto& p : result.problems) problems.push_back({{"shard", p.shard}, {"what", p.what}});
  json shard_walls = json::array();
  for (const auto& part : parts)
    shard_walls.push_back(part.usable ? json(part.summary.value("wall_seconds", 0.0))
                                      : json(nullptr));
  summary["merged"] = {
      {"shards", shards},
      {"complete", result.complete()},
      {"problems", problems},
      {"shard_wall_seconds", shard_walls},
      {"resubmit", result.resubmit.empty() ? json(nullptr) : json(result.resubmit)}};
  std::ofstream(dir / "summary.json") << summary.dump(1) << "\n";
  {
    std::ofstream md(dir / "summary.md");
    write_markdown(md, summary, records);
    md << "\n## Shards\n\n" << shards << " shards merged from " << dir_name << "/shard-i.\n";
    if (!result.problems.empty()) {
      md << "\n| shard | problem |\n|---|---|\n";
      for (const auto& p : result.problems) md << "| " << p.shard << " | " << p.what << " |\n";
      md << "\nResubmit only them:\n\n```sh\n" << result.resubmit << "\n```\n";
    }
  }
  {
    report::Document doc = summary_document(summary, records);
    doc.heading(2, "Shards");
    doc.paragraph(fmt::format("{} shards merged from {}/shard-i.", shards, dir_name));
    if (!result.problems.empty()) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& p : result.problems) rows.push_back({std::to_string(p.shard), p.what});
      doc.table({"shard", "problem"}, rows);
      doc.paragraph("Resubmit only them: `" + result.resubmit + "`");
    }
    report::write_html(doc, dir.string(), (dir / "summary.html").string());
  }
  {
    std::ofstream junit(dir / "junit.xml");
    write_junit(junit, info, records);
  }
  {
    std::ofstream pcs(dir / "coverage" / "firmware_pcs.txt");
    for (const auto pc : coverage.pcs) pcs << fmt::format("{:05X}\n", pc);
  }
  std::ofstream(dir / "coverage" / "protocol.json") << info.coverage["protocol"].dump(1) << "\n";

  result.cases = summary["cases"].get<std::uint64_t>();
  result.passes = summary["passes"].get<std::uint64_t>();
  result.failures = summary["failures"].get<std::uint64_t>();
  return result;
}

}  // namespace bdda::regress
