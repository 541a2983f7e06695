// Gate-level simulation of the board top: the netlist Yosys synth_ice40 makes of
// bdda_board_top (core, DPRAM protocol engine, SRAM port controller as iCE40 cells), in the
// FPGA's place on the board model with the real host and IDT7024 model, gives the golden
// model's samples bit for bit and ends the protocol as the RTL does (DONE, no error).
#include <gtest/gtest.h>

#include <random>

#include "board_run_helpers.h"
#include "dpram_protocol.h"

namespace bdda::sc::test {
namespace {

void expect_golden(const Program& program, std::int32_t feed, int taps) {
  const Trace golden = run_buffered_dda(program, feed, taps);
  ASSERT_GT(golden.samples.size(), 0u);
  const auto motion = motion_from(program, static_cast<std::uint16_t>(feed), taps);
  const FpgaBoardRun r = run_fpga_board({}, motion, limit_for(golden.samples.size()));
  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  EXPECT_EQ(r.host.dsp_status, DP_ST_DONE);
  EXPECT_EQ(r.host.dsp_error, DP_E_NONE);
  EXPECT_EQ(r.host.blocks_sent, motion.blocks.size());
  EXPECT_EQ(first_divergence(golden, to_trace(r.samples)), "");
  EXPECT_EQ(r.samples.size(), golden.samples.size());
  EXPECT_EQ(r.short_holds, 0u);
}

TEST(GateLevelBoard, ShortCaseEqualsGolden) {
  // Three moves: a line, a 3-axis line, a Y-only line; F = 40, N = 4.
  expect_golden(points_program({0, 0, 0}, {{1200, 500, 0}, {300, -700, 90}, {300, 400, 90}}), 40,
                4);
}

TEST(GateLevelBoard, RandomProgramEqualsGolden) {
  // X, Y or Z standing still, zero-length blocks, short moves and long ones the host splits
  // at 32767 BLU (contract §2); F = 150, N = 8.
  std::mt19937 random(1717);
  std::uniform_int_distribution<int> kind(0, 5), longd(-50000, 50000), shortd(-30, 30);
  std::vector<Point> ends;
  Point p{-5000, 7000, 100};
  for (int i = 0; i < 12; ++i) {
    const int k = kind(random);
    for (int a = 0; a < 3; ++a) {
      if (k == 0 || a == k - 1) continue;  // k = 0: zero length; k = 1..3: axis k-1 still
      p[a] += k == 4 ? longd(random) : shortd(random);
    }
    ends.push_back(p);
  }
  expect_golden(points_program({-5000, 7000, 100}, ends), 150, 8);
}

}  // namespace
}  // namespace bdda::sc::test
