#include "bdda/golden/blocks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bdda/error.h"

using namespace bdda;

TEST(RoundDiv, HalfAwayFromZero) {
  EXPECT_EQ(round_div(5, 2), 3);
  EXPECT_EQ(round_div(-5, 2), -3);
  EXPECT_EQ(round_div(7, 3), 2);
  EXPECT_EQ(round_div(-7, 3), -2);
  EXPECT_EQ(round_div(8, 3), 3);
  EXPECT_EQ(round_div(0, 9), 0);
}

TEST(IntegerLength, ExhaustiveSmallAndEdges) {
  for (std::uint32_t s = 0; s < 200000; ++s) {
    const std::uint32_t l = integer_length(s);
    // l = round(sqrt(s)) exactly: (2l - 1)^2 < 4s < (2l + 1)^2 (4s is never an odd square).
    const std::uint64_t four_s = 4ull * s;
    ASSERT_LT(four_s, (2ull * l + 1) * (2ull * l + 1)) << s;
    if (l > 0) {
      ASSERT_GT(four_s, (2ull * l - 1) * (2ull * l - 1)) << s;
    }
  }
  EXPECT_EQ(isqrt_floor(0xFFFFFFFFu), 65535u);
  EXPECT_EQ(integer_length(0xFFFFFFFFu), 65536u);
  EXPECT_EQ(integer_length(3u * 32767u * 32767u), 56754u);  // sqrt(3) * 32767 = 56754.17
}

TEST(IntegerLength, RandomAgainstLongDouble) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::uint32_t> pick(0, 3u * 32767u * 32767u);
  for (int i = 0; i < 200000; ++i) {
    const std::uint32_t s = pick(rng);
    const long double exact = std::sqrt(static_cast<long double>(s));
    ASSERT_EQ(integer_length(s), static_cast<std::uint32_t>(std::floor(exact + 0.5L))) << s;
    ASSERT_EQ(isqrt_floor(s), static_cast<std::uint32_t>(std::floor(exact))) << s;
  }
}

TEST(SplitMove, WithinLimitIsOneBlock) {
  const auto b = split_move({0, 0, 0}, {32767, -32767, 5});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0], (Point{32767, -32767, 5}));
}

TEST(SplitMove, LongMoveSplitsWithRationalRounding) {
  // max |delta| = 70000 -> k = 3; P + rnd(delta * j / 3)
  const auto b = split_move({10, 0, 0}, {70010, -5, 1});
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0], (Point{10 + 23333, -2, 0}));  // -5/3 = -1.67 -> -2; 1/3 -> 0
  EXPECT_EQ(b[1], (Point{10 + 46667, -3, 1}));  // -10/3 = -3.33 -> -3; 2/3 -> 1
  EXPECT_EQ(b[2], (Point{70010, -5, 1}));
  Point a{10, 0, 0};
  for (const auto& e : b) {
    EXPECT_NO_THROW(block_geometry(a, e));
    a = e;
  }
}

TEST(SplitMove, RandomMovesAlwaysWithinLimit) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int32_t> pick(-400000, 400000);
  for (int i = 0; i < 2000; ++i) {
    const Point p{pick(rng), pick(rng), pick(rng)};
    const Point q{pick(rng), pick(rng), pick(rng)};
    Point a = p;
    for (const auto& e : split_move(p, q)) {
      for (int k = 0; k < 3; ++k) ASSERT_LE(std::abs(e[k] - a[k]), kMaxBlockDelta);
      a = e;
    }
    ASSERT_EQ(a, q);
  }
}

TEST(BlockGeometry, RejectsOversizeBlockNamingTheAxis) {
  try {
    block_geometry({0, 0, 0}, {0, 32768, 0});
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("axis Y by 32768"), std::string::npos) << e.what();
  }
  EXPECT_THROW(block_geometry({0, 0, 0}, {0, 0, -32768}), ValidationError);
  const auto g = block_geometry({1, 1, 1}, {4, 5, 1});
  EXPECT_EQ(g.squared, 25u);
  EXPECT_EQ(g.length, 5u);
}

TEST(HostBlocks, SplitsEverySegment) {
  const auto b = host_blocks({{0, 0, 0}, {40000, 0, 0}, {40000, 1, 0}});
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0], (Point{20000, 0, 0}));
}
