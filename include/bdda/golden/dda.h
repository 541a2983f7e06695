// The DDA of MAIN (contract §3): one 1-BLU step per call, three axes, add and compare.
#pragma once

#include <cstdint>
#include <vector>

#include "bdda/golden/blocks.h"
#include "bdda/golden/types.h"

namespace bdda {

class Dda {
 public:
  explicit Dda(const Point& start) : a_(start) {}

  // Loads the next block (ending at `end`); returns its length l (0: no motion, nothing written).
  std::uint32_t load(const Point& end);
  // Remaining steps of the current block.
  std::uint32_t remaining() const { return remaining_; }
  // One DDA step; requires remaining() > 0. Returns the new position (the next buffer entry).
  const Point& step();
  // The position after k more steps of the current block, without stepping (closed form of the
  // add-and-compare loop: a + sign(d) * floor((floor(l/2) + k|d|) / l) per axis).
  Point peek(std::uint32_t k) const;
  // Advances k steps at once (same result as k calls of step()).
  void skip(std::uint32_t k);
  const Point& position() const { return a_; }

 private:
  Point a_;
  Point block_start_{};
  std::array<std::int32_t, 3> d_{};
  std::array<std::uint32_t, 3> q_{};
  std::uint32_t l_ = 0;
  std::uint32_t done_ = 0;
  std::uint32_t remaining_ = 0;
};

// All ring-buffer entries of a block stream: entry 0 = start, entry n = position after n steps.
// For tests and small programs (the paper case has 1.26 M entries).
std::vector<Point> dda_entries(const Point& start, const std::vector<Point>& blocks);

}  // namespace bdda
