// Host block splitting (contract §2) and the segment processor's integer length (contract §3).
#include "bdda/golden/blocks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "bdda/error.h"

namespace bdda {

std::int64_t round_div(std::int64_t num, std::int64_t den) {
  // Half away from zero: floor((2|num| + den) / (2 den)) with the sign of num.
  const std::int64_t mag = (2 * std::llabs(num) + den) / (2 * den);
  return num < 0 ? -mag : mag;
}

namespace {
// The mutation switches of the split rule (`bdda regress --mutations`, docs/regress.md "Mutation
// score"): BDDA_MUTATION names at most one; unset (always, outside that test) none is on.
bool mutation(const char* name) {
  static const std::string active = [] {
    const char* m = std::getenv("BDDA_MUTATION");
    return std::string(m ? m : "");
  }();
  return active == name;
}
}  // namespace

std::vector<Point> split_move(const Point& p, const Point& q) {
  static const bool extra_block = mutation("MUT_HOST_SPLIT_EXTRA_BLOCK");
  static const bool truncate = mutation("MUT_HOST_SPLIT_TRUNCATE");
  std::array<std::int64_t, 3> delta{};
  std::int64_t maxd = 0;
  for (int i = 0; i < 3; ++i) {
    delta[i] = static_cast<std::int64_t>(q[i]) - p[i];
    maxd = std::max<std::int64_t>(maxd, std::llabs(delta[i]));
  }
  std::int64_t k = std::max<std::int64_t>(1, (maxd + kMaxBlockDelta - 1) / kMaxBlockDelta);
  if (extra_block && k > 1) ++k;
  std::vector<Point> out;
  out.reserve(static_cast<std::size_t>(k));
  for (std::int64_t j = 1; j < k; ++j) {
    Point m;
    for (int i = 0; i < 3; ++i)
      m[i] = static_cast<std::int32_t>(p[i] +
                                       (truncate ? delta[i] * j / k : round_div(delta[i] * j, k)));
    out.push_back(m);
  }
  out.push_back(q);
  return out;
}

std::vector<Point> host_blocks(const std::vector<Point>& program_points) {
  std::vector<Point> blocks;
  for (std::size_t i = 1; i < program_points.size(); ++i) {
    auto part = split_move(program_points[i - 1], program_points[i]);
    blocks.insert(blocks.end(), part.begin(), part.end());
  }
  return blocks;
}

std::uint32_t isqrt_floor(std::uint32_t s) {
  // The double square root is within one of the answer for any 32-bit s; fix it up exactly.
  std::uint64_t r = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(s)));
  while (r * r > s) --r;
  while ((r + 1) * (r + 1) <= s) ++r;
  return static_cast<std::uint32_t>(r);
}

std::uint32_t integer_length(std::uint32_t s) {
  const std::uint32_t r = isqrt_floor(s);
  // round(sqrt(s)) = r + 1 iff sqrt(s) >= r + 1/2 iff s >= r^2 + r + 1/4 iff s - r^2 > r.
  return (s - r * r > r) ? r + 1 : r;
}

BlockGeometry block_geometry(const Point& a, const Point& end) {
  BlockGeometry g{};
  std::uint64_t s = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t d = static_cast<std::int64_t>(end[i]) - a[i];
    if (std::llabs(d) > kMaxBlockDelta)
      throw ValidationError(
          fmt::format("block to ({}, {}, {}) moves axis {} by {} BLU; the limit is {} per block",
                      end[0], end[1], end[2], "XYZ"[i], d, kMaxBlockDelta));
    g.delta[i] = static_cast<std::int32_t>(d);
    s += static_cast<std::uint64_t>(d * d);
  }
  g.squared = static_cast<std::uint32_t>(s);  // <= 3 * 32767^2 < 2^32
  g.length = integer_length(g.squared);
  return g;
}

}  // namespace bdda
