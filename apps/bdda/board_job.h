// What `bdda board`, `bdda budget` and the paper path share: the firmware image, a board job
// made from a program, and running a board simulation in a child process (SystemC elaborates
// once per process, so every further run needs its own process).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/sharc/image.h"
#include "board/board_run.h"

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

// The board for a program: clock, timer period, the host's blocks (contract §2 splitting), F
// and taps; a time limit from the golden number of ticks.
BoardJob make_job(const Program& program, std::int32_t feed, int taps, double dt_ms,
                  double clock_mhz, std::size_t expected_ticks);

Trace to_trace(const std::vector<sc::HostSample>& samples);
bool dsp_failed(const sc::BoardRun& r);
std::string dsp_verdict(const sc::BoardRun& r);

// Runs `work` in a forked child and returns the text it produced; a child that throws or dies
// becomes a std::runtime_error with its message.
std::string in_child(const std::function<std::string()>& work);

// A board run in a child: the host's trace, and a one-line note (cycles, underruns, verdict).
Trace run_in_child(const BoardJob& job, const sharc::Image& image, std::string* notes);

}  // namespace bdda::cli
