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

struct PaperOptions {
  std::string out_dir = "build/report";
  std::string docs_table;  // when set, the comparison table is also written there
  double feed_mm_min = 12000;
  double dt_ms = 2;
  int taps = 16;
  std::vector<VerificationPath> paths;
  // The short program every path writes waves of (a full paper run would give 100s of MB).
  std::string waves_program;  // G-code file; empty: no waves
};

// Writes OUT/index.md, OUT/*.png (+ .gp, .dat) and returns the path of index.md.
std::string reproduce_paper(const PaperOptions& options);

}  // namespace bdda::report
