// bdda rtl: the FPGA variant (rtl/, verilated) on a program, checked against the golden model.
#include <iostream>
#include <memory>
#include <string>

#include "bdda/golden/analysis.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/fst_output.h"
#include "bdda/rtl/harness.h"
#include "command.h"
#include "motion_options.h"
#include "paper_paths.h"

namespace {

// The RTL column of `bdda paper`.
bdda::Trace paper_column(const bdda::Program& program, std::int32_t feed, int taps,
                         std::string* notes) {
  bdda::rtl::Options options;
  options.feed = feed;
  options.taps = taps;
  auto rtl = bdda::rtl::run_program(program, options);
  if (notes)
    *notes = std::to_string(rtl.clock_cycles) + " clocks at " +
             std::to_string(rtl.clocks_per_tick) + " per tick; underruns " +
             std::to_string(rtl.underruns) + ", rejected blocks " +
             std::to_string(rtl.rejected_blocks);
  return rtl.trace;
}
void paper_waves(const bdda::Program& program, std::int32_t feed, int taps,
                 const std::string& path) {
  bdda::rtl::Options options;
  options.feed = feed;
  options.taps = taps;
  bdda::rtl::FstOutput fst(path);  // renamed onto path once complete
  options.fst_path = fst.writer_path();
  bdda::rtl::run_program(program, options);
  fst.commit();
}
bdda::cli::PaperPath paper_path({"RTL (Verilator)", paper_column, paper_waves, "fst",
                                 "open with `gtkwave FILE waves/rtl.gtkw`"});

struct RtlArgs {
  bdda::cli::MotionOptions motion;
  std::string fst;
  std::uint32_t clocks_per_tick = 0;
};

bdda::cli::Command reg("rtl", [](CLI::App& app) {
  auto args = std::make_shared<RtlArgs>();
  auto* sub = app.add_subcommand(
      "rtl",
      "Verilated FPGA variant (rtl/bdda_top.v) on a program, compared with the golden model");
  bdda::cli::add_motion_options(sub, args->motion);
  sub->add_option("--fst", args->fst, "FST waves of the run (see waves/rtl.gtkw)");
  sub->add_option("--clocks-per-tick", args->clocks_per_tick,
                  "clocks per sampling period in the simulation, at least F + 16 (default: "
                  "128 + max(2 F, 1.25 F C / L), docs/fpga.md)");
  sub->callback([args] {
    const auto job = bdda::cli::load_job(args->motion);
    const auto plan = bdda::plan_blocks(job.program);
    bdda::rtl::Options options;
    options.feed = job.feed;
    options.taps = job.taps;
    bdda::rtl::FstOutput fst(args->fst);  // renamed onto --fst once complete
    options.fst_path = fst.writer_path();
    options.clocks_per_tick = args->clocks_per_tick;
    auto rtl = bdda::rtl::run_blocks(plan.start, plan.blocks, options);
    fst.commit();
    const auto golden = bdda::run_buffered_dda(job.program, job.feed, job.taps);
    const std::string divergence = bdda::first_divergence(golden, rtl.trace);
    bdda::write_trace_csv(args->motion.trace, rtl.trace);
    if (!args->motion.summary.empty()) {
      nlohmann::json json;
      if (divergence.empty()) {
        // Equal samples lie at equal places along the program: the golden positions serve for
        // the same error analyses as `bdda golden`.
        rtl.trace.position = golden.position;
        const auto errors = bdda::tick_errors(job.program, rtl.trace, job.feed);
        json =
            bdda::cli::summary_to_json(bdda::summarize(job.program, rtl.trace, errors, job.dt_ms));
      } else {
        json["points"] = job.program.points.size();
        json["blocks"] = plan.blocks.size();
        json["ticks"] = rtl.trace.samples.size();
      }
      json["method"] = "rtl";
      json["feed_blu_per_tick"] = job.feed;
      json["taps"] = job.taps;
      json["dt_ms"] = job.dt_ms;
      json["entries"] = rtl.entries;
      json["underruns"] = rtl.underruns;
      json["rejected_blocks"] = rtl.rejected_blocks;
      json["tick_overruns"] = rtl.tick_overruns;
      json["stream_overflows"] = rtl.stream_overflows;
      json["clock_cycles"] = rtl.clock_cycles;
      json["evaluated_cycles"] = rtl.evaluated_cycles;
      json["clocks_per_tick"] = rtl.clocks_per_tick;
      json["status"] = rtl.status;
      json["match"] = divergence.empty();
      json["first_divergence"] =
          divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(divergence);
      bdda::cli::write_json(args->motion.summary, json);
    }
    // Real-time failures are counted and fail the run even when the samples agree.
    if (rtl.tick_overruns > 0 || rtl.underruns > 0) {
      std::cerr << "bdda rtl: " << rtl.tick_overruns << " tick overruns and " << rtl.underruns
                << " underruns at " << rtl.clocks_per_tick << " clocks per tick\n";
      bdda::cli::exit_code() = 1;
    }
    if (!divergence.empty()) {
      std::cerr << "bdda rtl: the RTL differs from the golden model: " << divergence;
      if (rtl.underruns > 0)
        std::cerr << " (" << rtl.underruns << " underruns at " << rtl.clocks_per_tick
                  << " clocks per tick: MAIN could not stay F entries ahead; the ring holds "
                  << (1 << bdda::rtl::kRingLog2) << " entries and the filter keeps about (N-1) F/2 "
                  << "of them between r and r_raw)";
      std::cerr << "\n";
      bdda::cli::exit_code() = 1;
    }
  });
});

}  // namespace
