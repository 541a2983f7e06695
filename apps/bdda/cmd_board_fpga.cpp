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
#include "board_fpga.h"
#include "board_job.h"
#include "command.h"
#include "dpram_protocol.h"
#include "fpga/fpga_board.h"
#include "paper_paths.h"

namespace bdda::cli {

namespace {

std::string verdict(const bdda::sc::FpgaBoardRun& r) {
  if (r.host.stop == bdda::sc::HostStop::running)
    return "the simulation reached its time limit (" + std::to_string(r.simulated_seconds) +
           " s) before the host finished";
  std::string s = std::string("host: ") + bdda::sc::to_string(r.host.stop) + " (" + r.host.detail +
                  "), FPGA status " +
                  bdda::dpram::to_string(static_cast<bdda::dpram::Status>(r.host.dsp_status)) +
                  ", error " +
                  bdda::dpram::to_string(static_cast<bdda::dpram::Error>(r.host.dsp_error));
  if (r.host.dsp_error != DP_E_NONE) s += " (arg " + std::to_string(r.host.dsp_error_arg) + ")";
  return s;
}

bdda::sc::MotionProgram motion_program(const Program& program, std::int32_t feed, int taps) {
  const BlockPlan plan = plan_blocks(program);
  bdda::sc::MotionProgram m;
  m.start = {plan.start[0], plan.start[1], plan.start[2]};
  for (const auto& b : plan.blocks) m.blocks.push_back({b[0], b[1], b[2]});
  m.feed = static_cast<std::uint16_t>(feed);
  m.taps_log2 = static_cast<std::uint16_t>(taps_log2(taps));
  return m;
}

// Generous: the golden number of ticks, twice, plus boot and filling.
sc_core::sc_time time_limit(const bdda::sc::FpgaBoardConfig& config, std::size_t golden_ticks) {
  return config.timer_period * (2.0 * static_cast<double>(golden_ticks) + 1000) +
         sc_core::sc_time(1, sc_core::SC_SEC);
}

// The "FPGA board (SystemC)" column of `bdda paper` (50 MHz, 2 ms): each run in a child process,
// since SystemC elaborates once per process.
std::string paper_run(const Program& program, std::int32_t feed, int taps, const std::string& fst) {
  return in_child([&] {
    bdda::sc::FpgaBoardConfig config;
    config.fst_file = fst;
    const auto golden_ticks = run_buffered_dda(program, feed, taps).samples.size();
    const auto r = bdda::sc::run_fpga_board(config, motion_program(program, feed, taps),
                                            time_limit(config, golden_ticks));
    std::ostringstream out;
    out << r.cycles << " clocks (" << r.evaluated_cycles << " evaluated), " << r.fpga_accesses
        << " DPRAM accesses, " << r.host.underruns << " underruns, "
        << std::to_string(r.host_seconds).substr(0, 5) << " s"
        << (r.host.stop != bdda::sc::HostStop::done ? "; " + verdict(r) : std::string()) << "\n";
    write_trace_csv(out, to_trace(r.samples));
    return out.str();
  });
}

PaperPath paper_path({"FPGA board (SystemC)",
                      [](const Program& program, std::int32_t feed, int taps, std::string* notes) {
                        const std::string text = paper_run(program, feed, taps, "");
                        const auto eol = text.find('\n');
                        if (notes) *notes = text.substr(0, eol);
                        std::istringstream csv(eol == std::string::npos ? std::string()
                                                                        : text.substr(eol + 1));
                        return read_trace_csv(csv, "FPGA board trace");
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
  if (job.feed < 1 || job.feed > DP_FEED_MAX)
    throw ValidationError("F = " + std::to_string(job.feed) + " BLU/tick is outside 1.." +
                          std::to_string(DP_FEED_MAX) + ", the protocol's limit");
  const Trace golden = run_buffered_dda(job.program, job.feed, job.taps);

  config.fst_file = fst;
  config.timer_period = sc_core::sc_time(std::round(job.dt_ms * 1e9), sc_core::SC_PS);
  const bdda::sc::MotionProgram program = motion_program(job.program, job.feed, job.taps);
  const sc_core::sc_time limit = time_limit(config, golden.samples.size());

  const auto r = bdda::sc::run_fpga_board(config, program, limit);
  Trace trace = to_trace(r.samples);
  const std::string divergence = first_divergence(golden, trace);
  write_trace_csv(motion.trace, trace);
  if (!motion.summary.empty()) {
    nlohmann::json json;
    if (divergence.empty()) {
      trace.position = golden.position;
      const auto errors = tick_errors(job.program, trace, job.feed);
      json = summary_to_json(summarize(job.program, trace, errors, job.dt_ms));
    } else {
      json["points"] = job.program.points.size();
      json["blocks"] = program.blocks.size();
    }
    json["method"] = "board-fpga";
    json["feed_blu_per_tick"] = job.feed;
    json["taps"] = job.taps;
    json["dt_ms"] = job.dt_ms;
    json["clock_mhz"] = clock_mhz;
    json["match"] = divergence.empty();
    json["first_divergence"] =
        divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(divergence);
    json["cycles"] = r.cycles;
    json["evaluated_cycles"] = r.evaluated_cycles;
    json["host_seconds"] = r.host_seconds;
    json["simulated_seconds"] = r.simulated_seconds;
    json["dsp_status"] =
        bdda::dpram::to_string(static_cast<bdda::dpram::Status>(r.host.dsp_status));
    json["dsp_error"] = bdda::dpram::to_string(static_cast<bdda::dpram::Error>(r.host.dsp_error));
    json["dsp_error_code"] = r.host.dsp_error;
    json["dsp_error_arg"] = r.host.dsp_error_arg;
    json["host_stop"] = bdda::sc::to_string(r.host.stop);
    json["host_detail"] = r.host.detail;
    json["underruns"] = r.host.underruns;
    json["ticks"] = r.host.dsp_ticks;     // ticks of motion the FPGA counted (DP_TICKS)
    json["timer_ticks"] = r.timer_ticks;  // expiries of the board timer, boot included
    json["samples"] = r.samples.size();
    json["blocks_sent"] = r.host.blocks_sent;
    json["fpga_dpram_accesses"] = r.fpga_accesses;
    json["fpga_busy_stalls"] = r.fpga_busy_stalls;
    json["dpram_short_holds"] = r.short_holds;
    json["dpram_ordering_violations"] = r.ordering_violations;
    write_json(motion.summary, json);
  }
  bool failed = false;
  if (r.host.stop != bdda::sc::HostStop::done) {
    std::cerr << "bdda board --fpga: the FPGA did not finish: " << verdict(r) << "\n";
    failed = true;
  }
  if (!divergence.empty()) {
    std::cerr << "bdda board --fpga: the board differs from the golden model: " << divergence
              << "\n";
    failed = true;
  }
  exit_code() = failed ? 1 : 0;
}

}  // namespace bdda::cli
