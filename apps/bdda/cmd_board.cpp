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
#include <optional>

#include "bdda/error.h"
#include "bdda/golden/analysis.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "bdda/io/output_file.h"
#include "bdda/limits.h"
#include "bdda_firmware_paths.h"
#include "board/board_run.h"
#include "board_fpga.h"
#include "board_job.h"
#include "command.h"
#include "dpram_protocol.h"
#include "flags_csv.h"
#include "motion_options.h"
#include "paper_paths.h"
#include "timing_option.h"

namespace {

using bdda::cli::BoardJob;
using bdda::cli::dsp_failed;
using bdda::cli::dsp_verdict;
using bdda::cli::firmware_image;
using bdda::cli::make_job;
using bdda::cli::run_in_child;
using bdda::sc::to_trace;

struct BoardArgs {
  bdda::cli::MotionOptions motion;
  double clock_mhz = 40;
  std::string vcd;
  std::string firmware;
  bool fpga = false;      // the FPGA variant (cmd_board_fpga.cpp) in the DSP's place
  std::string fst;        // its FST waves
  std::string timing;     // --timing FILE
  std::string flags_csv;  // --flags-csv FILE
};

BoardJob paper_job(const bdda::Program& program, std::int32_t feed, int taps) {
  const auto golden_ticks = bdda::run_buffered_dda(program, feed, taps).samples.size();
  return make_job(program, feed, taps, 2, 40, golden_ticks);
}

bdda::cli::PaperPath paper_path(
    {"DSP board (SystemC)",
     [](const bdda::Program& program, std::int32_t feed, int taps, std::string* notes) {
       return run_in_child(paper_job(program, feed, taps),
                           firmware_image(bdda::cli::paper_firmware()), notes);
     },
     [](const bdda::Program& program, std::int32_t feed, int taps, const std::string& path) {
       auto job = paper_job(program, feed, taps);
       bdda::io::OutputFile vcd(path);
       job.config.vcd_file = vcd.temp_path();
       run_in_child(job, firmware_image(bdda::cli::paper_firmware()), nullptr);
       vcd.commit_external();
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
  sub->add_flag("--fpga", args->fpga,
                "the FPGA board: rtl/fpga/bdda_board_top.v (verilated) in the DSP's place, "
                "--clock-mhz is its clock (default 50)");
  sub->add_option("--fst", args->fst, "with --fpga: FST waves (see waves/fpga_board.gtkw)");
  bdda::cli::add_timing_option(sub, args->timing);
  sub->add_option("--flags-csv", args->flags_csv,
                  "the DSP's FLAG pins as a sigrok-cli CSV (firmware built with -D BDDA_ISR_FLAG "
                  "-D BDDA_MAIN_FLAG: FLAG0 high during the timer ISR, FLAG1 during the segment "
                  "processor, FLAG2 during a DDA loop), for `bdda budget --compare`");
  sub->callback([args, sub] {
    if (args->fpga) {
      if (!args->vcd.empty() || !args->firmware.empty() || !args->timing.empty() ||
          !args->flags_csv.empty())
        throw bdda::ValidationError(
            "--vcd, --firmware and --timing are for the DSP board, not --fpga");
      bdda::cli::check_outputs(args->motion, {}, {{"--fst", args->fst}});
      bdda::cli::run_fpga_board_command(
          args->motion, sub->count("--clock-mhz") ? args->clock_mhz : 50.0, args->fst);
      return;
    }
    if (!args->fst.empty())
      throw bdda::ValidationError("--fst is for --fpga (the DSP board: --vcd)");
    bdda::cli::check_outputs(args->motion, {{"--firmware", args->firmware}},
                             {{"--vcd", args->vcd}, {"--flags-csv", args->flags_csv}});
    const auto job = bdda::cli::load_job(args->motion);
    // The bound of firmware/bdda.asm's ring; another image (--firmware) answers for itself.
    if (args->firmware.empty()) bdda::limits::check_timed_run(job.feed, job.taps);
    const auto golden = bdda::run_buffered_dda(job.program, job.feed, job.taps);
    auto board = make_job(job.program, job.feed, job.taps, job.dt_ms, args->clock_mhz,
                          golden.samples.size());
    board.config.timing = bdda::cli::timing_profile(args->timing).profile;
    // --flags-csv: the firmware with its calibration flags, and a VCD (the flags come from it).
    const auto image = args->flags_csv.empty() || !args->firmware.empty()
                           ? firmware_image(args->firmware)
                           : firmware_image("", {{"BDDA_ISR_FLAG", "1"}, {"BDDA_MAIN_FLAG", "1"}});
    std::optional<bdda::io::OutputFile> vcd;
    if (!args->vcd.empty()) {
      vcd.emplace(args->vcd);
    } else if (!args->flags_csv.empty()) {
      // The flags come from a VCD that is not asked for: a temporary in the temp folder that
      // is never committed (removed on return, and on SIGINT/SIGTERM like every temporary).
      vcd.emplace((std::filesystem::temp_directory_path() / "bdda_flags.vcd").string());
    }
    if (vcd) board.config.vcd_file = vcd->temp_path();  // renamed onto --vcd once complete
    const auto r = bdda::sc::run_board(board.config, board.program, image, board.limit);
    if (!args->flags_csv.empty())
      bdda::cli::vcd_flags_to_sigrok_csv(board.config.vcd_file, args->flags_csv,
                                         args->clock_mhz * 1e6);
    if (!args->vcd.empty()) vcd->commit_external();
    nlohmann::json extra;
    extra["cycles"] = r.cycles;
    extra["instructions"] = r.instructions;
    extra["cycles_by_cause"] = bdda::cli::causes_json(r.cycles_by_cause);
    extra["timing_profile"] = args->timing.empty() ? "default" : args->timing;
    extra["host_seconds"] = r.host_seconds;
    extra["simulated_seconds"] = r.simulated_seconds;
    extra["iss_error"] =
        r.dsp_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.dsp_error);
    extra["dsp_external_accesses"] = r.dsp_accesses;
    extra["dsp_busy_stalls"] = r.dsp_busy_stalls;
    extra["dsp_busy_unheld"] = r.dsp_busy_unheld;
    extra["dpram_ordering_violations"] = r.ordering_violations;
    extra["lost_timer_interrupts"] = r.lost_timer_interrupts;
    extra["block_slots"] = r.block_slots;
    extra["sample_slots"] = r.sample_slots;
    bdda::cli::finish_board_command(
        args->motion, {"bdda board", "board", job, golden, r.samples, board.program.blocks.size(),
                       r.host, r.timer_ticks, args->clock_mhz, std::move(extra),
                       dsp_failed(r) ? "the DSP did not finish: " + dsp_verdict(r) : ""});
  });
});

}  // namespace

// libsystemc.so refers to sc_main (its own main() calls it). `bdda` has its own main() and
// starts the kernel with sc_start(), so this one is never called; it only satisfies the link.
int sc_main(int, char*[]) {
  return 1;
}
