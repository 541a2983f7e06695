// The host's samples as a golden-model trace: the one conversion every board run, test and
// bench uses to compare a board with the golden model (docs/contract.md §4: the trace is
// (t, R, v), one sample per tick). Header-only: it needs the Trace type, not the golden library.
#pragma once

#include <vector>

#include "bdda/golden/trace.h"
#include "host/host.h"

namespace bdda::sc {

inline Trace to_trace(const std::vector<HostSample>& samples) {
  Trace t;
  t.samples.reserve(samples.size());
  for (const auto& s : samples) t.samples.push_back({s.t, {s.x, s.y, s.z}, s.v});
  return t;
}

}  // namespace bdda::sc
