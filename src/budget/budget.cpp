#include "bdda/budget/budget.h"

#include <algorithm>
#include <cmath>

namespace bdda::budget {

Budget summarize(const Profiler& p, const RunFacts& f) {
  Budget b;
  b.cycles_per_tick = static_cast<std::uint64_t>(std::llround(f.clock_hz * f.dt_ms / 1000.0));
  std::uint64_t isr_sum = 0;
  b.isr_min = UINT32_MAX;
  for (const auto& t : p.ticks()) {
    if (!t.motion) continue;
    ++b.motion_ticks;
    isr_sum += t.isr_cycles;
    b.isr_min = std::min(b.isr_min, t.isr_cycles);
    b.isr_max = std::max(b.isr_max, t.isr_cycles);
  }
  if (b.motion_ticks == 0) b.isr_min = 0;
  b.isr_mean = b.motion_ticks ? static_cast<double>(isr_sum) / b.motion_ticks : 0;
  std::uint64_t block_sum = 0;
  for (auto c : p.block_cycles()) {
    block_sum += c;
    b.block_max = std::max(b.block_max, c);
  }
  b.block_mean = p.block_cycles().empty() ? 0 : static_cast<double>(block_sum) / p.block_cycles().size();
  std::uint64_t steps = 0, loop_cycles = 0;
  for (const auto& l : p.loops())
    if (l.steps) {
      b.loops.push_back(l);
      steps += l.steps;
      loop_cycles += l.cycles;
    }
  b.cycles_per_step = steps ? static_cast<double>(loop_cycles) / steps : 0;
  const double total = static_cast<double>(std::max<std::uint64_t>(1, p.total_cycles()));
  b.share_main = p.cycles(Context::kMain) / total;
  b.share_isr = p.cycles(Context::kTimerIsr) / total;
  b.share_mailbox = p.cycles(Context::kMailboxIsr) / total;
  b.share_idle = p.cycles(Context::kIdle) / total;
  if (f.entries > 0) {
    b.main_cycles_per_blu =
        static_cast<double>(block_sum + loop_cycles + p.main_other_cycles()) / f.entries;
    b.f_cycles = static_cast<std::int32_t>(
        std::floor((static_cast<double>(b.cycles_per_tick) - b.isr_max) / b.main_cycles_per_blu));
  }
  b.f_ring = static_cast<std::int32_t>(2 * (f.ring_entries - 1) / (f.taps + 1));
  b.f_predicted = std::min(b.f_cycles, b.f_ring);
  b.binding = b.f_cycles < b.f_ring ? "cycles" : "ring";
  return b;
}

double feed_m_min(std::int32_t f, double dt_ms) { return f / 1000.0 / (dt_ms / 1000.0) * 60.0 / 1000.0; }

std::int32_t largest_clean_feed(std::int32_t hi, const std::function<bool(std::int32_t)>& clean) {
  if (hi < 1 || !clean(1)) return 0;
  std::int32_t lo = 1;  // clean
  if (clean(hi)) return hi;
  while (hi - lo > 1) {  // invariant: clean(lo), !clean(hi)
    const std::int32_t mid = lo + (hi - lo) / 2;
    (clean(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace bdda::budget
