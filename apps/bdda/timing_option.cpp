#include "timing_option.h"

#include <fmt/format.h>

namespace bdda::cli {

namespace iss = sharc::iss;

void add_timing_option(CLI::App* sub, std::string& path) {
  sub->add_option("--timing", path,
                  "timing profile (JSON; docs/sharc-timing.md §1b, default "
                  "data/timing/default.json = the built-in rules)");
}

iss::TimingProfileFile timing_profile(const std::string& path) {
  return path.empty() ? iss::TimingProfileFile::defaults() : iss::load_timing_profile(path);
}

nlohmann::json causes_json(const iss::CauseCycles& c) {
  nlohmann::json j = nlohmann::json::object();
  uint64_t total = 0;
  for (int k = 0; k < iss::kCauseCount; ++k) {
    j[iss::cause_name(iss::Cause(k))] = c[k];
    total += c[k];
  }
  j["total"] = total;
  return j;
}

std::string causes_text(const iss::CauseCycles& c) {
  uint64_t total = 0;
  for (auto v : c) total += v;
  std::string out = "cycles by cause:\n";
  for (int k = 0; k < iss::kCauseCount; ++k) {
    if (!c[k]) continue;
    const int rule = iss::cause_rule(iss::Cause(k));
    out += fmt::format("  {:<16} {:>12}  {:6.2f} %  {}\n", iss::cause_name(iss::Cause(k)), c[k],
                       total ? 100.0 * c[k] / total : 0.0,
                       rule ? fmt::format("rule {}", rule) : std::string("(no rule)"));
  }
  return out;
}

}  // namespace bdda::cli
