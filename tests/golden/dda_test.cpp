#include "bdda/golden/dda.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

using namespace bdda;

namespace {
Point random_end(std::mt19937& rng, const Point& a) {
  std::uniform_int_distribution<std::int32_t> d(-kMaxBlockDelta, kMaxBlockDelta);
  std::uniform_int_distribution<int> zero(0, 5);
  Point e = a;
  for (int i = 0; i < 3; ++i) e[i] += zero(rng) == 0 ? 0 : d(rng) / (1 + zero(rng) * 300);
  return e;
}
}  // namespace

// Contract §3: after the l steps a equals the block end exactly, and every step moves each axis
// by at most one BLU; random blocks in all octants (and on the axes).
TEST(Dda, EndsExactlyOnEveryBlockEnd) {
  std::mt19937 rng(5);
  Point a{0, 0, 0};
  Dda dda(a);
  for (int b = 0; b < 3000; ++b) {
    const Point end = random_end(rng, a);
    const std::uint32_t l = dda.load(end);
    EXPECT_EQ(l, block_geometry(a, end).length);
    Point prev = a;
    for (std::uint32_t k = 0; k < l; ++k) {
      const Point& p = dda.step();
      for (int i = 0; i < 3; ++i) ASSERT_LE(std::abs(p[i] - prev[i]), 1);
      prev = p;
    }
    ASSERT_EQ(dda.position(), end) << "block " << b;
    a = end;
  }
}

TEST(Dda, AllOctantsExplicitly) {
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 0, 1}) {
        const Point end{sx * 1234, sy * 567, sz * 89};
        Dda dda({0, 0, 0});
        const auto l = dda.load(end);
        for (std::uint32_t k = 0; k < l; ++k) dda.step();
        EXPECT_EQ(dda.position(), end);
      }
}

// The closed form used by the fast trace generator equals the add-and-compare loop, step by step.
TEST(Dda, PeekAndSkipEqualStepping) {
  std::mt19937 rng(9);
  Point a{100, -100, 7};
  for (int b = 0; b < 300; ++b) {
    const Point end = random_end(rng, a);
    Dda stepper(a), jumper(a);
    const auto l = stepper.load(end);
    jumper.load(end);
    std::uniform_int_distribution<std::uint32_t> chunk(1, 97);
    std::uint32_t done = 0;
    while (done < l) {
      const std::uint32_t k = std::min(chunk(rng), l - done);
      const Point peeked = jumper.peek(k);
      for (std::uint32_t i = 0; i < k; ++i) stepper.step();
      ASSERT_EQ(peeked, stepper.position());
      jumper.skip(k);
      ASSERT_EQ(jumper.position(), stepper.position());
      done += k;
    }
    a = end;
  }
}

TEST(Dda, ZeroLengthBlockWritesNothing) {
  const auto e = dda_entries({5, 5, 5}, {{5, 5, 5}, {8, 9, 5}, {8, 9, 5}});
  ASSERT_EQ(e.size(), 6u);  // entry 0 = P0, then l = 5 entries
  EXPECT_EQ(e.front(), (Point{5, 5, 5}));
  EXPECT_EQ(e.back(), (Point{8, 9, 5}));
}

// A hand-worked block: d = (3, 1, 0), l = round(sqrt 10) = 3, q starts at 1.
// step 1: qx = 4 -> 1, x=1; qy = 2 < 3.  step 2: qx = 4 -> 1, x=2; qy = 3 -> 0, y=1.
// step 3: qx = 4 -> 1, x=3; qy = 1.
TEST(Dda, HandWorkedBlock) {
  const auto e = dda_entries({0, 0, 0}, {{3, 1, 0}});
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[1], (Point{1, 0, 0}));
  EXPECT_EQ(e[2], (Point{2, 1, 0}));
  EXPECT_EQ(e[3], (Point{3, 1, 0}));
}
