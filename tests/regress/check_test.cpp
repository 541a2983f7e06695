// Expectations, verdicts, the fault seam and the shrinker (docs/regress.md), on hand-made cases.
#include <gtest/gtest.h>

#include "bdda/regress/check.h"
#include "bdda/regress/expect.h"
#include "bdda/regress/generator.h"
#include "bdda/regress/shrink.h"

namespace bdda::regress {
namespace {

Trace trace_of(std::initializer_list<Sample> samples) {
  Trace t;
  t.samples = samples;
  return t;
}

Case line_case() {
  Case c;
  c.kind = "g01";
  c.feed = 10;
  c.taps = 1;
  c.gcode = "G21 G90 G94\nG00 X0 Y0 Z0\nG01 X0.030 Y0 Z0\nG01 X0.030 Y0.004 Z0\nM30\n";
  return c;
}

TEST(RegressExpect, AnOrdinaryCaseEqualsGoldenOnEveryPath) {
  const Prepared p = prepare(line_case());
  ASSERT_TRUE(p.program.has_value());
  // By hand: N = 1, F = 10: 30 BLU along X in 3 ticks of 10, then 4 BLU in Y in one tick.
  ASSERT_EQ(p.golden.samples.size(), 4u);
  EXPECT_EQ(p.golden.samples[2].r, (Point{30, 0, 0}));
  EXPECT_EQ(p.golden.samples[3].r, (Point{30, 4, 0}));
  EXPECT_EQ(p.golden.samples[3].v, 4);
  for (const auto& path : kPaths) {
    const Expected e = expected(p, path);
    EXPECT_EQ(e.cls, "ok") << path;
    EXPECT_EQ(e.check, Check::kEqual) << path;
  }
}

TEST(RegressExpect, OversizeRawBlockIsRefusedByTheBoardsAndDroppedByTheRtl) {
  Case c = line_case();
  c.has_raw_blocks = true;
  c.raw.start = {0, 0, 0};
  c.raw.blocks = {{20, 0, 0}, {20 + 40000, 0, 0}, {30, 0, 0}};  // block 1 is oversize
  const Prepared p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "block_oversize@1");
  EXPECT_EQ(expected(p, "board").check, Check::kPrefix);
  EXPECT_EQ(expected(p, "board").reference.samples.size(), 2u);  // 20 BLU at F = 10
  const Expected rtl = expected(p, "rtl");
  EXPECT_EQ(rtl.cls, "block_rejected");
  // Dropped: (20,0,0) then (30,0,0), 30 BLU in three ticks.
  ASSERT_EQ(rtl.reference.samples.size(), 3u);
  EXPECT_EQ(rtl.reference.samples.back().r, (Point{30, 0, 0}));
}

TEST(RegressExpect, AHostThatStallsFeedingUnderrunsAfterTheEntriesItSent) {
  // By hand: F = 10, N = 1; the first block moves 35 BLU in X (E1 = 35 entries), the host holds
  // the second. Ticks 1-3 take 10 each (r_raw = 30); tick 4 finds 5 < F left: t_u = 35 / 10 + 1
  // = 4, so ticks 1-3 are checked, each the golden (10 t, 0, 0).
  Case c = line_case();
  c.gcode = "G21 G90 G94\nG00 X0 Y0 Z0\nG01 X0.035\nG01 X0.035 Y0.020\nM30\n";
  c.hold_blocks_after = 1;
  const Prepared p = prepare(c);
  for (const char* path : {"board", "fpga"}) {
    const Expected e = expected(p, path);
    EXPECT_EQ(e.cls, "underrun") << path;
    EXPECT_EQ(e.check, Check::kHead) << path;
    ASSERT_EQ(e.reference.samples.size(), 3u) << path;
    EXPECT_EQ(e.reference.samples[2].r, (Point{30, 0, 0}));
  }
  for (const char* path : {"golden", "rtl"}) {
    EXPECT_EQ(expected(p, path).cls, "ok") << path;
    EXPECT_EQ(expected(p, path).check, Check::kEqual) << path;
  }
}

TEST(RegressExpect, ACommandThatDoesNotFitIsABadCommandOnTheBoardsAndGolden) {
  Case c = line_case();
  // docs/dpram-protocol.md: before cycle start START (1) and ABORT (3) fit, during motion FEED
  // (2) and ABORT.
  for (int word : {1, 3}) {
    c.start_command = word;
    EXPECT_EQ(bad_command_at(c), 0) << word;
  }
  c.start_command = 2;
  EXPECT_EQ(bad_command_at(c), 1);
  Prepared p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "bad_command");
  EXPECT_EQ(expected(p, "board").check, Check::kEqual);
  EXPECT_TRUE(expected(p, "board").reference.samples.empty());  // refused before any tick
  EXPECT_EQ(expected(p, "golden").cls, "bad_command");
  EXPECT_EQ(expected(p, "rtl").cls, "ok");
  c.start_command = 0;
  for (int word : {2, 3}) {
    c.extra_command = word;
    EXPECT_EQ(bad_command_at(c), 0) << word;
  }
  c.extra_command = 1;  // START again, during motion
  EXPECT_EQ(bad_command_at(c), 2);
  p = prepare(c);
  EXPECT_EQ(expected(p, "fpga").cls, "bad_command");
  EXPECT_EQ(expected(p, "fpga").check, Check::kPrefix);
  EXPECT_EQ(expected(p, "golden").check, Check::kNone);
}

TEST(RegressExpect, AFirmwareFaultIsTheDspBoardsAlone) {
  Case c = line_case();
  c.firmware_fault = "FAULT_ILLEGAL_OPCODE";
  Prepared p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "illegal_opcode");
  EXPECT_EQ(expected(p, "board").check, Check::kPrefix);
  EXPECT_EQ(expected(p, "fpga").cls, "ok");
  c.firmware_fault = "FAULT_LOOP_STACK_OVERFLOW";
  p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "stack_overflow");
  // 30 BLU at F = 10 are 3 ticks: the motion is done before the tick that would fault.
  c.gcode = "G21 G90 G94\nG00 X0 Y0 Z0\nG01 X0.030\nM30\n";
  p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "ok");
}

TEST(RegressCheck, HeadNeedsTheReferenceFirstAndAllowsMore) {
  const Trace ref = trace_of({{1, {10, 0, 0}, 10}, {2, {20, 0, 0}, 10}});
  EXPECT_EQ(head_divergence(
                ref, trace_of({{1, {10, 0, 0}, 10}, {2, {20, 0, 0}, 10}, {3, {20, 0, 0}, 0}})),
            "");
  EXPECT_NE(head_divergence(ref, trace_of({{1, {10, 0, 0}, 10}})), "");  // too short
  EXPECT_NE(head_divergence(ref, trace_of({{1, {10, 0, 0}, 10}, {2, {21, 0, 0}, 10}})), "");
}

TEST(RegressExpect, FeedAboveTheBudgetIsRefusedExceptByTheRtlCore) {
  Case c = line_case();
  c.taps = 16;
  c.feed = 964;  // 964 * 17 > 2 * 8191
  const Prepared p = prepare(c);
  EXPECT_EQ(expected(p, "board").cls, "feed_budget");
  EXPECT_EQ(expected(p, "board").reference.samples.size(), 0u);
  EXPECT_EQ(expected(p, "fpga").cls, "feed_budget");
  EXPECT_EQ(expected(p, "golden").cls, "feed_budget");
  EXPECT_EQ(expected(p, "rtl").cls, "param");  // bdda rtl refuses it up front
  c.feed = 963;
  EXPECT_EQ(expected(prepare(c), "board").cls, "ok");
}

TEST(RegressExpect, BadGcodeIsRefusedEverywhere) {
  Case c = line_case();
  c.gcode = "G21\nG07 X1\n";
  const Prepared p = prepare(c);
  EXPECT_FALSE(p.program.has_value());
  EXPECT_NE(p.parse_error.find(":2:"), std::string::npos) << p.parse_error;
  for (const auto& path : kPaths) EXPECT_EQ(expected(p, path).cls, "bad_gcode");
}

TEST(RegressCheck, PrefixAndEqualChecks) {
  const Trace ref = trace_of({{1, {1, 0, 0}, 1}, {2, {3, 0, 0}, 2}, {3, {6, 0, 0}, 3}});
  EXPECT_EQ(prefix_divergence(ref, trace_of({{1, {1, 0, 0}, 1}})), "");
  EXPECT_NE(prefix_divergence(ref, trace_of({{1, {2, 0, 0}, 1}})), "");
  Trace longer = ref;
  longer.samples.push_back({4, {6, 0, 0}, 0});
  EXPECT_NE(prefix_divergence(ref, longer), "");
  Expected e;
  e.cls = "aborted";
  e.check = Check::kPrefix;
  e.reference = ref;
  Outcome o;
  o.cls = "aborted";
  o.trace = trace_of({{1, {1, 0, 0}, 1}, {2, {3, 0, 0}, 2}});
  EXPECT_TRUE(judge(e, o).pass);
  o.cls = "ok";
  EXPECT_FALSE(judge(e, o).pass);  // the class must match too
  e.check = Check::kEqual;
  o.cls = "aborted";
  EXPECT_FALSE(judge(e, o).pass);  // a prefix is not equal
}

TEST(RegressCheck, FaultSeamChangesOnlySamplesThatMovedTwoOrMore) {
  Trace t = trace_of({{1, {1, 0, 0}, 1}, {2, {3, 0, 0}, 2}, {3, {4, 0, 0}, 1}});
  inject_fault(t);
  EXPECT_EQ(t.samples[0].r[0], 1);  // the first sample has no predecessor
  EXPECT_EQ(t.samples[1].r[0], 4);  // moved 2: +1
  EXPECT_EQ(t.samples[2].r[0], 4);  // moved 1 (from the original 3)
}

TEST(RegressShrink, FindsASmallerCaseThatStillFails) {
  // "Fails" while some G01 line reaches X >= 5 mm.
  Case c = line_case();
  c.gcode =
      "G21 G90 G94\nG00 X0 Y0 Z0\nG01 X1.234 Y2.000 Z0\nG01 X7.777 Y3.500 Z0.250\n"
      "G01 X2.000 Y1.000 Z0\nM30\n";
  c.taps = 8;
  c.feed = 300;
  auto fails = [](const Case& d) {
    const Prepared p = prepare(d);
    if (!p.program) return false;
    for (const auto& pt : p.program->points)
      if (pt[0] >= 5000) return true;
    return false;
  };
  ASSERT_TRUE(fails(c));
  int runs = 0;
  const Case small = shrink(c, fails, 500, &runs);
  EXPECT_TRUE(fails(small));
  EXPECT_LT(small.gcode.size(), c.gcode.size());
  EXPECT_EQ(small.taps, 1);
  EXPECT_EQ(small.feed, 1);
  // By hand: only the X7.777 line is needed; 7.777 rounds to 8, whose half (4) passes, so X8.
  EXPECT_EQ(small.gcode.find("X2.000"), std::string::npos) << small.gcode;
  EXPECT_NE(small.gcode.find("X8 "), std::string::npos) << small.gcode;
  EXPECT_GT(runs, 0);
  EXPECT_LE(runs, 500);
}

}  // namespace
}  // namespace bdda::regress
