// bdda paper: the main job: the paper's case through every path, with report, plots and waves.
// Exits 1, naming each, when a path differs from the golden model or fails to run.
#include <iostream>
#include <memory>

#include "bdda/error.h"
#include "bdda/report/paper.h"
#include "command.h"
#include "paper_paths.h"

namespace bdda::cli {
std::vector<report::VerificationPath>& paper_paths() {
  static std::vector<report::VerificationPath> paths;
  return paths;
}
std::string& paper_firmware() {
  static std::string path;
  return path;
}
}  // namespace bdda::cli

namespace {

// The registered paths named by --path (all when none is named); an unknown name is an error
// that lists the known ones.
std::vector<bdda::report::VerificationPath> selected_paths(const std::vector<std::string>& names) {
  const auto& all = bdda::cli::paper_paths();
  if (names.empty()) return all;
  std::vector<bdda::report::VerificationPath> chosen;
  for (const auto& name : names) {
    bool found = false;
    for (const auto& p : all)
      if (p.name == name) {
        chosen.push_back(p);
        found = true;
      }
    if (!found) {
      std::string known;
      for (const auto& p : all) known += (known.empty() ? "'" : ", '") + p.name + "'";
      throw bdda::ValidationError("--path '" + name + "' is not a path of this bdda (known: " +
                                  (known.empty() ? "none" : known) + ")");
    }
  }
  return chosen;
}

bdda::cli::Command reg("paper", [](CLI::App& app) {
  auto o = std::make_shared<bdda::report::PaperOptions>();
  auto update_docs = std::make_shared<bool>(false);
  auto names = std::make_shared<std::vector<std::string>>();
  auto* sub = app.add_subcommand(
      "paper", "Reproduce the paper (du = 2e-4, 4e-4, 6e-4; bdda, refword, taylor) into a report");
  sub->add_option("--out", o->out_dir, "report folder")->capture_default_str();
  sub->add_flag("--update-docs", *update_docs, "also write the table to docs/reproduction.md");
  sub->add_option("--feed-mm-min", o->feed_mm_min, "feed")->capture_default_str();
  sub->add_option("--dt-ms", o->dt_ms, "sampling period")->capture_default_str();
  sub->add_option("--taps", o->taps, "feed filter taps")->capture_default_str();
  o->waves_program = BDDA_SOURCE_DIR "/examples/mixed.nc";
  o->gtkw_save_dir = bdda::report::built_gtkw_save_dir();
  o->gtkw_filter_dir = bdda::report::built_gtkw_filter_dir();
  sub->add_option("--waves-program", o->waves_program,
                  "G-code program whose waves each path writes ('' for none)")
      ->capture_default_str();
  auto no_screens = std::make_shared<bool>(false);
  sub->add_flag("--no-screenshots", *no_screens,
                "take no GTKWave screenshots of the waves (the report says so)");
  sub->add_option("--path", *names,
                  "check only this path (repeatable; e.g. 'DSP board (SystemC)'); default: all");
  sub->add_option("--firmware", bdda::cli::paper_firmware(),
                  "firmware image or .asm source for the DSP board path (default: the built one)");
  sub->callback([o, update_docs, names, no_screens] {
    o->screenshots = !*no_screens;
    if (*update_docs) o->docs_table = "docs/reproduction.md";
    o->paths = selected_paths(*names);
    const auto outcome = bdda::report::reproduce_paper(*o);
    std::cout << outcome.markdown << "\n" << outcome.html << "\n";
    for (const auto& failure : outcome.failures)
      std::cerr << "bdda paper: FAILED: " << failure << "\n";
    bdda::cli::exit_code() = outcome.failures.empty() ? 0 : 1;
  });
});

}  // namespace
