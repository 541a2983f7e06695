// The RTL's error paths (contract §2, §5): rejected blocks, underruns, output-stream overflows;
// each is counted and reported, and the samples before it stay valid.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bdda/error.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/harness.h"

namespace {

using bdda::Point;

constexpr std::uint32_t kUnderrunSeen = 1u << 3;
constexpr std::uint32_t kBlockRejected = 1u << 4;
constexpr std::uint32_t kStreamOverflowSeen = 1u << 6;
constexpr std::uint32_t kDone = 1u << 1;

bdda::Program program_of(const std::vector<Point>& points) {
  bdda::Program program;
  program.points = points;
  return program;
}

bdda::Trace golden(const std::vector<Point>& points, std::int32_t feed, int taps) {
  return bdda::run_buffered_dda(program_of(points), feed, taps);
}

TEST(RtlErrors, BlockOverTheLimitIsRejectedAndTheRestRuns) {
  // 32767 on an axis is within the limit, 32768 is not (in either direction).
  const std::vector<Point> blocks = {{32767, -32767, 5},  {65535, -32767, 5},
                                     {32767, -65535, 5},  {32767 - 32768, -32767, 5},
                                     {32767, 100, 32772}, {0, 0, 0}};
  bdda::rtl::Options options;
  options.feed = 300;
  const auto rtl = bdda::rtl::run_blocks({0, 0, 0}, blocks, options);
  EXPECT_EQ(rtl.rejected_blocks, 4);
  EXPECT_NE(rtl.status & kBlockRejected, 0u);
  EXPECT_NE(rtl.status & kDone, 0u);
  // The accepted blocks alone, as a program: (0,0,0) -> (32767,-32767,5) -> (0,0,0).
  const auto expected = golden({{0, 0, 0}, {32767, -32767, 5}, {0, 0, 0}}, 300, 16);
  EXPECT_EQ(bdda::first_divergence(expected, rtl.trace), "");
}

TEST(RtlErrors, DeltaThatWrapsIn32BitsIsRejected) {
  // -2147483000 - 2147483000 = -4294966000, which is +1296 modulo 2^32: it must not pass.
  const std::vector<Point> blocks = {{-2147483000, 0, 0}, {2147483000 - 100, 0, 0}};
  bdda::rtl::Options options;
  options.feed = 7;
  options.taps = 4;
  const auto rtl = bdda::rtl::run_blocks({2147483000, 0, 0}, blocks, options);
  EXPECT_EQ(rtl.rejected_blocks, 1);
  EXPECT_EQ(rtl.entries, 100);
  const auto expected = golden({{2147483000, 0, 0}, {2147483000 - 100, 0, 0}}, 7, 4);
  EXPECT_EQ(bdda::first_divergence(expected, rtl.trace), "");
  ASSERT_FALSE(rtl.trace.samples.empty());
  EXPECT_EQ(rtl.trace.samples.back().r, (Point{2147483000 - 100, 0, 0}));
}

TEST(RtlErrors, RejectedLastBlockStillEndsTheProgram) {
  const auto rtl = bdda::rtl::run_blocks({0, 0, 0}, {{10, 0, 0}, {10, 50000, 0}}, {});
  EXPECT_EQ(rtl.rejected_blocks, 1);
  ASSERT_FALSE(rtl.trace.samples.empty());
  EXPECT_EQ(rtl.trace.samples.back().r, (Point{10, 0, 0}));
}

TEST(RtlErrors, ProgramsWithoutMotionHaveNoSamples) {
  const auto empty = bdda::rtl::run_blocks({5, 6, 7}, {}, {});
  EXPECT_TRUE(empty.trace.samples.empty());
  EXPECT_NE(empty.status & kDone, 0u);
  const auto still = bdda::rtl::run_blocks({5, 6, 7}, {{5, 6, 7}, {5, 6, 7}}, {});
  EXPECT_TRUE(still.trace.samples.empty());
  EXPECT_EQ(still.entries, 0);
  EXPECT_TRUE(golden({{5, 6, 7}, {5, 6, 7}, {5, 6, 7}}, 400, 16).samples.empty());
}

TEST(RtlErrors, SlowConsumerIsCountedAndChangesNoSample) {
  // The consumer takes a sample on 1 clock in 400 on average: the ISR waits for it.
  const std::vector<Point> points = {{0, 0, 0}, {30000, 20000, 0}, {-1000, 25000, 300}};
  bdda::rtl::Options options;
  options.feed = 250;
  options.taps = 8;
  options.clocks_per_tick = 700;
  options.out_ready_percent = 1;
  const auto rtl = bdda::rtl::run_program(program_of(points), options);
  EXPECT_GT(rtl.stream_overflows, 0);
  EXPECT_NE(rtl.status & kStreamOverflowSeen, 0u);
  EXPECT_EQ(bdda::first_divergence(golden(points, 250, 8), rtl.trace), "");
}

TEST(RtlErrors, UnderrunWhenTheRingIsTooSmall) {
  // N = 256, F = 500: the filter keeps r_raw about 64,000 entries ahead of r, far more than the
  // ring's 8192, so MAIN cannot keep w >= r_raw + F (contract §4 step 1): underruns, reported.
  const std::vector<Point> points = {{0, 0, 0}, {32000, 0, 0}, {32000, 32000, 0}};
  bdda::rtl::Options options;
  options.feed = 500;
  options.taps = 256;
  options.clocks_per_tick = 1200;     // ample for MAIN: the ring, not the period, is the limit
  options.check_ring_budget = false;  // run what the DSP would refuse, to see the underruns
  const auto rtl = bdda::rtl::run_program(program_of(points), options);
  EXPECT_GT(rtl.underruns, 0);
  EXPECT_NE(rtl.status & kUnderrunSeen, 0u);
  // Motion still ends exactly on the last point, and every sample before the first underrun is
  // the golden one: at tick t <= 16, r_raw = 500 t stays below the 8191 entries MAIN may write.
  ASSERT_FALSE(rtl.trace.samples.empty());
  EXPECT_EQ(rtl.trace.samples.back().r, (Point{32000, 32000, 0}));
  const auto expected = golden(points, 500, 256);
  for (std::size_t i = 0; i < 15; ++i) EXPECT_EQ(rtl.trace.samples[i], expected.samples[i]);
}

TEST(RtlHarness, AutoPeriodCoversShortBlocks) {
  // 200 blocks of l = 5 (3-4-0 steps): MAIN costs 200 * 40 clocks for L = 1000 entries, so at
  // F = 100 the period is 128 + 1.25 * 100 * 8000 / 1000 = 1128 clocks.
  std::vector<Point> blocks;
  for (int i = 1; i <= 200; ++i) blocks.push_back({3 * i, 4 * i, 0});
  EXPECT_EQ(bdda::rtl::auto_clocks_per_tick({0, 0, 0}, blocks, 100), 1128u);
  // Long blocks: 2 F + 128.
  EXPECT_EQ(bdda::rtl::auto_clocks_per_tick({0, 0, 0}, {{30000, 0, 0}}, 100), 328u);
  bdda::rtl::Options options;
  options.feed = 100;
  options.taps = 4;
  const auto rtl = bdda::rtl::run_blocks({0, 0, 0}, blocks, options);
  EXPECT_EQ(rtl.clocks_per_tick, 1128u);
  EXPECT_EQ(rtl.underruns, 0);
  EXPECT_EQ(bdda::first_divergence(bdda::golden_of_blocks({0, 0, 0}, blocks, 100, 4), rtl.trace),
            "");
}

TEST(RtlErrors, HarnessRefusesWhatTheRtlCannotTake) {
  bdda::rtl::Options options;
  options.taps = 2048;  // above 2^MAX_TAPS_LOG2 = 1024 (docs/contract.md §5)
  EXPECT_THROW(bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options), bdda::ValidationError);
  options.taps = 3;
  EXPECT_THROW(bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options), bdda::ValidationError);
  options.taps = 16;
  options.feed = 0;
  EXPECT_THROW(bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options), bdda::ValidationError);
}

TEST(RtlErrors, HarnessRefusesAFeedTheRingCannotHoldAndATooShortPeriod) {
  // F (N + 1) / 2 <= B - 1 = 8191 (docs/contract.md §5): at N = 16, F = 963 gives 8185.5 and
  // runs, F = 964 gives 8194 and is refused; at N = 256 the bound is 16382 / 257 = 63.
  EXPECT_TRUE(bdda::limits::within_ring(963, 16));
  EXPECT_FALSE(bdda::limits::within_ring(964, 16));
  EXPECT_TRUE(bdda::limits::within_ring(63, 256));
  EXPECT_FALSE(bdda::limits::within_ring(64, 256));
  bdda::rtl::Options options;
  options.feed = 964;
  try {
    bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options);
    ADD_FAILURE() << "F = 964 at 16 taps ran";
  } catch (const bdda::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("= 8 194 entries needed, the ring holds 8 191"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 963 BLU/tick at 16 taps"), std::string::npos)
        << e.what();
  }
  // A period below F + 16 clocks (the ISR's work of one tick) is refused: 415 at F = 400.
  options.feed = 400;
  options.clocks_per_tick = 415;
  EXPECT_THROW(bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options), bdda::ValidationError);
  options.clocks_per_tick = 416;
  EXPECT_NO_THROW(bdda::rtl::run_blocks({0, 0, 0}, {{1, 0, 0}}, options));
}

TEST(RtlHarness, SkippingIdleClocksChangesNothing) {
  // The same program with every clock evaluated and with the idle clocks skipped: the same
  // samples, the same clock count and the same counters; and most clocks are skipped (long
  // blocks at F = 200 with 1000 clocks per tick: MAIN fills the ring and waits, the ISR works
  // about F + 12 of every 1000 clocks).
  const std::vector<Point> points = {{0, 0, 0}, {30000, 20000, 0}, {-1000, 25000, 300}};
  bdda::rtl::Options options;
  options.feed = 200;
  options.taps = 8;
  options.clocks_per_tick = 1000;
  const auto skipping = bdda::rtl::run_program(program_of(points), options);
  options.skip_idle = false;
  const auto every = bdda::rtl::run_program(program_of(points), options);
  EXPECT_EQ(bdda::first_divergence(every.trace, skipping.trace), "");
  EXPECT_EQ(bdda::first_divergence(golden(points, 200, 8), skipping.trace), "");
  EXPECT_EQ(skipping.clock_cycles, every.clock_cycles);
  EXPECT_EQ(every.evaluated_cycles, every.clock_cycles);
  EXPECT_LT(skipping.evaluated_cycles, skipping.clock_cycles / 2);
  EXPECT_EQ(skipping.entries, every.entries);
  EXPECT_EQ(skipping.underruns, 0);
  EXPECT_EQ(skipping.tick_overruns, 0);
}

TEST(RtlHarness, OneEvalPerClockChangesNothing) {
  // The one-eval harness (Options::one_eval_per_clock) against the previous one (an eval at
  // clk = 0 and one at clk = 1 every clock, idle tested every clock), on both models: the same
  // samples and counters, the same clocks evaluated (idle, a function of the registers, is
  // tested every clock both ways), and eval() called once per evaluated clock instead of twice.
  const std::vector<Point> points = {{0, 0, 0}, {30000, 20000, 0}, {-1000, 25000, 300}};
  for (const auto model : {bdda::rtl::Model::checked, bdda::rtl::Model::fast}) {
    bdda::rtl::Options options;
    options.model = model;
    options.feed = 200;
    options.taps = 8;
    options.clocks_per_tick = 1000;
    const auto one = bdda::rtl::run_program(program_of(points), options);
    options.one_eval_per_clock = false;
    const auto two = bdda::rtl::run_program(program_of(points), options);
    EXPECT_EQ(bdda::first_divergence(two.trace, one.trace), "");
    EXPECT_EQ(bdda::first_divergence(golden(points, 200, 8), one.trace), "");
    EXPECT_EQ(one.clock_cycles, two.clock_cycles);
    EXPECT_EQ(one.entries, two.entries);
    EXPECT_EQ(one.underruns, two.underruns);
    EXPECT_EQ(one.tick_overruns, two.tick_overruns);
    EXPECT_EQ(one.status, two.status);
    EXPECT_GE(two.model_evals, 2 * two.evaluated_cycles);  // and one per skip
    EXPECT_EQ(one.evaluated_cycles, two.evaluated_cycles);
    EXPECT_LT(one.evaluated_cycles, one.clock_cycles / 2);  // idle clocks were skipped
    EXPECT_EQ(one.model_evals, one.evaluated_cycles);
  }
}

}  // namespace
