#include "budget_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "bdda/error.h"

namespace bdda::cli {

namespace iss = sharc::iss;
using nlohmann::json;

namespace {

struct Stats {
  double min = 0, mean = 0, max = 0;
};

Stats stats_of(const std::vector<double>& v, double scale) {
  Stats s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end()) * scale;
  s.max = *std::max_element(v.begin(), v.end()) * scale;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size() * scale;
  return s;
}

Stats isr_of(const json& e) {
  return {e["isr_cycles"]["min"].get<double>(), e["isr_cycles"]["mean"].get<double>(),
          e["isr_cycles"]["max"].get<double>()};
}

// Piecewise linear in the parameter's value through the known points (value, ISR stats).
Stats interpolate(const std::vector<std::pair<double, Stats>>& pts, double v) {
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const auto& [a, sa] = pts[k];
    const auto& [b, sb] = pts[k + 1];
    if (v >= a && v <= b) {
      const double t = b > a ? (v - a) / (b - a) : 0;
      return {sa.min + t * (sb.min - sa.min), sa.mean + t * (sb.mean - sa.mean),
              sa.max + t * (sb.max - sa.max)};
    }
  }
  return pts.back().second;
}

double score(const Stats& p, const Stats& m) {
  return (p.min - m.min) * (p.min - m.min) + (p.mean - m.mean) * (p.mean - m.mean) +
         (p.max - m.max) * (p.max - m.max);
}

json stats_json(const Stats& s) {
  return {{"min", s.min}, {"mean", s.mean}, {"max", s.max}};
}

}  // namespace

json compare_capture(const budget::Capture& capture, const std::string& channel, const json& budget,
                     double clock_hz, double dt_ms, const iss::TimingProfileFile& base,
                     iss::TimingProfileFile& calibrated) {
  std::size_t ch = 0;
  if (!channel.empty()) {
    const auto it = std::find(capture.channels.begin(), capture.channels.end(), channel);
    if (it == capture.channels.end())
      throw ValidationError("--isr-channel " + channel + ": the capture has no such channel");
    ch = std::size_t(it - capture.channels.begin());
  }
  auto p = budget::pulses(capture, ch);
  const Stats predicted = isr_of(budget);
  // The flag (firmware/bdda.asm, BDDA_ISR_FLAG) changes when the instruction that changes it
  // ends: it rises after the ISR's first instruction (the flag's own, which the profiled
  // firmware does not have) and falls at the end of RTI. Before the rise: the entry (rule 9)
  // and the vector's JUMP (1 + rule 2). So the profiler's ISR cycles are
  // width + entry + 1 + abort.
  auto offset = [](const iss::TimingProfile& t) {
    return double(t.interrupt_entry_cycles) + 1.0 + t.branch_abort_cycles;
  };
  // Ticks without motion leave the ISR after a few instructions: only pulses of at least half
  // the predicted shortest ISR count.
  std::vector<double> widths;
  const double shortest = (predicted.min - offset(base.profile)) / 2 / clock_hz;
  for (double w : p.widths)
    if (w >= shortest) widths.push_back(w);
  if (widths.empty())
    throw ValidationError("the capture's channel " + capture.channels[ch] +
                          " has no complete high pulse as long as an ISR with motion");
  const Stats width = stats_of(widths, clock_hz);  // cycles
  auto as_isr = [&](const iss::TimingProfile& t) {
    const double o = offset(t);
    return Stats{width.min + o, width.mean + o, width.max + o};
  };
  const Stats measured = as_isr(base.profile);
  const Stats period = stats_of(p.periods, 1e3);  // ms
  json out = {
      {"channel", capture.channels[ch]},
      {"pulses", widths.size()},
      {"pulses_dropped", p.widths.size() - widths.size()},
      {"flag_width_cycles", stats_json(width)},
      {"isr_cycles_measured", stats_json(measured)},
      {"isr_cycles_predicted", stats_json(predicted)},
      {"isr_difference", stats_json({measured.min - predicted.min, measured.mean - predicted.mean,
                                     measured.max - predicted.max})},
      {"tick_period_ms_measured", p.periods.empty() ? json(nullptr) : stats_json(period)},
      {"tick_period_ms_predicted", dt_ms}};
  // The fit: one guessed parameter at one whole value of its range, the ISR statistics
  // interpolated between the budgets of the sensitivity run; the best against "no change".
  calibrated = base;
  double best = score(predicted, measured);
  json fit = {
      {"parameter", nullptr},
      {"residuals", stats_json({measured.min - predicted.min, measured.mean - predicted.mean,
                                measured.max - predicted.max})}};
  for (const auto& r : budget["sensitivity"]["rules"]) {
    if (r["low"].contains("error") || r["high"].contains("error")) continue;
    std::vector<std::pair<double, Stats>> pts = {
        {r["low"]["value"].get<double>(), isr_of(r["low"])},
        {r["value"].get<double>(), predicted},
        {r["high"]["value"].get<double>(), isr_of(r["high"])}};
    std::sort(pts.begin(), pts.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    const iss::TimingParameter* prm = nullptr;
    for (const auto& q : iss::kTimingParameters)
      if (r["name"] == q.name) prm = &q;
    for (int v = int(pts.front().first); v <= int(pts.back().first); ++v) {
      const Stats s = interpolate(pts, v);
      iss::TimingProfile t = base.profile;
      if (prm) t.*prm->member = uint32_t(v);
      const Stats m = as_isr(t);  // the same pulses, read under this candidate's rules
      const double e = score(s, m);
      if (e < best - 1e-9) {
        best = e;
        fit = {{"parameter", r["name"]},
               {"rule", r["rule"]},
               {"value", v},
               {"was", r["value"]},
               {"isr_cycles_fitted", stats_json(s)},
               {"residuals", stats_json({m.min - s.min, m.mean - s.mean, m.max - s.max})}};
      }
    }
  }
  if (!fit["parameter"].is_null()) {
    for (const auto& prm : iss::kTimingParameters)
      if (fit["parameter"] == prm.name)
        calibrated.profile.*prm.member = fit["value"].get<uint32_t>();
    calibrated.name = "calibrated from a capture";
  }
  out["fit"] = fit;
  return out;
}

void write_comparison(const json& c, std::ostream& md) {
  const auto &m = c["isr_cycles_measured"], &p = c["isr_cycles_predicted"];
  md << "## Calibration against a capture\n\n";
  md << fmt::format(
      "Channel `{}`: {} ISR pulses ({} shorter ones of ticks without motion left out), flag "
      "high {:.1f} / {:.1f} / {:.1f} cycles (min / mean / max); as ISR cycles (+ the entry and the "
      "vector's JUMP):\n\n",
      c["channel"].get<std::string>(), c["pulses"].get<int>(), c["pulses_dropped"].get<int>(),
      c["flag_width_cycles"]["min"].get<double>(), c["flag_width_cycles"]["mean"].get<double>(),
      c["flag_width_cycles"]["max"].get<double>());
  md << "| quantity | measured | predicted |\n|---|---|---|\n";
  md << fmt::format(
      "| ISR cycles min / mean / max | {:.1f} / {:.1f} / {:.1f} | {:.0f} / {:.1f} / "
      "{:.0f} |\n",
      m["min"].get<double>(), m["mean"].get<double>(), m["max"].get<double>(),
      p["min"].get<double>(), p["mean"].get<double>(), p["max"].get<double>());
  if (!c["tick_period_ms_measured"].is_null())
    md << fmt::format("| tick period (ms) min / mean / max | {:.6f} / {:.6f} / {:.6f} | {} |\n",
                      c["tick_period_ms_measured"]["min"].get<double>(),
                      c["tick_period_ms_measured"]["mean"].get<double>(),
                      c["tick_period_ms_measured"]["max"].get<double>(),
                      c["tick_period_ms_predicted"].get<double>());
  const auto& f = c["fit"];
  const auto& r = f["residuals"];
  if (f["parameter"].is_null())
    md << "\nFit: no single guessed parameter explains the capture better than the profile "
          "as it is.";
  else
    md << fmt::format("\nFit: `{}` (rule {}) = {} instead of {}.",
                      f["parameter"].get<std::string>(), f["rule"].get<int>(),
                      f["value"].get<int>(), f["was"].get<int>());
  md << fmt::format(
      " Residuals (measured - fitted ISR cycles) min / mean / max: {:+.1f} / {:+.1f} "
      "/ {:+.1f}. The calibrated profile: `calibrated.json`.\n\n",
      r["min"].get<double>(), r["mean"].get<double>(), r["max"].get<double>());
}

}  // namespace bdda::cli
