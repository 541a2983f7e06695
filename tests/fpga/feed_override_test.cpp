// The feed override (DP_CMD_FEED, docs/dpram-protocol.md) on the FPGA board equals the DSP board
// running firmware/bdda.asm: the same host sends the same overrides at the same times, and both
// boards give the same samples, bit for bit. The DSP board runs in a child process (one SystemC
// elaboration per process) and hands its samples back through a pipe.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "board/board_run.h"
#include "board_run_helpers.h"
#include "dpram_protocol.h"

namespace bdda::sc::test {
namespace {

struct DspResult {
  std::vector<HostSample> samples;
  uint16_t dsp_status = 0;
  uint16_t dsp_error = 0;
  uint16_t dsp_error_arg = 0;
};

// Runs the DSP board with the real firmware in a child process.
DspResult run_dsp_board_in_child(const MotionProgram& motion, sc_core::sc_time limit) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  std::fflush(nullptr);
  const pid_t child = fork();
  EXPECT_GE(child, 0);
  if (child == 0) {
    close(fds[0]);
    const auto firmware =
        load_firmware(BDDA_SOURCE_DIR "/firmware/bdda.asm", BDDA_SOURCE_DIR "/firmware");
    const BoardRun r = run_board(BoardConfig{}, motion, firmware, limit);
    const uint64_t head[4] = {r.samples.size(), r.host.dsp_status, r.host.dsp_error,
                              r.host.dsp_error_arg};
    bool ok = write(fds[1], head, sizeof head) == static_cast<ssize_t>(sizeof head);
    const auto bytes = static_cast<ssize_t>(r.samples.size() * sizeof(HostSample));
    if (ok && bytes > 0) ok = write(fds[1], r.samples.data(), static_cast<size_t>(bytes)) == bytes;
    std::_Exit(ok ? 0 : 1);
  }
  close(fds[1]);
  DspResult out;
  uint64_t head[4] = {0, 0, 0, 0};
  FILE* in = fdopen(fds[0], "rb");
  bool got = std::fread(head, sizeof head, 1, in) == 1;
  out.samples.resize(head[0]);
  if (got && head[0] > 0)
    got = std::fread(out.samples.data(), sizeof(HostSample), head[0], in) == head[0];
  std::fclose(in);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(got && WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the DSP board child failed";
  out.dsp_status = static_cast<uint16_t>(head[1]);
  out.dsp_error = static_cast<uint16_t>(head[2]);
  out.dsp_error_arg = static_cast<uint16_t>(head[3]);
  return out;
}

// A straight X move of `length` BLU in blocks of 2000 BLU. The firmware's MAIN looks at
// commands only between blocks (docs/fpga.md, feed override), so a block takes at most
// 2000 / 250 = 8 ticks to finish: an override applies within 8 ticks of the command.
std::vector<Point> line_ends(std::int32_t length) {
  std::vector<Point> ends;
  for (std::int32_t x = 2000; x < length; x += 2000) ends.push_back({x, 0, 0});
  ends.push_back({length, 0, 0});
  return ends;
}
MotionProgram line_motion(std::int32_t length, std::uint16_t feed) {
  return motion_from(Point{0, 0, 0}, line_ends(length), feed, 4);  // N = 16
}

TEST(FpgaFeedOverride, EqualsTheDspBoardSampleBySample) {
  // F = 400 BLU/tick, then 250 from about 100 ms (tick 50) on and 600 from about 200 ms (tick
  // 100) on, over 200000 BLU: about 50 * 400 + 50 * 250 = 32500 BLU by tick 100, the other
  // 167500 at 600 take 280 ticks more, so the run (about 380 ticks) goes well past both.
  MotionProgram motion = line_motion(200000, 400);
  motion.feed_changes.push_back(FeedChange{sc_core::sc_time(100, sc_core::SC_MS), 250});
  motion.feed_changes.push_back(FeedChange{sc_core::sc_time(200, sc_core::SC_MS), 600});
  const sc_core::sc_time limit = limit_for(1000);
  const DspResult dsp = run_dsp_board_in_child(motion, limit);
  const FpgaBoardRun fpga = run_fpga_board(FpgaBoardConfig{}, motion, limit);

  EXPECT_EQ(fpga.host.stop, HostStop::done) << fpga.host.detail;
  EXPECT_EQ(fpga.host.dsp_status, DP_ST_DONE);
  EXPECT_EQ(dsp.dsp_status, DP_ST_DONE);
  EXPECT_EQ(fpga.host.dsp_error, DP_E_NONE);
  EXPECT_EQ(dsp.dsp_error, DP_E_NONE);
  ASSERT_GT(dsp.samples.size(), 0u);
  EXPECT_EQ(first_divergence(to_trace(dsp.samples), to_trace(fpga.samples)), "");
  EXPECT_EQ(fpga.samples.size(), dsp.samples.size());

  // The overrides took effect. The moving average over N = 16 ticks of v_raw reaches a new F
  // 16 ticks after the first tick that uses it (contract §4): before 100 ms (tick 50) the
  // steady speed is 400; the first override applies by tick 50 + 8, so from tick 74 to tick
  // 100 the speed is 250; the second applies by tick 108, so from tick 124 on it is 600 until
  // the deceleration at the end (about tick 380).
  const auto& s = fpga.samples;
  ASSERT_GT(s.size(), 200u);
  EXPECT_EQ(s[40].v, 400);
  EXPECT_EQ(s[90].v, 250);
  EXPECT_EQ(s[150].v, 600);
  // Without the override the samples would be the constant-F golden ones: they differ.
  const Program program = points_program({0, 0, 0}, line_ends(200000));
  const Trace constant = run_buffered_dda(program, 400, 16);
  EXPECT_NE(first_divergence(constant, to_trace(fpga.samples)), "");
}

TEST(FpgaFeedOverride, AnOverrideAboveTheRingBudgetStopsBothBoardsTheSameWay) {
  // F = 964 at N = 16: F (N + 1) / 2 = 8194 > B - 1 = 8191 (docs/contract.md §5):
  // DP_E_FEED_BUDGET with argument 0, on the DSP (check_feed) as on the FPGA.
  MotionProgram motion = line_motion(200000, 400);
  motion.feed_changes.push_back(FeedChange{sc_core::sc_time(60, sc_core::SC_MS), 964});
  const sc_core::sc_time limit = limit_for(1000);
  const DspResult dsp = run_dsp_board_in_child(motion, limit);
  const FpgaBoardRun fpga = run_fpga_board(FpgaBoardConfig{}, motion, limit);
  EXPECT_EQ(dsp.dsp_status, DP_ST_ERROR);
  EXPECT_EQ(dsp.dsp_error, DP_E_FEED_BUDGET);
  EXPECT_EQ(fpga.host.dsp_status, DP_ST_ERROR);
  EXPECT_EQ(fpga.host.dsp_error, DP_E_FEED_BUDGET);
  EXPECT_EQ(fpga.host.dsp_error_arg, 0u);
  EXPECT_EQ(dsp.dsp_error_arg, 0u);
  // The same samples before the error: the firmware's MAIN sees the block boundary only after
  // its ISR has posted the tick's sample, and the engine checks the new F only once no tick's
  // sample is outstanding (docs/fpga.md, feed override).
  ASSERT_GT(fpga.samples.size(), 20u);
  EXPECT_EQ(fpga.samples.size(), dsp.samples.size());
  EXPECT_EQ(first_divergence(to_trace(dsp.samples), to_trace(fpga.samples)), "");
}

}  // namespace
}  // namespace bdda::sc::test
