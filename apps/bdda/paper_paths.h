// Registry of the implementations `bdda paper` checks against the golden trace (the DSP board,
// the RTL): each part's cmd_*.cpp adds one with a static PaperPath object.
#pragma once

#include <vector>

#include "bdda/report/paper.h"

namespace bdda::cli {

std::vector<report::VerificationPath>& paper_paths();

struct PaperPath {
  explicit PaperPath(report::VerificationPath path) { paper_paths().push_back(std::move(path)); }
};

}  // namespace bdda::cli
