// Shared by the FPGA board tests: a golden program as the host's MotionProgram, the host's
// samples as a golden Trace, and one board run.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "fpga/fpga_board.h"
#include "host/host_trace.h"

namespace bdda::sc::test {

inline MotionProgram motion_from(const Point& start, const std::vector<Point>& blocks,
                                 std::uint16_t feed, std::uint16_t taps_log2) {
  MotionProgram m;
  m.start = {start[0], start[1], start[2]};
  for (const auto& b : blocks) m.blocks.push_back({b[0], b[1], b[2]});
  m.feed = feed;
  m.taps_log2 = taps_log2;
  return m;
}

inline MotionProgram motion_from(const Program& program, std::uint16_t feed, int taps) {
  const BlockPlan plan = plan_blocks(program);
  return motion_from(plan.start, plan.blocks, feed, static_cast<std::uint16_t>(taps_log2(taps)));
}

// A program of points only (no curves): what run_buffered_dda and plan_blocks need.
inline Program points_program(const Point& start, const std::vector<Point>& ends) {
  Program p;
  p.points.push_back(start);
  p.points.insert(p.points.end(), ends.begin(), ends.end());
  return p;
}

// Enough simulated time for `ticks` samples, boot and filling.
inline sc_core::sc_time limit_for(std::size_t ticks) {
  return sc_core::sc_time(2, sc_core::SC_MS) * (static_cast<double>(ticks) + 500);
}

}  // namespace bdda::sc::test
