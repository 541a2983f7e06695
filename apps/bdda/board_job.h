// What `bdda board`, `bdda budget` and the paper path share: the firmware image, a board job
// made from a program, and running a board simulation in a child process (SystemC elaborates
// once per process, so every further run needs its own process).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/sharc/image.h"
#include "board/board_run.h"
#include "host/host_trace.h"
#include "motion_options.h"

namespace bdda::cli {

// The firmware: `override_path` if given, else the image assembled at build time, else the
// source compiled in (assembled now). `defines` (-D) force an assembly of the source.
sharc::Image firmware_image(const std::string& override_path,
                            const std::vector<std::pair<std::string, std::string>>& defines = {});

struct BoardJob {
  sc::BoardConfig config;
  sc::MotionProgram program;
  sc_core::sc_time limit;
};

// What the host sends for a program: P0, the blocks after contract §2 splitting, F and taps.
sc::MotionProgram motion_program(const Program& program, std::int32_t feed, int taps);
// A generous simulation limit: the golden number of ticks, twice, plus boot and filling.
sc_core::sc_time time_limit(sc_core::sc_time timer_period, std::size_t golden_ticks);

// The board for a program: clock, timer period, the host's blocks (contract §2 splitting), F
// and taps; a time limit from the golden number of ticks.
BoardJob make_job(const Program& program, std::int32_t feed, int taps, double dt_ms,
                  double clock_mhz, std::size_t expected_ticks);

// The DSP did not finish cleanly: the ISS stopped, the host did not see DONE, or a timer
// interrupt was lost (Adsp21062::lost_interrupts).
bool dsp_failed(const sc::BoardRun& r);
std::string dsp_verdict(const sc::BoardRun& r);
// For a divergence message: "" without underruns, else why they explain it (the ring ran empty
// and the DSP sent samples late, so the trace stops matching).
std::string underrun_note(std::uint64_t underruns);
// How the host's run ended, for a board whose controller is `device` ("DSP", "FPGA").
std::string host_verdict(const sc::HostReport& host, double simulated_seconds, const char* device);

// The summary both board variants write: the golden analysis of the trace when it equals the
// golden one (the numbers of `bdda golden`), the job's settings, the match verdict and the
// host's report; each variant adds its own counters.
struct BoardSummaryInput {
  const Job& job;
  Trace trace;  // the host's
  const Trace& golden;
  std::string divergence;  // empty: equal
  std::size_t blocks = 0;  // sent by the host's program
  const sc::HostReport& host;
  std::uint64_t timer_ticks = 0;
  std::size_t samples = 0;
  double clock_mhz = 0;
  const char* method = "";
};
nlohmann::json board_summary(BoardSummaryInput in);

// The end of every `bdda board` run, DSP or FPGA: compares the host's samples with golden,
// writes --trace and --summary (the common fields, then `extra`, the board's own counters),
// prints one "error:" line naming what went wrong (`board_failure`: the board's verdict when it
// did not finish, empty when it did; then the divergence) and sets the exit code.
struct BoardFinish {
  const char* command = "";  // "bdda board" or "bdda board --fpga"
  const char* method = "";   // the summary's "method": "board" or "board-fpga"
  const Job& job;
  const Trace& golden;
  const std::vector<sc::HostSample>& samples;
  std::size_t blocks = 0;
  const sc::HostReport& host;
  std::uint64_t timer_ticks = 0;
  double clock_mhz = 0;
  nlohmann::json extra;
  std::string board_failure;
};
void finish_board_command(const MotionOptions& motion, const BoardFinish& run);

// Runs `work` in a forked child and returns the text it produced; a child that throws or dies
// becomes a std::runtime_error with its message.
std::string in_child(const std::function<std::string()>& work);

// A board run in a child: the host's trace, and a one-line note (cycles, underruns, verdict).
Trace run_in_child(const BoardJob& job, const sharc::Image& image, std::string* notes);

// The text a child sends back for a paper column: a one-line note, then the trace CSV.
std::string note_and_trace(const std::string& note, const Trace& trace);
Trace parse_note_and_trace(const std::string& text, std::string* note, const std::string& name);

}  // namespace bdda::cli
