#include "bdda/budget/budget.h"

#include <algorithm>
#include <cmath>

#include "bdda/golden/feed_filter.h"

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

bool fluid_runs_clean(const FluidModel& m, std::int32_t feed) {
  FeedFilter filter(feed, m.taps);
  std::int64_t total = 0;
  for (auto l : m.lengths) total += l;
  std::int64_t written = 0;  // w
  std::size_t block = 0;
  double done_in_block = -1;  // < 0: the block's overhead is not paid yet
  bool moving = false;
  const double main_budget = static_cast<double>(m.cycles_per_tick) - m.isr_cycles;
  // Each loop iteration is one tick: the ISR, then MAIN for the rest of the tick.
  for (std::int64_t tick = 0; tick < 100000000; ++tick) {
    const bool end = block == m.lengths.size();
    if (!moving && (end || written >= m.ring_entries / 2)) moving = true;
    if (moving) {
      if (filter.tick(written, end, total).underrun) return false;
      if (filter.finished(total)) return true;
    }
    double cycles = main_budget;
    while (block < m.lengths.size() && cycles > 0) {
      if (done_in_block < 0) {
        cycles -= m.block_cycles + m.chunk_cycles;
        done_in_block = 0;
        if (m.lengths[block] == 0) {  // no motion: the block costs its processing only
          ++block;
          done_in_block = -1;
          continue;
        }
        if (cycles < 0) break;
      }
      const double left = m.lengths[block] - done_in_block;
      const double room = static_cast<double>(filter.r() + m.ring_entries - 1 - written);
      const double steps = std::min({left, room, std::floor(cycles / m.step_cycles[block])});
      if (steps <= 0) break;  // the ring is full or the tick is used up
      cycles -= steps * m.step_cycles[block];
      done_in_block += steps;
      written += static_cast<std::int64_t>(steps);
      if (done_in_block >= m.lengths[block]) {
        ++block;
        done_in_block = -1;
      }
    }
  }
  return false;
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
