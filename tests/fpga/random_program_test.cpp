// Random G-code programs through host -> IDT7024 -> FPGA (verilated bdda_board_top) -> back:
// the host's samples equal the golden model's trace bit for bit (contract §4). Each program
// has a G00 move (the start point), moves in which X, Y or Z stands still (every DDA axis
// pattern), zero-length blocks, short moves and moves longer than the 32767 BLU block limit,
// which the host splits (contract §2). One case per program (one SystemC elaboration per
// process).
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "bdda/golden/gcode.h"
#include "bdda/golden/program.h"
#include "board_run_helpers.h"
#include "dpram_protocol.h"

namespace bdda::sc::test {
namespace {

// A program in mm with three decimals (every point exact in BLU).
std::string random_gcode(std::mt19937& random) {
  std::uniform_int_distribution<int> kind(0, 7), start(-5000000, 5000000);
  std::uniform_int_distribution<int> oversize(40000, 90000), mid(-4000, 4000), tiny(-3, 3);
  std::bernoulli_distribution negative(0.5);
  auto mm = [](long long blu) { return fmt::format("{:.3f}", static_cast<double>(blu) / 1000.0); };
  long long p[3] = {start(random), start(random), start(random) / 10};
  std::string g = "G21 G90 G94\n";
  g += fmt::format("G00 X{} Y{} Z{}\n", mm(p[0]), mm(p[1]), mm(p[2]));
  for (int i = 0; i < 14; ++i) {
    const int k = i == 3 ? 4 : kind(random);  // move 3 is always one the host must split
    for (int a = 0; a < 3; ++a) {
      if (k == 0) continue;                // zero length
      if (k <= 3 && a == k - 1) continue;  // X, Y or Z stands still
      if (k == 4)
        p[a] += negative(random) ? -oversize(random) : oversize(random);  // > 32767: split
      else
        p[a] += k == 5 ? tiny(random) : mid(random);
    }
    g += fmt::format("G01 X{} Y{} Z{}{}\n", mm(p[0]), mm(p[1]), mm(p[2]), i == 0 ? " F6000" : "");
  }
  return g;
}

class FpgaRandomProgram : public ::testing::TestWithParam<int> {};

TEST_P(FpgaRandomProgram, EqualsGoldenSampleBySample) {
  const int run = GetParam();
  std::mt19937 random(static_cast<std::uint32_t>(20261217 + run));
  // F and N within the ring's budget F (N + 1) / 2 <= 8191 (docs/contract.md §5).
  const int taps = 1 << (run % 5 * 2);  // 1, 4, 16, 64, 256
  const std::int32_t feed = std::min<std::int32_t>(700, 16382 / (taps + 1));
  const std::string gcode = random_gcode(random);
  std::istringstream text(gcode);
  const Program program = segment_part(parse_gcode(text, "random"), 4e-4);
  SCOPED_TRACE(fmt::format("run {}: F {}, N {}\n{}", run, feed, taps, gcode));
  const Trace golden = run_buffered_dda(program, feed, taps);
  ASSERT_GT(golden.samples.size(), 0u);
  const auto motion = motion_from(program, static_cast<std::uint16_t>(feed), taps);
  // Some moves exceed the block limit and were split by the host's plan.
  EXPECT_GT(motion.blocks.size(), 14u);
  const FpgaBoardRun r = run_fpga_board({}, motion, limit_for(golden.samples.size()));
  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  EXPECT_EQ(r.host.dsp_status, DP_ST_DONE);
  EXPECT_EQ(r.host.dsp_error, DP_E_NONE);
  EXPECT_EQ(r.host.underruns, 0);
  EXPECT_EQ(first_divergence(golden, to_trace(r.samples)), "");
  EXPECT_EQ(r.samples.size(), golden.samples.size());
}

INSTANTIATE_TEST_SUITE_P(Programs, FpgaRandomProgram, ::testing::Range(0, 6));

}  // namespace
}  // namespace bdda::sc::test
