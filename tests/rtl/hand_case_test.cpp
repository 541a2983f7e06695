// Small block programs whose samples are derived by hand from contract §3-§4.
#include <gtest/gtest.h>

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
