// bdda board: the program through host -> IDT7024 -> ADSP-21062 (ISS running firmware/bdda.asm)
// and back, simulated in SystemC, checked against the golden model. Also the "DSP board
// (SystemC)" path of `bdda paper`.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "bdda/error.h"
#include "bdda/golden/analysis.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "bdda_firmware_paths.h"
#include "board/board_run.h"
#include "command.h"
#include "dpram_protocol.h"
#include "motion_options.h"
#include "paper_paths.h"

namespace {

struct BoardArgs {
  bdda::cli::MotionOptions motion;
  double clock_mhz = 40;
  std::string vcd;
  std::string firmware;
};

// The firmware: the image assembled at build time, else the source compiled in (assembled now).
bdda::sharc::Image firmware_image(const std::string& override_path) {
  if (!override_path.empty()) return bdda::sc::load_firmware(override_path, BDDA_FIRMWARE_DIR);
  if (std::filesystem::exists(BDDA_FIRMWARE_IMAGE))
    return bdda::sc::load_firmware(BDDA_FIRMWARE_IMAGE);
  return bdda::sc::load_firmware(BDDA_FIRMWARE_SOURCE, BDDA_FIRMWARE_DIR);
}

struct BoardJob {
  bdda::sc::BoardConfig config;
  bdda::sc::MotionProgram program;
  sc_core::sc_time limit;
};

BoardJob make_job(const bdda::Program& program, std::int32_t feed, int taps, double dt_ms,
                  double clock_mhz, std::size_t expected_ticks) {
  if (!(clock_mhz > 0 && clock_mhz <= 1000))
    throw bdda::ValidationError("--clock-mhz must be in (0, 1000], got " +
                                std::to_string(clock_mhz));
  if (feed < 1 || feed > DP_FEED_MAX)
    throw bdda::ValidationError("F = " + std::to_string(feed) + " BLU/tick is outside 1.." +
                                std::to_string(DP_FEED_MAX) + ", the DSP's budget");
  BoardJob j;
  // sc_time has 1 ps resolution: the clock period is rounded to whole picoseconds.
  j.config.dsp_clock = sc_core::sc_time(std::round(1e6 / clock_mhz), sc_core::SC_PS);
  j.config.timer_period = sc_core::sc_time(std::round(dt_ms * 1e9), sc_core::SC_PS);
  const auto plan = bdda::plan_blocks(program);
  j.program.start = {plan.start[0], plan.start[1], plan.start[2]};
  for (const auto& b : plan.blocks) j.program.blocks.push_back({b[0], b[1], b[2]});
  j.program.feed = static_cast<std::uint16_t>(feed);
  j.program.taps_log2 = static_cast<std::uint16_t>(bdda::taps_log2(taps));
  // Generous: the golden number of ticks, twice, plus boot and filling.
  j.limit = j.config.timer_period * (2.0 * static_cast<double>(expected_ticks) + 1000) +
            sc_core::sc_time(1, sc_core::SC_SEC);
  return j;
}

bdda::Trace to_trace(const std::vector<bdda::sc::HostSample>& samples) {
  bdda::Trace t;
  for (const auto& s : samples) t.samples.push_back({s.t, {s.x, s.y, s.z}, s.v});
  return t;
}

bool dsp_failed(const bdda::sc::BoardRun& r) {
  return !r.dsp_error.empty() || r.host.stop != bdda::sc::HostStop::done;
}

std::string dsp_verdict(const bdda::sc::BoardRun& r) {
  if (!r.dsp_error.empty()) return "ISS stopped: " + r.dsp_error;
  if (r.host.stop == bdda::sc::HostStop::running)
    return "the simulation reached its time limit (" + std::to_string(r.simulated_seconds) +
           " s) before the host finished";
  std::string s = std::string("host: ") + bdda::sc::to_string(r.host.stop) + " (" + r.host.detail +
                  "), DSP status " +
                  bdda::dpram::to_string(static_cast<bdda::dpram::Status>(r.host.dsp_status)) +
                  ", error " +
                  bdda::dpram::to_string(static_cast<bdda::dpram::Error>(r.host.dsp_error));
  if (r.host.dsp_error != DP_E_NONE) s += " (arg " + std::to_string(r.host.dsp_error_arg) + ")";
  return s;
}

// `bdda paper` runs three programs in one process, but SystemC elaborates once per process:
// each board run happens in a child, which hands its trace back in a temporary CSV file.
bdda::Trace run_in_child(const BoardJob& job, const bdda::sharc::Image& image, std::string* notes) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = (dir / ("bdda_board_" + std::to_string(::getpid()))).string();
  const std::string csv = stem + ".csv", note = stem + ".txt";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    int code = 1;
    try {
      const auto r = bdda::sc::run_board(job.config, job.program, image, job.limit);
      bdda::write_trace_csv(csv, to_trace(r.samples));
      std::ofstream(note) << r.cycles << " cycles, " << r.instructions << " instructions, "
                          << r.host.underruns << " underruns, "
                          << std::to_string(r.host_seconds).substr(0, 5) << " s"
                          << (dsp_failed(r) ? "; " + dsp_verdict(r) : std::string());
      code = 0;
    } catch (const std::exception& e) {
      std::ofstream(note) << e.what();
    }
    std::fflush(nullptr);
    std::_Exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::string text;
  {
    std::ifstream in(note);
    std::getline(in, text);
  }
  std::filesystem::remove(note);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(csv);
    throw std::runtime_error("board simulation failed: " + text);
  }
  if (notes) *notes = text;
  bdda::Trace t = bdda::read_trace_csv(csv);
  std::filesystem::remove(csv);
  return t;
}

BoardJob paper_job(const bdda::Program& program, std::int32_t feed, int taps) {
  const auto golden_ticks = bdda::run_buffered_dda(program, feed, taps).samples.size();
  return make_job(program, feed, taps, 2, 40, golden_ticks);
}

bdda::cli::PaperPath paper_path(
    {"DSP board (SystemC)",
     [](const bdda::Program& program, std::int32_t feed, int taps, std::string* notes) {
       return run_in_child(paper_job(program, feed, taps), firmware_image(""), notes);
     },
     [](const bdda::Program& program, std::int32_t feed, int taps, const std::string& path) {
       auto job = paper_job(program, feed, taps);
       job.config.vcd_file = path;
       run_in_child(job, firmware_image(""), nullptr);
     },
     "vcd", "open with `gtkwave FILE waves/board.gtkw`"});

bdda::cli::Command reg("board", [](CLI::App& app) {
  auto args = std::make_shared<BoardArgs>();
  auto* sub = app.add_subcommand(
      "board",
      "SystemC board (host, IDT7024, timer, ADSP-21062 ISS running firmware/bdda.asm) on a "
      "program, compared with the golden model");
  bdda::cli::add_motion_options(sub, args->motion);
  sub->add_option("--clock-mhz", args->clock_mhz, "DSP clock (CLKIN) in MHz")
      ->capture_default_str();
  sub->add_option("--vcd", args->vcd, "VCD waves of the run (see waves/board.gtkw)");
  sub->add_option("--firmware", args->firmware,
                  "firmware image or .asm source (default: firmware/bdda.asm, built with bdda)");
  sub->callback([args] {
    const auto job = bdda::cli::load_job(args->motion);
    const auto golden = bdda::run_buffered_dda(job.program, job.feed, job.taps);
    auto board = make_job(job.program, job.feed, job.taps, job.dt_ms, args->clock_mhz,
                          golden.samples.size());
    board.config.vcd_file = args->vcd;
    const auto image = firmware_image(args->firmware);
    const auto r = bdda::sc::run_board(board.config, board.program, image, board.limit);
    bdda::Trace trace = to_trace(r.samples);
    const std::string divergence = bdda::first_divergence(golden, trace);
    bdda::write_trace_csv(args->motion.trace, trace);
    if (!args->motion.summary.empty()) {
      nlohmann::json json;
      if (divergence.empty()) {
        trace.position = golden.position;
        const auto errors = bdda::tick_errors(job.program, trace, job.feed);
        json = bdda::cli::summary_to_json(bdda::summarize(job.program, trace, errors, job.dt_ms));
      } else {
        json["points"] = job.program.points.size();
        json["blocks"] = board.program.blocks.size();
        json["ticks"] = trace.samples.size();
      }
      json["method"] = "board";
      json["feed_blu_per_tick"] = job.feed;
      json["taps"] = job.taps;
      json["dt_ms"] = job.dt_ms;
      json["clock_mhz"] = args->clock_mhz;
      json["match"] = divergence.empty();
      json["first_divergence"] =
          divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(divergence);
      json["cycles"] = r.cycles;
      json["instructions"] = r.instructions;
      json["host_seconds"] = r.host_seconds;
      json["simulated_seconds"] = r.simulated_seconds;
      json["dsp_status"] =
          bdda::dpram::to_string(static_cast<bdda::dpram::Status>(r.host.dsp_status));
      json["dsp_error"] = bdda::dpram::to_string(static_cast<bdda::dpram::Error>(r.host.dsp_error));
      json["dsp_error_code"] = r.host.dsp_error;
      json["dsp_error_arg"] = r.host.dsp_error_arg;
      json["iss_error"] =
          r.dsp_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.dsp_error);
      json["host_stop"] = bdda::sc::to_string(r.host.stop);
      json["host_detail"] = r.host.detail;
      json["underruns"] = r.host.underruns;
      json["ticks"] = r.host.dsp_ticks;     // ticks of motion the DSP counted (DP_TICKS)
      json["timer_ticks"] = r.timer_ticks;  // expiries of the board timer, boot included
      json["samples"] = r.samples.size();
      json["blocks_sent"] = r.host.blocks_sent;
      json["dsp_external_accesses"] = r.dsp_accesses;
      json["dsp_busy_stalls"] = r.dsp_busy_stalls;
      json["dsp_busy_unheld"] = r.dsp_busy_unheld;
      json["dpram_ordering_violations"] = r.ordering_violations;
      json["block_slots"] = r.block_slots;
      json["sample_slots"] = r.sample_slots;
      bdda::cli::write_json(args->motion.summary, json);
    }
    bool failed = false;
    if (dsp_failed(r)) {
      std::cerr << "bdda board: the DSP did not finish: " << dsp_verdict(r) << "\n";
      failed = true;
    }
    if (!divergence.empty()) {
      std::cerr << "bdda board: the board differs from the golden model: " << divergence << "\n";
      failed = true;
    }
    bdda::cli::exit_code() = failed ? 1 : 0;
  });
});

}  // namespace

// libsystemc.so refers to sc_main (its own main() calls it). `bdda` has its own main() and
// starts the kernel with sc_start(), so this one is never called; it only satisfies the link.
int sc_main(int, char*[]) {
  return 1;
}
