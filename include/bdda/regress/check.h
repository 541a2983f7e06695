// A path's outcome on a case and its verdict against the expectation (docs/regress.md
// "Comparison").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bdda/golden/trace.h"
#include "bdda/regress/expect.h"

namespace bdda::regress {

struct Outcome {
  std::string cls = "ok";  // the path's error class
  Trace trace;             // its samples
  std::string detail;      // how it ended, in words
  double seconds = 0;      // wall time of the run
};

struct Verdict {
  bool pass = false;
  std::string cls, expected_cls;
  Check check = Check::kEqual;
  std::size_t samples = 0, reference_samples = 0;
  std::string divergence;  // empty: none
  std::string detail;
  double seconds = 0;
};

// The test seam of docs/regress.md: +1 BLU on X of every sample whose X moved by >= 2 BLU.
void inject_fault(Trace& trace);

// Where `actual` stops being a prefix of `reference`, as a sentence; empty when it is one.
std::string prefix_divergence(const Trace& reference, const Trace& actual);

// Where the first samples of `actual` stop equalling `reference` (all of which it must have).
std::string head_divergence(const Trace& reference, const Trace& actual);

Verdict judge(const Expected& expected, const Outcome& outcome);
nlohmann::json to_json(const Verdict& v);

}  // namespace bdda::regress
