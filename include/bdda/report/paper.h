// `bdda paper`: the paper's experiment (Chang 2005, Sec. 5) reproduced for du = 2e-4, 4e-4,
// 6e-4 and the three interpolators, with a Markdown report, gnuplot figures and, for every other
// implementation that registers a path, its verdict against the golden trace.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"

namespace bdda::report {

// Another implementation of the buffered DDA (the DSP board, the RTL) run on the same program.
struct VerificationPath {
  std::string name;  // column title, e.g. "DSP board (SystemC)"
  // Returns the trace it produced; notes (cycle counts, errors) go into *notes.
  std::function<Trace(const Program& program, std::int32_t feed, int taps, std::string* notes)> run;
  // Optional: writes waves of a run to `path` (extension `wave_ext`) for `bdda paper`'s waves
  // section; `viewer_hint` says how to open them (e.g. the .gtkw save file).
  std::function<void(const Program& program, std::int32_t feed, int taps, const std::string& path)>
      waves;
  std::string wave_ext;
  std::string viewer_hint;
};

// This build's waves/ folder (save files) and build/waves (filters made from the firmware).
std::string built_gtkw_save_dir();
std::string built_gtkw_filter_dir();
// scripts/gtkwave-shot of this source tree.
std::string built_gtkw_shot();

struct PaperOptions {
  std::string out_dir = "build/report";
  std::string docs_table;  // when set, the comparison table is also written there
  double feed_mm_min = 12000;
  double dt_ms = 2;
  int taps = 16;
  std::vector<VerificationPath> paths;
  // The short program every path writes waves of (a full paper run would give 100s of MB).
  std::string waves_program;  // G-code file; empty: no waves
  // Where the GTKWave save files named in a path's viewer_hint ("waves/NAME.gtkw") and their
  // translate filters (*.gtkwf) are; `bdda paper` copies both next to the waves, the save
  // files pointing at the copied filters. Empty: not copied.
  std::string gtkw_save_dir;
  std::string gtkw_filter_dir;
  // GTKWave screenshots of each waves file with its save file (paper_screens.h), taken with
  // this script under xvfb-run; false: not taken, and the report says so.
  bool screenshots = true;
  std::string gtkw_shot = built_gtkw_shot();
};

struct PaperOutcome {
  std::string markdown;  // OUT/index.md
  std::string html;      // OUT/index.html: the same report as one self-contained page
  // One line per thing that went wrong: a path that differs from the golden trace or failed to
  // run, a golden number the contract fixes that came out different, waves that were not
  // written. Empty: the paper case holds on every path.
  std::vector<std::string> failures;
};

// Computes the golden runs, verifies every path against them, then renders OUT/index.md,
// OUT/index.html, OUT/*.png (+ .gp, .dat) and OUT/waves/.
PaperOutcome reproduce_paper(const PaperOptions& options);

}  // namespace bdda::report
