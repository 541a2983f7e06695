// Programs through host -> IDT7024 -> FPGA (verilated rtl/fpga/bdda_board_top.v) -> back equal
// the golden model's trace sample by sample (contract §4), with the DPRAM protocol's end states.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "bdda/golden/gcode.h"
#include "bdda/golden/program.h"
#include "board_run_helpers.h"
#include "dpram_protocol.h"

namespace bdda::sc::test {
namespace {

FpgaBoardRun expect_golden_run(const Program& program, std::int32_t feed, int taps,
                               const FpgaBoardConfig& config = {}) {
  const Trace golden = run_buffered_dda(program, feed, taps);
  EXPECT_GT(golden.samples.size(), 0u);
  const auto motion = motion_from(program, static_cast<std::uint16_t>(feed), taps);
  const FpgaBoardRun r = run_fpga_board(config, motion, limit_for(golden.samples.size()));

  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  EXPECT_EQ(r.host.dsp_status, DP_ST_DONE);
  EXPECT_EQ(r.host.dsp_error, DP_E_NONE);
  EXPECT_EQ(r.host.underruns, 0);
  EXPECT_EQ(r.host.dsp_ticks, golden.samples.size());
  EXPECT_EQ(r.host.blocks_sent, motion.blocks.size());
  EXPECT_EQ(first_divergence(golden, to_trace(r.samples)), "");
  EXPECT_EQ(r.samples.size(), golden.samples.size());
  // The SRAM controller's cycles cover the chip's access time, in time order.
  EXPECT_EQ(r.short_holds, 0u);
  EXPECT_EQ(r.ordering_violations, 0u);
  // Per sample at least the slot (8 words), DP_SMP_RD, DP_SMP_WR, DP_TICKS and a notice.
  EXPECT_GE(r.fpga_accesses, 13 * golden.samples.size());
  // Clocks: 50 MHz over the simulated time; most of them skipped while the design is idle.
  EXPECT_NEAR(static_cast<double>(r.cycles), r.simulated_seconds * 50e6, 50e6 * 1e-3);
  if (config.skip_idle)
    EXPECT_LT(r.evaluated_cycles, r.cycles / 4);
  else
    EXPECT_EQ(r.evaluated_cycles, r.cycles);
  return r;
}

TEST(FpgaBoard, MixedProgramEqualsGolden) {
  const Part part = parse_gcode_file(BDDA_SOURCE_DIR "/examples/mixed.nc");
  const auto r = expect_golden_run(segment_part(part, 4e-4), feed_blu_per_tick(12000, 2), 16);
  // The host polls the counters the FPGA writes: some accesses collide and BUSY stretches the
  // controller's cycle (the trace above is unchanged by it).
  EXPECT_GT(r.fpga_busy_stalls, 0u);
}

TEST(FpgaBoard, PaperCaseEqualsGolden) {
  expect_golden_run(segment_part(paper_part(), 4e-4), feed_blu_per_tick(12000, 2), 16);
}

// The largest feed the ring admits for N = 16: F (N + 1) / 2 = 963 * 17 / 2 = 8185.5 <= 8191
// (the engine's check), and the run is still free of underruns.
TEST(FpgaBoard, FeedAtTheBudgetRunsLikeGolden) {
  const Point start = {0, 0, 0};
  const std::vector<Point> ends = {{20000, 0, 0}, {20000, 20000, 0}, {-5000, 3000, 700}};
  expect_golden_run(points_program(start, ends), 963, 16);
}

// Skipping the idle clocks changes nothing: with every clock evaluated the run gives the golden
// trace too, and the DPRAM port sees the same bus cycles at the same clocks (the skipping run is
// made in a child process: one SystemC elaboration per process).
TEST(FpgaBoard, SkippingIdleClocksChangesNoBusCycle) {
  const Point start = {0, 0, 0};
  const std::vector<Point> ends = {{9000, 0, 0}, {9000, 7000, 0}, {-2000, 3000, 700}, {0, 0, 0}};
  const Program program = points_program(start, ends);
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  std::fflush(nullptr);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const auto motion = motion_from(program, 400, 16);
    const FpgaBoardRun r = run_fpga_board({}, motion, limit_for(200));
    const std::uint64_t out[3] = {r.fpga_bus_digest, r.fpga_accesses, r.evaluated_cycles};
    const bool ok = write(pipe_fds[1], out, sizeof out) == static_cast<ssize_t>(sizeof out);
    std::_Exit(ok ? 0 : 1);
  }
  close(pipe_fds[1]);
  std::uint64_t skipping[3] = {0, 0, 0};
  const bool got =
      read(pipe_fds[0], skipping, sizeof skipping) == static_cast<ssize_t>(sizeof skipping);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(got && WIFEXITED(status) && WEXITSTATUS(status) == 0);

  FpgaBoardConfig config;
  config.skip_idle = false;
  const FpgaBoardRun r = expect_golden_run(program, 400, 16, config);
  EXPECT_EQ(r.fpga_accesses, skipping[1]);
  EXPECT_EQ(r.fpga_bus_digest, skipping[0]);
  EXPECT_LT(skipping[2], r.evaluated_cycles / 4);
}

}  // namespace
}  // namespace bdda::sc::test
