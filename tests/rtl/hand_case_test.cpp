// Small block programs whose samples are derived by hand from contract §3-§4.
#include <gtest/gtest.h>

#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/harness.h"

namespace {

using bdda::Point;
using bdda::Sample;

// One block (0,0,0) -> (3,4,0): s = 25, l = 5; q = 2 on both axes. Entries:
// (0,0) (1,1) (1,2) (2,2) (2,3) (3,4). F = 2, N = 2 (n = 1):
// tick 1: v_raw 2, S 2, t 2 -> v 1, r 1; tick 2: v_raw 2, S 4 -> v 2, r 3;
// tick 3: v_raw 1, S 3, t 3 -> v 1, frac 1, r 4; tick 4: v_raw 0, S 1, t 2 -> v 1, r 5 = L.
TEST(RtlHandCase, ThreeFourBlockWithTwoTaps) {
  bdda::rtl::Options options;
  options.feed = 2;
  options.taps = 2;
  const auto result = bdda::rtl::run_blocks({0, 0, 0}, {Point{3, 4, 0}}, options);
  const std::vector<Sample> expected = {
      {1, {1, 1, 0}, 1}, {2, {2, 2, 0}, 2}, {3, {2, 3, 0}, 1}, {4, {3, 4, 0}, 1}};
  EXPECT_EQ(result.trace.samples, expected);
  EXPECT_EQ(result.entries, 5);
  EXPECT_EQ(result.underruns, 0);
  EXPECT_EQ(result.rejected_blocks, 0);
}

}  // namespace

// Blocks at the edges of the integer length (contract §3): s - r^2 = r keeps l = r, one more
// rounds up; and the largest block, (32767, 32767, 32767) and back: s = 3 * 32767^2 =
// 3221028867, r = 56754 (r^2 = 3221016516), s - r^2 = 12351 <= r, so l = 56754.
TEST(RtlHandCase, LengthRoundingAndTheLargestBlock) {
  // (2,2,2): s = 12, r = 3, s - r^2 = 3 = r -> l = 3.  (3,2,0): s = 13, 13 - 9 = 4 > 3 -> l = 4.
  const std::vector<Point> points = {
      {0, 0, 0}, {2, 2, 2}, {5, 4, 2}, {5 + 32767, 4 + 32767, 2 + 32767}, {5, 4, 2}, {5, 4, 1}};
  bdda::Program program;
  program.points = points;
  const auto plan = bdda::plan_blocks(program);
  ASSERT_EQ(plan.lengths.size(), 5u);
  EXPECT_EQ(plan.lengths[0], 3u);
  EXPECT_EQ(plan.lengths[1], 4u);
  EXPECT_EQ(plan.lengths[2], 56754u);
  EXPECT_EQ(plan.lengths[3], 56754u);
  EXPECT_EQ(plan.lengths[4], 1u);
  bdda::rtl::Options options;
  options.feed = 700;
  options.taps = 16;
  const auto rtl = bdda::rtl::run_program(program, options);
  EXPECT_EQ(rtl.entries, plan.total);
  EXPECT_EQ(rtl.rejected_blocks, 0);
  EXPECT_EQ(bdda::first_divergence(bdda::run_buffered_dda(program, 700, 16), rtl.trace), "");
  ASSERT_FALSE(rtl.trace.samples.empty());
  EXPECT_EQ(rtl.trace.samples.back().r, points.back());
}
