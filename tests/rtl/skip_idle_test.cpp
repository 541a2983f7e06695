// Skipping idle clocks (Options::skip_idle, docs/fpga.md "Idle clocks are skipped") must be
// invisible: a skipped clock is one at which no register changes, so a run that skips them and a
// run that evaluates every clock see the same handshakes at the same clocks. Each case runs both
// ways and requires every observable to be equal: the samples, the clock of every block
// handshake and of every sample handshake (Result::block_clocks, sample_clocks), the clock
// count, the counters and the status word; and that the run did skip (else it checks nothing).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/harness.h"

namespace {

using bdda::Point;

// The index of the first element where a and b differ, as text ("" when equal).
std::string first_difference(const std::vector<std::uint64_t>& a,
                             const std::vector<std::uint64_t>& b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i] != b[i]) return fmt::format("#{}: {} vs {}", i, a[i], b[i]);
  if (a.size() != b.size()) return fmt::format("{} vs {} entries", a.size(), b.size());
  return "";
}

// Runs the blocks with every clock evaluated and with idle clocks skipped; returns the skipping
// run after checking that it equals the other in everything but the clocks evaluated.
bdda::rtl::Result expect_skipping_invisible(const Point& start, const std::vector<Point>& blocks,
                                            bdda::rtl::Options options) {
  options.skip_idle = false;
  const auto every = bdda::rtl::run_blocks(start, blocks, options);
  options.skip_idle = true;
  const auto skipping = bdda::rtl::run_blocks(start, blocks, options);
  EXPECT_EQ(every.evaluated_cycles, every.clock_cycles);
  EXPECT_LT(skipping.evaluated_cycles, every.evaluated_cycles);  // clocks were skipped
  EXPECT_EQ(skipping.clock_cycles, every.clock_cycles);
  EXPECT_EQ(first_difference(every.block_clocks, skipping.block_clocks), "");
  EXPECT_EQ(first_difference(every.sample_clocks, skipping.sample_clocks), "");
  EXPECT_EQ(bdda::first_divergence(every.trace, skipping.trace), "");
  EXPECT_EQ(skipping.entries, every.entries);
  EXPECT_EQ(skipping.underruns, every.underruns);
  EXPECT_EQ(skipping.rejected_blocks, every.rejected_blocks);
  EXPECT_EQ(skipping.tick_overruns, every.tick_overruns);
  EXPECT_EQ(skipping.stream_overflows, every.stream_overflows);
  EXPECT_EQ(skipping.status, every.status);
  // One handshake per beat (P0 and each block) and per sample. P0 is on offer from clock 0 and
  // the segment processor waits for it after reset (blk_ready in S_START, bdda_segment.v), so
  // it is taken at clock 0; which is why the harness's skip test `!block_taken` already keeps
  // clock 0 (the cycle_start clock) from being skipped.
  EXPECT_EQ(every.block_clocks.size(), blocks.size() + 1);
  if (!every.block_clocks.empty()) {
    EXPECT_EQ(every.block_clocks.front(), 0u);
  }
  EXPECT_EQ(every.sample_clocks.size(), every.trace.samples.size());
  return skipping;
}

TEST(RtlSkipIdle, ShortBlocksWithAFullRing) {
  // 4000 blocks of 1 to 5 entries at F = 20 and 2000 clocks per tick: MAIN (about 40 clocks a
  // block) fills the ring, then refills the 20 entries a tick frees in a few blocks and stops on
  // a full ring. When the DDA ends a segment just as the ring is full, it takes the next one and
  // the segment processor takes the next block at a clock where nothing else moves: an idle
  // clock with a block handshake, which a skip must not jump over. (Blocks of 5 entries each
  // did not: the ring fills at consumed + 8191, every v is a multiple of 5, 8191 is not.)
  std::vector<Point> blocks;
  Point p = {0, 0, 0};
  for (int i = 1; i <= 4000; ++i) {
    p[0] += 1 + i % 4;
    p[1] += i % 3;
    blocks.push_back(p);
  }
  bdda::rtl::Options options;
  options.feed = 20;
  options.taps = 4;
  options.clocks_per_tick = 2000;
  const auto r = expect_skipping_invisible({0, 0, 0}, blocks, options);
  EXPECT_EQ(bdda::first_divergence(bdda::golden_of_blocks({0, 0, 0}, blocks, 20, 4), r.trace), "");
}

TEST(RtlSkipIdle, SingleStepBlocksOnAFullRing) {
  // One long block fills the ring (8100 entries in about as many clocks, while the ISR takes
  // F = 3 a tick), then 3000 blocks of one entry each (steps (1, 0, 0) and (1, 1, 0):
  // round(sqrt(s)) = 1): MAIN (about 40 clocks a block) tops the ring up and then takes about
  // 3 blocks a tick, ending segments on a full ring (see ShortBlocksWithAFullRing).
  std::vector<Point> blocks = {{8100, 0, 0}};
  for (int i = 1; i <= 3000; ++i) blocks.push_back({8100 + i, i / 2, 0});
  bdda::rtl::Options options;
  options.feed = 3;
  options.taps = 2;
  options.clocks_per_tick = 300;
  const auto r = expect_skipping_invisible({0, 0, 0}, blocks, options);
  EXPECT_EQ(bdda::first_divergence(bdda::golden_of_blocks({0, 0, 0}, blocks, 3, 2), r.trace), "");
}

TEST(RtlSkipIdle, PaperCase) {
  // The benchmark's run (bench/rtl/rtl_bench.cpp, BM_RtlPaperCase): F = 400, N = 16, 928 clocks
  // per tick.
  const bdda::BlockPlan plan = bdda::plan_blocks(bdda::segment_part(bdda::paper_part(), 4e-4));
  bdda::rtl::Options options;
  options.clocks_per_tick = 928;
  const auto r = expect_skipping_invisible(plan.start, plan.blocks, options);
  EXPECT_EQ(r.trace.samples.size(), 3176u);
}

}  // namespace
