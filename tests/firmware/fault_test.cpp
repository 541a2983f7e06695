// Bad input and faults (issue: firmware): an oversize block, a malformed block stream, a host
// that stops draining samples, a feed above the budget. The firmware reports the documented
// error code, the host shows it, the trace up to the fault equals the golden trace, and
// nothing hangs.
#include <gtest/gtest.h>

#include "bdda/sharc/assembler.h"
#include "firmware_run.h"

namespace bdda::sc {
namespace {

using fwtest::golden;

// A zigzag of `n` blocks of about 1000 BLU.
MotionProgram zigzag(int n) {
  MotionProgram p;
  p.start = Point3{0, 0, 0};
  for (int i = 1; i <= n; ++i) p.blocks.push_back(Point3{1000 * i, (i % 2) * 300, (i % 3) * 7});
  return p;
}

// True when `trace` is a prefix of `expected`.
::testing::AssertionResult is_prefix(const std::vector<HostSample>& trace, const Trace& expected) {
  if (trace.size() > expected.samples.size())
    return ::testing::AssertionFailure()
           << trace.size() << " samples, golden has " << expected.samples.size();
  return fwtest::same_trace(fwtest::prefix(expected, trace.size()), trace);
}

BoardRun run(const MotionProgram& p, const BoardConfig& config = {}) {
  return fwtest::run_firmware(p, config, sc_core::sc_time(10, sc_core::SC_SEC));
}

TEST(FirmwareFaults, OversizeBlockIsRejectedWithItsIndex) {
  MotionProgram p = zigzag(40);
  p.blocks[30] = Point3{p.blocks[29].x + 40000, 0, 0};  // |dx| = 40000 > 32767
  const BoardRun r = run(p);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_status, DP_ST_ERROR);
  EXPECT_EQ(r.host.dsp_error, DP_E_BLOCK_OVERSIZE);
  EXPECT_EQ(r.host.dsp_error_arg, 30);
  EXPECT_TRUE(r.dsp_error.empty()) << r.dsp_error;
  EXPECT_GT(r.samples.size(), 10u);  // motion had begun: MAIN runs up to B - 1 entries ahead
  EXPECT_TRUE(is_prefix(r.samples, golden(p, 30)));
}

TEST(FirmwareFaults, MalformedBlockStreamIsRejected) {
  MotionProgram p = zigzag(400);
  BoardConfig c;
  c.host.corrupt_block_counter_after = 200;
  const BoardRun r = run(p, c);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_error, DP_E_BLOCK_STREAM);
  EXPECT_TRUE(is_prefix(r.samples, golden(p, 400)));
}

// The host announces 10 blocks and sends 20 (docs/dpram-protocol.md: "more blocks than
// DP_PAR_NBLOCKS"): after block 10 MAIN finds an 11th in the ring and reports the stream,
// with the number of blocks consumed as the argument.
TEST(FirmwareFaults, MoreBlocksThanAnnouncedBreakTheStream) {
  MotionProgram p = zigzag(20);
  BoardConfig c;
  c.host.announce_blocks = 10;
  const BoardRun r = run(p, c);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_error, DP_E_BLOCK_STREAM);
  EXPECT_EQ(r.host.dsp_error_arg, 10);
  EXPECT_TRUE(is_prefix(r.samples, golden(p, 10)));
}

TEST(FirmwareFaults, HostThatStopsDrainingOverflowsTheSampleRing) {
  MotionProgram p = zigzag(200);
  BoardConfig c;
  c.host.stop_draining_after = 10;
  const BoardRun r = run(p, c);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_error, DP_E_SAMPLE_OVERFLOW);
  // The DSP posted a full ring (256 slots) and stopped at the next sample.
  EXPECT_EQ(r.host.dsp_ticks, 256u + 10u);
  ASSERT_EQ(r.samples.size(), 10u);
  EXPECT_TRUE(is_prefix(r.samples, golden(p, 200)));
}

// F (N + 1) / 2 must not exceed B - 1 = 8191: at N = 16, F = 963 is the largest feed.
TEST(FirmwareFaults, FeedAboveTheRingBudgetIsRefused) {
  MotionProgram p = zigzag(20);
  p.feed = 964;
  const BoardRun r = run(p);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_error, DP_E_FEED_BUDGET);
  EXPECT_TRUE(r.samples.empty());
}

TEST(FirmwareFaults, FeedAtTheRingBudgetRunsClean) {
  MotionProgram p = zigzag(60);
  p.feed = 963;
  const BoardRun r = run(p);
  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  EXPECT_EQ(r.host.underruns, 0u);
  const Trace g = golden(p, 60);
  EXPECT_EQ(r.samples.size(), g.samples.size());
  EXPECT_TRUE(is_prefix(r.samples, g));
}

// The argument of a parameter error is 0 (dpram-protocol.md: the argument is for block errors),
// even when the words read before the check were not: here NBLOCKS_HI = 1.
TEST(FirmwareFaults, TooManyTapsIsAParameterError) {
  MotionProgram p = zigzag(5);
  p.taps_log2 = DP_TAPS_LOG2_MAX + 1;
  BoardConfig c;
  c.host.announce_blocks = 0x10005;
  const BoardRun r = run(p, c);
  EXPECT_EQ(r.host.dsp_error, DP_E_PARAM);
  EXPECT_EQ(r.host.dsp_error_arg, 0);
  EXPECT_TRUE(r.samples.empty());
}

// docs/faults.md "stack overflow": the firmware assembled with a fault switch overflows a stack
// in the timer ISR once 3 samples are made; SOVFI's handler stops the motion with
// DP_E_STACK_OVERFLOW and STKY bits 16-31 as the argument (PCFL is bit 21, LSOV bit 25: sharc.md
// §6.2), the 3 samples before are golden.
void expect_stack_overflow(const char* fault, unsigned stky_bit) {
  sharc::AssembleOptions options;
  options.include_dirs = {BDDA_FIRMWARE_SOURCE_DIR};
  options.defines = {{fault, "1"}};
  const auto image = sharc::assemble_file(BDDA_FIRMWARE_SOURCE_DIR "/bdda.asm", options).image;
  const MotionProgram p = zigzag(20);
  const BoardRun r = fwtest::run_firmware(p, {}, sc_core::sc_time(10, sc_core::SC_SEC), &image);
  EXPECT_EQ(r.host.stop, HostStop::dsp_error) << r.host.detail;
  EXPECT_EQ(r.host.dsp_status, DP_ST_ERROR);
  EXPECT_EQ(r.host.dsp_error, DP_E_STACK_OVERFLOW);
  EXPECT_TRUE(r.host.dsp_error_arg & (1u << (stky_bit - 16))) << r.host.dsp_error_arg;
  EXPECT_TRUE(r.dsp_error.empty()) << r.dsp_error;
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_TRUE(is_prefix(r.samples, golden(p)));
}

TEST(FirmwareFaults, PcStackOverflowStopsTheMotionWithItsError) {
  expect_stack_overflow("FAULT_PC_STACK_OVERFLOW", 21);
}

TEST(FirmwareFaults, LoopStackOverflowStopsTheMotionWithItsError) {
  expect_stack_overflow("FAULT_LOOP_STACK_OVERFLOW", 25);
}

}  // namespace
}  // namespace bdda::sc
