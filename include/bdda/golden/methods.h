// The three interpolators compared in the paper, each producing a trace of the same form.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"

namespace bdda {

enum class Method { kBufferedDda, kRefWord, kTaylor };
Method parse_method(const std::string& name);  // "bdda" | "refword" | "taylor"
std::string method_name(Method m);

struct MotionParams {
  double du = 4e-4;
  double feed_mm_min = 12000;  // overrides the program's F when set on the command line
  double dt_ms = 2;
  int taps = 16;
};

// What the buffered DDA needs, derived from a program: the host's blocks and the DDA's totals.
struct BlockPlan {
  Point start;
  std::vector<Point> blocks;              // after host splitting
  std::vector<std::uint32_t> lengths;     // l of each block
  std::vector<std::int64_t> segment_end;  // entry index N_m at the end of program segment m
  std::int64_t total = 0;                 // L
  std::int64_t zero_length_blocks = 0;
};
BlockPlan plan_blocks(const Program& program);

// Contract §3-§4 with an infinitely fast MAIN (the trace does not depend on timing).
Trace run_buffered_dda(const Program& program, std::int32_t feed, int taps);
// The same for the host's stream as given: P0 = start, then each block's end point (no
// splitting: every block within contract §2).
Trace golden_of_blocks(const Point& start, const std::vector<Point>& blocks, std::int32_t feed,
                       int taps);
// Contract §6: reference-word interpolation (paper Eqs. 6-8), one segment at a time.
Trace run_refword(const Program& program, std::int32_t feed);
// Contract §6: real-time NURBS with the two-term Taylor expansion of u(t) (paper Eq. 23).
// The program must be one NURBS curve; throws ValidationError otherwise.
Trace run_taylor(const Program& program, std::int32_t feed);

Trace run_method(Method method, const Program& program, std::int32_t feed, int taps);

// The longest trace a method makes (2^24 ticks: 9.3 h at 2 ms, about 0.5 GB in memory); each
// method refuses, before it starts, a program and feed that would need more.
inline constexpr std::int64_t kMaxTraceTicks = std::int64_t{1} << 24;

}  // namespace bdda
