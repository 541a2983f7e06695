#include "bdda/regress/report.h"

#include <fmt/format.h>

#include "bdda/report/document.h"

namespace bdda::regress {

bool CaseRecord::pass() const {
  for (const auto& [name, v] : paths)
    if (!v.pass) return false;
  return true;
}

nlohmann::json to_json(const CaseRecord& r) {
  nlohmann::json paths = nlohmann::json::object();
  for (const auto& [name, v] : r.paths) paths[name] = to_json(v);
  const Case& c = r.c;
  nlohmann::json params = {{"feed", c.feed},
                           {"taps", c.taps},
                           {"dt_ms", c.dt_ms},
                           {"du", c.du},
                           {"dsp_clock_mhz", c.board.dsp_clock_mhz},
                           {"quantum_cycles", c.board.quantum_cycles},
                           {"wait_states", c.board.wait_states},
                           {"dpram_access_ns", c.board.dpram_access_ns},
                           {"isa_access_ns", c.board.isa_access_ns},
                           {"use_interrupt", c.board.use_interrupt},
                           {"poll_us", c.board.poll_us},
                           {"fpga_clock_mhz", c.fpga_clock_mhz}};
  auto file = [](const std::string& f) {
    return f.empty() ? nlohmann::json(nullptr) : nlohmann::json(f);
  };
  return {{"seed", c.seed},
          {"index", c.index},
          {"kind", c.kind},
          {"pass", r.pass()},
          {"params", params},
          {"paths", paths},
          {"case_file", file(r.case_file)},
          {"shrunk_file", file(r.shrunk_file)}};
}

nlohmann::json summary_json(const CampaignInfo& info, const std::vector<CaseRecord>& records) {
  nlohmann::json per_path = nlohmann::json::object();
  for (const auto& path : info.paths) {
    std::uint64_t cases = 0, passes = 0;
    double seconds = 0;
    for (const auto& r : records) {
      const auto it = r.paths.find(path);
      if (it == r.paths.end()) continue;
      ++cases;
      passes += it->second.pass ? 1 : 0;
      seconds += it->second.seconds;
    }
    per_path[path] = {{"cases", cases},
                      {"passes", passes},
                      {"failures", cases - passes},
                      {"seconds", seconds},
                      {"cases_per_second", seconds > 0 ? cases / seconds : 0.0}};
  }
  std::uint64_t passes = 0;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& r : records) {
    if (r.pass())
      ++passes;
    else
      failed.push_back(r.c.index);
  }
  const double n = static_cast<double>(records.size());
  return {{"seed", info.seed},
          {"count", info.count},
          {"shard", fmt::format("{}/{}", info.shard, info.shards)},
          {"paths", info.paths},
          {"cases", records.size()},
          {"passes", passes},
          {"failures", records.size() - passes},
          {"wall_seconds", info.wall_seconds},
          {"cases_per_second", info.wall_seconds > 0 ? n / info.wall_seconds : 0.0},
          {"stopped_by_time_budget", info.stopped_by_time_budget},
          {"per_path", per_path},
          {"failed_cases", failed},
          {"coverage", info.coverage}};
}

void write_markdown(std::ostream& out, const nlohmann::json& s,
                    const std::vector<CaseRecord>& records) {
  out << "# bdda regress: seed " << s["seed"] << ", shard " << s["shard"].get<std::string>()
      << "\n\n"
      << s["cases"] << " cases, " << s["passes"] << " passed, " << s["failures"] << " failed in "
      << fmt::format("{:.1f}", s["wall_seconds"].get<double>()) << " s ("
      << fmt::format("{:.2f}", s["cases_per_second"].get<double>()) << " cases/s)"
      << (s["stopped_by_time_budget"].get<bool>() ? "; stopped by the time budget" : "")
      << "\n\n| path | cases | passes | failures | seconds | cases/s "
         "|\n|---|---|---|---|---|---|\n";
  for (const auto& [path, p] : s["per_path"].items())
    out << "| " << path << " | " << p["cases"] << " | " << p["passes"] << " | " << p["failures"]
        << " | " << fmt::format("{:.1f}", p["seconds"].get<double>()) << " | "
        << fmt::format("{:.2f}", p["cases_per_second"].get<double>()) << " |\n";
  bool header = false;
  for (const auto& r : records) {
    for (const auto& [path, v] : r.paths) {
      if (v.pass) continue;
      if (!header) {
        out << "\n## Failures\n\n| case | kind | path | class (expected) | first divergence | file "
               "|\n"
               "|---|---|---|---|---|---|\n";
        header = true;
      }
      out << "| " << r.c.name() << " | " << r.c.kind << " | " << path << " | " << v.cls << " ("
          << v.expected_cls << ") | " << (v.divergence.empty() ? "-" : v.divergence) << " | "
          << (r.case_file.empty() ? "-" : r.case_file) << " |\n";
    }
  }
  const auto& cov = s["coverage"];
  if (!cov.empty()) {
    out << "\n## Coverage\n\n";
    if (cov.contains("firmware"))
      out << "- firmware instructions: " << cov["firmware"]["executed"] << " of "
          << cov["firmware"]["instructions"] << " ("
          << fmt::format("{:.1f}", cov["firmware"]["percent"].get<double>()) << " %)\n";
    if (cov.contains("protocol"))
      out << "- DPRAM protocol: " << cov["protocol"]["covered"] << " of "
          << cov["protocol"]["items"] << " commands and error codes ("
          << fmt::format("{:.1f}", cov["protocol"]["percent"].get<double>()) << " %)\n";
    if (cov.contains("firmware") && !cov["firmware"]["uncovered"].empty()) {
      out << "\nUncovered firmware instructions:\n\n```\n";
      for (const auto& u : cov["firmware"]["uncovered"]) out << u.get<std::string>() << "\n";
      out << "```\n";
    }
  }
}

void write_junit(std::ostream& out, const CampaignInfo& info,
                 const std::vector<CaseRecord>& records) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"bdda regress\">\n";
  for (const auto& path : info.paths) {
    std::size_t tests = 0, failures = 0;
    double seconds = 0;
    for (const auto& r : records) {
      const auto it = r.paths.find(path);
      if (it == r.paths.end()) continue;
      ++tests;
      failures += it->second.pass ? 0 : 1;
      seconds += it->second.seconds;
    }
    out << fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" time=\"{:.3f}\">\n",
                       path, tests, failures, seconds);
    for (const auto& r : records) {
      const auto it = r.paths.find(path);
      if (it == r.paths.end()) continue;
      const Verdict& v = it->second;
      out << fmt::format("    <testcase classname=\"regress.{}\" name=\"{}\" time=\"{:.3f}\"", path,
                         r.c.name(), v.seconds);
      if (v.pass) {
        out << "/>\n";
        continue;
      }
      const std::string message = "class " + v.cls + " (expected " + v.expected_cls + ")" +
                                  (v.divergence.empty() ? "" : "; " + v.divergence);
      out << ">\n      <failure message=\"" << report::markup_escape(message) << "\">"
          << report::markup_escape(
                 r.c.kind + ": " + v.detail +
                 (r.case_file.empty() ? "" : "; replay: bdda regress --replay " + r.case_file))
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

}  // namespace bdda::regress
