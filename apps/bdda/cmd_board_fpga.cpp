// The FPGA variant of `bdda board` (selected by --fpga in cmd_board.cpp): the same host and DPRAM
// protocol, the verilated RTL behind its SRAM port controller in the DSP's place. Also the
// "FPGA board (SystemC)" path of `bdda paper`.
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "bdda/error.h"
#include "bdda/golden/analysis.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "bdda/limits.h"
#include "bdda/rtl/fst_output.h"
#include "board_fpga.h"
#include "board_job.h"
#include "command.h"
#include "dpram_protocol.h"
#include "fpga/fpga_board.h"
#include "paper_paths.h"

namespace bdda::cli {

namespace {

std::string lost(const bdda::sc::FpgaBoardRun& r) {
  if (r.lost_timer_interrupts == 0) return {};
  return std::to_string(r.lost_timer_interrupts) + " of " + std::to_string(r.timer_ticks) +
         " timer interrupts were lost; ";
}

std::string verdict(const bdda::sc::FpgaBoardRun& r) {
  return lost(r) + host_verdict(r.host, r.simulated_seconds, "FPGA");
}

bool fpga_failed(const bdda::sc::FpgaBoardRun& r) {
  return r.host.stop != bdda::sc::HostStop::done || r.lost_timer_interrupts > 0;
}

// The "FPGA board (SystemC)" column of `bdda paper` (50 MHz, 2 ms): each run in a child process,
// since SystemC elaborates once per process.
std::string paper_run(const Program& program, std::int32_t feed, int taps, const std::string& fst) {
  // The parent owns the output (its signal handler removes the temporary); the child writes it.
  bdda::rtl::FstOutput waves(fst);
  const std::string text = in_child([&] {
    bdda::sc::FpgaBoardConfig config;
    config.fst_file = waves.writer_path();
    const auto golden_ticks = run_buffered_dda(program, feed, taps).samples.size();
    const auto r = bdda::sc::run_fpga_board(config, motion_program(program, feed, taps),
                                            time_limit(config.timer_period, golden_ticks));
    std::ostringstream note;
    note << r.cycles << " clocks (" << r.evaluated_cycles << " evaluated), " << r.fpga_accesses
         << " DPRAM accesses, " << r.host.underruns << " underruns, "
         << std::to_string(r.host_seconds).substr(0, 5) << " s"
         << (fpga_failed(r) ? "; " + verdict(r) : std::string());
    return note_and_trace(note.str(), to_trace(r.samples));
  });
  waves.commit();
  return text;
}

PaperPath paper_path({"FPGA board (SystemC)",
                      [](const Program& program, std::int32_t feed, int taps, std::string* notes) {
                        return parse_note_and_trace(paper_run(program, feed, taps, ""), notes,
                                                    "FPGA board trace");
                      },
                      [](const Program& program, std::int32_t feed, int taps,
                         const std::string& path) { paper_run(program, feed, taps, path); },
                      "fst", "open with `gtkwave FILE waves/fpga_board.gtkw`"});

}  // namespace

void run_fpga_board_command(const MotionOptions& motion, double clock_mhz, const std::string& fst) {
  if (!(clock_mhz > 0 && clock_mhz <= 1000))
    throw ValidationError("--clock-mhz must be in (0, 1000], got " + std::to_string(clock_mhz));
  bdda::sc::FpgaBoardConfig config;
  // sc_time has 1 ps resolution: the clock period is rounded to whole picoseconds.
  config.fpga_clock = sc_core::sc_time(std::round(1e6 / clock_mhz), sc_core::SC_PS);
  if (config.fpga_clock * static_cast<double>(bdda::sc::FpgaBdda::kStrobeClocks) <
      config.dpram_access)
    throw ValidationError("--clock-mhz " + std::to_string(clock_mhz) +
                          ": the SRAM controller's strobe of " +
                          std::to_string(bdda::sc::FpgaBdda::kStrobeClocks) +
                          " clocks would be shorter than the IDT7024's access time of " +
                          config.dpram_access.to_string());
  const Job job = load_job(motion);
  limits::check_timed_run(job.feed, job.taps);  // the engine's own check is the same (docs/fpga.md)
  const Trace golden = run_buffered_dda(job.program, job.feed, job.taps);

  config.timer_period = sc_core::sc_time(std::round(job.dt_ms * 1e9), sc_core::SC_PS);
  bdda::sc::timer_pulse(config);  // refuses a clock too slow for the timer's pulse, with the reason
  bdda::rtl::FstOutput waves(fst);  // renamed onto --fst once complete
  config.fst_file = waves.writer_path();
  const bdda::sc::MotionProgram program = motion_program(job.program, job.feed, job.taps);
  const sc_core::sc_time limit = time_limit(config.timer_period, golden.samples.size());

  const auto r = bdda::sc::run_fpga_board(config, program, limit);
  waves.commit();
  nlohmann::json extra;
  extra["cycles"] = r.cycles;
  extra["evaluated_cycles"] = r.evaluated_cycles;
  extra["host_seconds"] = r.host_seconds;
  extra["simulated_seconds"] = r.simulated_seconds;
  extra["fpga_dpram_accesses"] = r.fpga_accesses;
  extra["fpga_busy_stalls"] = r.fpga_busy_stalls;
  extra["dpram_short_holds"] = r.short_holds;
  extra["dpram_ordering_violations"] = r.ordering_violations;
  extra["lost_timer_interrupts"] = r.lost_timer_interrupts;
  finish_board_command(
      motion, {"bdda board --fpga", "board-fpga", job, golden, r.samples, program.blocks.size(),
               r.host, r.timer_ticks, clock_mhz, std::move(extra),
               fpga_failed(r) ? "the FPGA did not finish: " + verdict(r) : ""});
}

}  // namespace bdda::cli
