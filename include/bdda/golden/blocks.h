// The host's blocks and the segment processor's integer arithmetic (contract §2, §3).
#pragma once

#include <cstdint>
#include <vector>

#include "bdda/golden/types.h"

namespace bdda {

// rnd(num / den) with exact rational rounding half away from zero; den > 0.
std::int64_t round_div(std::int64_t num, std::int64_t den);

// Contract §2: splits P->Q into k = ceil(max|delta| / 32767) sub-blocks; returns the k end points
// (the last is Q). A move within the limit returns {Q}.
std::vector<Point> split_move(const Point& p, const Point& q);

// The host's block stream for a program: every segment split as above. Block i ends at blocks[i].
std::vector<Point> host_blocks(const std::vector<Point>& program_points);

// floor(sqrt(s)) exactly, for any 32-bit s.
std::uint32_t isqrt_floor(std::uint32_t s);
// Contract §3: l = round(sqrt(s)) in integers: r = floor(sqrt(s)); l = r + 1 if s - r^2 > r.
std::uint32_t integer_length(std::uint32_t s);

// Deltas and length of one block from a to end. Throws ValidationError when an axis exceeds
// kMaxBlockDelta (the DSP and the RTL reject such a block).
struct BlockGeometry {
  std::array<std::int32_t, 3> delta;
  std::uint32_t squared;  // s = dx^2 + dy^2 + dz^2
  std::uint32_t length;   // l
};
BlockGeometry block_geometry(const Point& a, const Point& end);

}  // namespace bdda
