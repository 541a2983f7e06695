// MAIN's DDA (contract §3; paper Eqs. 16-21 with the register length l instead of l/f_r, since the
// DDA runs at 1 BLU per step).
#include "bdda/golden/dda.h"

#include <cstdlib>

namespace bdda {

std::uint32_t Dda::load(const Point& end) {
  const BlockGeometry g = block_geometry(a_, end);
  block_start_ = a_;
  d_ = g.delta;
  l_ = g.length;
  done_ = 0;
  remaining_ = l_;
  for (auto& q : q_) q = l_ / 2;
  return l_;
}

const Point& Dda::step() {
  for (int i = 0; i < 3; ++i) {
    q_[i] += static_cast<std::uint32_t>(std::abs(d_[i]));
    if (q_[i] >= l_) {
      q_[i] -= l_;
      a_[i] += d_[i] > 0 ? 1 : -1;
    }
  }
  ++done_;
  --remaining_;
  return a_;
}

Point Dda::peek(std::uint32_t k) const {
  Point p = block_start_;
  const std::uint64_t steps = static_cast<std::uint64_t>(done_) + k;
  for (int i = 0; i < 3; ++i) {
    const std::uint64_t ad = static_cast<std::uint64_t>(std::abs(d_[i]));
    const auto moved = static_cast<std::int32_t>((l_ / 2 + steps * ad) / l_);
    p[i] += d_[i] >= 0 ? moved : -moved;
  }
  return p;
}

void Dda::skip(std::uint32_t k) {
  a_ = peek(k);
  done_ += k;
  remaining_ -= k;
  const std::uint64_t steps = done_;
  for (int i = 0; i < 3; ++i)
    q_[i] = static_cast<std::uint32_t>(
        (l_ / 2 + steps * static_cast<std::uint64_t>(std::abs(d_[i]))) % l_);
}

std::vector<Point> dda_entries(const Point& start, const std::vector<Point>& blocks) {
  std::size_t total = 1;
  Point a = start;
  for (const auto& end : blocks) {
    total += block_geometry(a, end).length;
    a = end;
  }
  std::vector<Point> entries;
  entries.reserve(total);
  entries.push_back(start);
  Dda dda(start);
  for (const auto& end : blocks) {
    dda.load(end);
    while (dda.remaining() > 0) entries.push_back(dda.step());
  }
  return entries;
}

}  // namespace bdda
