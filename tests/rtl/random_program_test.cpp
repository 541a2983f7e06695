// Random block programs through the RTL (Verilator): the sample stream equals the golden model's
// trace bit for bit, for random moves (long ones that the host splits, short and zero-length
// ones, 3-axis), feeds and filter lengths.
//
// The golden model's MAIN is infinitely fast and its buffer unbounded. The RTL's ring holds
// B = 8192 entries, and MAIN may run at most B - 1 entries ahead of r (contract §5), while the
// ISR needs w >= r_raw + F and the filter keeps r_raw - r near (N - 1) F / 2: so F (N + 1) / 2
// must stay well below B, or there are underruns (see RtlErrors.UnderrunWhenTheRingIsTooSmall).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "bdda/golden/gcode.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/harness.h"

namespace {

// A G-code program in mm with three decimals (so every point is exact in BLU).
// scale divides the move lengths (a slow feed needs a short program to stay quick).
std::string random_gcode(std::mt19937& random, int scale) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_int_distribution<int> start(-200000000, 200000000);
  std::uniform_int_distribution<int> long_delta(-90000 / scale, 90000 / scale);
  std::uniform_int_distribution<int> mid_delta(-3000 / scale, 3000 / scale);
  std::uniform_int_distribution<int> short_delta(-3, 3);
  std::uniform_int_distribution<int> moves(4, 24);
  auto mm = [](long long blu) { return fmt::format("{:.3f}", static_cast<double>(blu) / 1000.0); };
  long long p[3] = {start(random), start(random), start(random) / 100};
  std::string g = "G21 G90 G94\n";
  g += fmt::format("G00 X{} Y{} Z{}\n", mm(p[0]), mm(p[1]), mm(p[2]));
  const int n = moves(random);
  for (int i = 0; i < n; ++i) {
    const int k = kind(random);
    for (int a = 0; a < 3; ++a) {
      if (k == 0) continue;  // zero-length move
      if (k <= 2)
        p[a] += long_delta(random);
      else if (k == 3)
        p[a] += short_delta(random);
      else
        p[a] += (a == 2 && k < 7) ? 0 : mid_delta(random);
    }
    g += fmt::format("G01 X{} Y{} Z{}{}\n", mm(p[0]), mm(p[1]), mm(p[2]), i == 0 ? " F1000" : "");
  }
  return g;
}

TEST(RtlRandomPrograms, SampleStreamEqualsTheGoldenTrace) {
  std::mt19937 random(20050401);
  std::uniform_int_distribution<int> taps_log2(0, 8);
  for (int run = 0; run < 12; ++run) {
    const int taps = 1 << (run == 1 ? 8 : taps_log2(random));
    const int max_feed = std::min(900, 2 * (8192 - 512) / (taps + 4));
    std::uniform_int_distribution<int> feed(1, max_feed);
    std::istringstream text(random_gcode(random, run == 0 ? 50 : 1));
    const auto program = bdda::segment_part(bdda::parse_gcode(text, "random"), 4e-4);
    bdda::rtl::Options options;
    options.feed = run == 0 ? 1 : run == 2 ? max_feed : feed(random);
    options.taps = taps;
    SCOPED_TRACE(fmt::format("run {}: F {}, N {}, {} points", run, options.feed, options.taps,
                             program.points.size()));
    const auto golden = bdda::run_buffered_dda(program, options.feed, options.taps);
    const auto rtl = bdda::rtl::run_program(program, options);
    EXPECT_EQ(bdda::first_divergence(golden, rtl.trace), "");
    EXPECT_EQ(rtl.entries, bdda::plan_blocks(program).total);
    EXPECT_EQ(rtl.underruns, 0);
    EXPECT_EQ(rtl.rejected_blocks, 0);
  }
}

}  // namespace
