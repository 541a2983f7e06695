// The host model against the C++ fake DSP (fake_dsp.h) through a real IDT7024 and timer.
// Expected traces are derived from the fake's documented behaviour: one sample per consumed
// block, at the block's end point, with v = F, tick numbers 1, 2, 3, ...
#include <gtest/gtest.h>

#include <vector>

#include "dpram_protocol.h"
#include "host/host.h"
#include "host_bench.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace bdda::sc::test {
namespace {

MotionProgram line_program(unsigned blocks, int32_t step = 100) {
  MotionProgram p;
  p.start = Point3{-5, 7, 0};
  for (unsigned i = 1; i <= blocks; ++i) {
    p.blocks.push_back(Point3{-5 + step * static_cast<int32_t>(i), 7 - static_cast<int32_t>(i),
                              static_cast<int32_t>(i % 3)});
  }
  return p;
}

std::vector<HostSample> expected_trace(const MotionProgram& p, size_t count, int32_t v) {
  std::vector<HostSample> t;
  for (size_t i = 0; i < count; ++i) {
    const Point3& b = p.blocks[i];
    t.push_back(HostSample{static_cast<uint32_t>(i + 1), b.x, b.y, b.z, v});
  }
  return t;
}

TEST(Host, SendsParametersUnderTheSemaphoreThenStreamsBlocksAndDrainsSamples) {
  const MotionProgram program = line_program(300);  // more than the 128 block slots
  HostBench b("b", HostConfig{}, program, FakeDspConfig{});
  sc_start(sc_time(10, SC_SEC));
  const HostReport& r = b.host.report();
  EXPECT_EQ(r.stop, HostStop::done) << r.detail;
  EXPECT_EQ(b.dsp.p0, program.start);
  EXPECT_EQ(b.dsp.feed, 400);
  EXPECT_EQ(b.dsp.taps_log2, 4);
  EXPECT_EQ(b.dsp.nblocks, 300u);
  EXPECT_EQ(b.host.trace(), expected_trace(program, 300, 400));
  EXPECT_EQ(r.dsp_status, DP_ST_DONE);
  EXPECT_EQ(r.dsp_error, DP_E_NONE);
  EXPECT_EQ(r.dsp_ticks, 300u);
  EXPECT_EQ(r.blocks_sent, 300u);
  EXPECT_EQ(r.underruns, 0u);
  // One block per 2 ms tick, first tick after cycle start: done just after tick 300.
  EXPECT_GT(r.end_time, sc_time(600, SC_MS));
  EXPECT_LT(r.end_time, sc_time(603, SC_MS));
  EXPECT_FALSE(b.dpram.int_r.read());
  EXPECT_EQ(b.dpram.ordering_violations(), 0u);
}

TEST(Host, FreeRunningRingCountersWrapPast65536) {
  // 66,000 blocks through an 8-slot ring: both 16-bit counters wrap once. 8 blocks per tick
  // with a 100 us tick keeps this quick: the host keeps up because each tick moves 8 blocks.
  const MotionProgram program = line_program(66000, 3);
  HostConfig hc;
  hc.isa_access = sc_time(100, SC_NS);
  hc.isa_clock = sc_time(50, SC_NS);
  FakeDspConfig dc;
  dc.blk_slots = 32;
  dc.smp_slots = 64;
  dc.blocks_per_tick = 8;
  HostBench b("b", hc, program, dc, sc_time(100, SC_US));
  sc_start(sc_time(100, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::done) << b.host.report().detail;
  EXPECT_EQ(b.host.trace().size(), 66000u);
  EXPECT_EQ(b.host.trace(), expected_trace(program, 66000, 400));
  EXPECT_EQ(b.host.report().underruns, 0u);
}

TEST(Host, WaitsForTheParameterSemaphoreHeldByTheDsp) {
  const MotionProgram program = line_program(5);
  FakeDspConfig dc;
  dc.hold_semaphore_at_boot = sc_time(3, SC_MS);
  HostBench b("b", HostConfig{}, program, dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_TRUE(b.dsp.got_semaphore_at_boot);
  EXPECT_FALSE(b.dsp.params_changed_while_held);
  EXPECT_EQ(b.host.report().stop, HostStop::done) << b.host.report().detail;
  EXPECT_GT(b.host.report().start_time, sc_time(3, SC_MS));  // start only after the release
  EXPECT_EQ(b.dsp.p0, program.start);
  EXPECT_EQ(b.dsp.nblocks, 5u);
}

TEST(Host, GivesUpWhenTheSemaphoreIsNeverGranted) {
  FakeDspConfig dc;
  dc.hold_semaphore_at_boot = sc_time(1, SC_SEC);
  HostConfig hc;
  hc.semaphore_timeout = sc_time(5, SC_MS);
  HostBench b("b", hc, line_program(5), dc);
  sc_start(sc_time(2, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::semaphore_timeout);
  EXPECT_FALSE(b.dsp.params_changed_while_held);
}

TEST(Host, StopsOnADspErrorAndKeepsTheTraceUpToIt) {
  MotionProgram program = line_program(10);
  program.blocks[6].x += 40000;  // block index 6 moves X by > 32767
  HostBench b("b", HostConfig{}, program, FakeDspConfig{});
  sc_start(sc_time(1, SC_SEC));
  const HostReport& r = b.host.report();
  EXPECT_EQ(r.stop, HostStop::dsp_error);
  EXPECT_EQ(r.dsp_status, DP_ST_ERROR);
  EXPECT_EQ(r.dsp_error, DP_E_BLOCK_OVERSIZE);
  EXPECT_EQ(r.dsp_error_arg, 6u);
  EXPECT_EQ(b.host.trace(), expected_trace(program, 6, 400));
}

TEST(Host, ReportsAFeedAboveTheBudget) {
  MotionProgram program = line_program(10);
  program.feed = DP_FEED_MAX + 1;
  HostBench b("b", HostConfig{}, program, FakeDspConfig{});
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::dsp_error);
  EXPECT_EQ(b.host.report().dsp_error, DP_E_FEED_BUDGET);
  EXPECT_TRUE(b.host.trace().empty());
}

TEST(Host, SendsAFeedOverrideDuringMotion) {
  MotionProgram program = line_program(20);
  program.feed_changes.push_back(FeedChange{sc_time(10, SC_MS), 250});
  HostBench b("b", HostConfig{}, program, FakeDspConfig{});
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::done) << b.host.report().detail;
  ASSERT_EQ(b.dsp.feeds.size(), 20u);
  // The host sends the override at its first wake-up at or after 10 ms (the tick-5 INT_L);
  // the fake applies it at the next tick (6) before posting that tick's sample.
  for (size_t i = 0; i < 20; ++i) EXPECT_EQ(b.dsp.feeds[i], i < 5 ? 400 : 250) << i;
}

TEST(Host, AbortStopsTheMotionWithDpEAborted) {
  MotionProgram program = line_program(50);
  program.abort_at = sc_time(20, SC_MS);
  HostBench b("b", HostConfig{}, program, FakeDspConfig{});
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::dsp_error);
  EXPECT_EQ(b.host.report().dsp_error, DP_E_ABORTED);
  // Sent on the wake-up after tick 10 (20 ms); the fake sees it at tick 11 and posts nothing.
  EXPECT_EQ(b.host.trace(), expected_trace(program, 10, 400));
}

TEST(Host, ASampleRingOverflowStopsAHostThatDrainsTooSlowly) {
  HostConfig hc;
  hc.use_interrupt = false;
  hc.poll_interval = sc_time(20, SC_MS);  // 10 ticks between looks
  FakeDspConfig dc;
  dc.smp_slots = 4;
  HostBench b("b", hc, line_program(50), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::dsp_error);
  EXPECT_EQ(b.host.report().dsp_error, DP_E_SAMPLE_OVERFLOW);
  // Everything posted before the overflow reached the trace, in order.
  const size_t n = b.host.trace().size();
  EXPECT_GE(n, 4u);
  EXPECT_EQ(b.host.trace(), expected_trace(line_program(50), n, 400));
}

TEST(Host, ReportsUnderrunsWithoutStopping) {
  // The DSP wants 4 blocks per tick but the ring holds only 2: it runs dry every tick.
  FakeDspConfig dc;
  dc.blk_slots = 2;
  dc.blocks_per_tick = 4;
  HostBench b("b", HostConfig{}, line_program(6), dc);
  sc_start(sc_time(1, SC_SEC));
  const HostReport& r = b.host.report();
  EXPECT_EQ(r.stop, HostStop::done) << r.detail;
  EXPECT_EQ(r.dsp_error, DP_E_UNDERRUN);
  EXPECT_EQ(r.underruns, 2u);  // ticks 1 and 2 run dry; tick 3 takes the last 2 blocks
  ASSERT_EQ(b.host.trace().size(), 8u);
  EXPECT_EQ(b.host.trace()[2].v, 0);  // the underrun sample repeats the position with v = 0
  EXPECT_EQ(b.host.trace()[2].x, b.host.trace()[1].x);
}

TEST(Host, GivesUpWhenTheDspNeverBoots) {
  FakeDspConfig dc;
  dc.boot = false;
  HostConfig hc;
  hc.boot_timeout = sc_time(20, SC_MS);
  HostBench b("b", hc, line_program(3), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::dsp_not_ready);
  EXPECT_GE(b.host.report().end_time, sc_time(20, SC_MS));
}

TEST(Host, RefusesAnotherProtocolVersion) {
  FakeDspConfig dc;
  dc.version = DP_VERSION_VALUE + 1;
  HostBench b("b", HostConfig{}, line_program(3), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::version_mismatch);
}

TEST(Host, RefusesAGeometryThatDoesNotFit) {
  FakeDspConfig dc;
  dc.smp_base = 0xF00;  // 256 x 8 words from 0xF00 run past the mailboxes
  HostBench b("b", HostConfig{}, line_program(3), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::bad_geometry);
}

TEST(Host, DetectsABrokenSampleSequence) {
  FakeDspConfig dc;
  dc.wrong_sequence_at_sample = 4;
  HostBench b("b", HostConfig{}, line_program(10), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::sample_sequence);
  EXPECT_EQ(b.host.trace().size(), 3u);
}

TEST(Host, DetectsAStalledDsp) {
  FakeDspConfig dc;
  dc.freeze_after_ticks = 3;
  HostConfig hc;
  hc.stall_timeout = sc_time(30, SC_MS);
  HostBench b("b", hc, line_program(10), dc);
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::stalled);
  EXPECT_EQ(b.host.trace().size(), 3u);
}

}  // namespace
}  // namespace bdda::sc::test
