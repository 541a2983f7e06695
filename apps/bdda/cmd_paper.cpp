// bdda paper: the main job: the paper's case through every path, with report, plots and waves.
#include <iostream>
#include <memory>

#include "bdda/report/paper.h"
#include "command.h"
#include "paper_paths.h"

namespace bdda::cli {
std::vector<report::VerificationPath>& paper_paths() {
  static std::vector<report::VerificationPath> paths;
  return paths;
}
}  // namespace bdda::cli

namespace {

bdda::cli::Command reg("paper", [](CLI::App& app) {
  auto o = std::make_shared<bdda::report::PaperOptions>();
  auto update_docs = std::make_shared<bool>(false);
  auto* sub = app.add_subcommand(
      "paper", "Reproduce the paper (du = 2e-4, 4e-4, 6e-4; bdda, refword, taylor) into a report");
  sub->add_option("--out", o->out_dir, "report folder")->capture_default_str();
  sub->add_flag("--update-docs", *update_docs, "also write the table to docs/reproduction.md");
  sub->add_option("--feed-mm-min", o->feed_mm_min, "feed")->capture_default_str();
  sub->add_option("--dt-ms", o->dt_ms, "sampling period")->capture_default_str();
  sub->add_option("--taps", o->taps, "feed filter taps")->capture_default_str();
  o->waves_program = BDDA_SOURCE_DIR "/examples/mixed.nc";
  sub->add_option("--waves-program", o->waves_program,
                  "G-code program whose waves each path writes ('' for none)")
      ->capture_default_str();
  sub->callback([o, update_docs] {
    if (*update_docs) o->docs_table = "docs/reproduction.md";
    o->paths = bdda::cli::paper_paths();
    std::cout << bdda::report::reproduce_paper(*o) << "\n";
  });
});

}  // namespace
