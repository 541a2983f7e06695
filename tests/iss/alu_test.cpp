// Fixed-point ALU results and ASTAT/STKY flags; expected values worked out by hand from
// sharc.md §3.2/§3.5 (two's complement arithmetic, AC = carry out / NOT borrow).
#include <gtest/gtest.h>

#include "adsp21062/core/compute.h"

namespace bdda::sharc::iss {
namespace {

using namespace astat;

struct Out {
  uint32_t r;
  uint32_t astat;
  uint32_t stky;
};

Out run(unsigned op, uint32_t x, uint32_t y, uint32_t astat_in = 0, uint32_t mode1_in = 0) {
  Flags f{astat_in, 0, mode1_in};
  bool writes = false;
  const uint32_t r = alu_fixed(op, x, y, f, writes);
  return {r, f.astat, f.stky};
}

constexpr uint32_t FLAGS = AZ | AV | AN | AC | AS | AI | AF;

TEST(FixedAlu, AddSignedOverflowSetsAvAnAndSticky) {
  const Out o = run(0x01, 0x7FFFFFFF, 1);
  EXPECT_EQ(o.r, 0x80000000u);
  EXPECT_EQ(o.astat & FLAGS, AV | AN);
  EXPECT_EQ(o.stky, stky::AOS);
}

TEST(FixedAlu, AddCarryOutToZero) {
  const Out o = run(0x01, 0xFFFFFFFF, 1);
  EXPECT_EQ(o.r, 0u);
  EXPECT_EQ(o.astat & FLAGS, AZ | AC);
  EXPECT_EQ(o.stky, 0u);
}

TEST(FixedAlu, SubtractBorrowClearsCarry) {
  Out o = run(0x02, 5, 7);
  EXPECT_EQ(o.r, 0xFFFFFFFEu);
  EXPECT_EQ(o.astat & FLAGS, AN);
  o = run(0x02, 7, 5);
  EXPECT_EQ(o.r, 2u);
  EXPECT_EQ(o.astat & FLAGS, AC);
  o = run(0x02, 0x80000000, 1);  // most negative - 1 overflows to 0x7FFFFFFF
  EXPECT_EQ(o.r, 0x7FFFFFFFu);
  EXPECT_EQ(o.astat & FLAGS, AV | AC);
}

TEST(FixedAlu, AluSatSaturatesOverflow) {
  Out o = run(0x01, 0x7FFFFFFF, 1, 0, mode1::ALUSAT);
  EXPECT_EQ(o.r, 0x7FFFFFFFu);
  EXPECT_TRUE(o.astat & AV);
  o = run(0x02, 0x80000000, 1, 0, mode1::ALUSAT);
  EXPECT_EQ(o.r, 0x80000000u);
  EXPECT_TRUE(o.astat & AN);
}

TEST(FixedAlu, CarryInForms) {
  EXPECT_EQ(run(0x05, 1, 2, AC).r, 4u);  // Rx + Ry + CI
  EXPECT_EQ(run(0x05, 1, 2, 0).r, 3u);
  EXPECT_EQ(run(0x06, 5, 3, 0).r, 1u);  // Rx - Ry + CI - 1 with CI = 0
  EXPECT_EQ(run(0x06, 5, 3, AC).r, 2u);
  EXPECT_EQ(run(0x25, 9, 0, AC).r, 10u);  // Rx + CI
  EXPECT_EQ(run(0x26, 9, 0, 0).r, 8u);    // Rx + CI - 1
}

TEST(FixedAlu, IncrementDecrement) {
  Out o = run(0x29, 0x7FFFFFFF, 0);
  EXPECT_EQ(o.r, 0x80000000u);
  EXPECT_EQ(o.astat & FLAGS, AV | AN);
  o = run(0x2A, 0, 0);
  EXPECT_EQ(o.r, 0xFFFFFFFFu);
  EXPECT_EQ(o.astat & FLAGS, AN);  // 0 - 1 borrows: AC = 0
}

TEST(FixedAlu, AverageIsTheHalvedSignedSum) {
  EXPECT_EQ(run(0x09, 3, 4).r, 3u);
  EXPECT_EQ(run(0x09, uint32_t(-3), uint32_t(-4)).r, uint32_t(-4));  // -7 >> 1
  EXPECT_EQ(run(0x09, 0x7FFFFFFF, 0x7FFFFFFF).r, 0x7FFFFFFFu);       // 33-bit sum
}

TEST(FixedAlu, CompareSetsZeroNegativeAndShiftsCacc) {
  Out o = run(0x0A, 3, 5, 0xFF000000u);
  EXPECT_EQ(o.astat & FLAGS, AN);
  EXPECT_EQ(o.astat >> 24, 0x7Fu);  // shifted right, bit 31 = (3 > 5) = 0
  o = run(0x0A, 5, 3, 0);
  EXPECT_EQ(o.astat & FLAGS, 0u);
  EXPECT_EQ(o.astat >> 24, 0x80u);
  o = run(0x0A, uint32_t(-1), 1, 0);  // signed compare: -1 < 1
  EXPECT_EQ(o.astat & FLAGS, AN);
  o = run(0x0A, 7, 7, 0);
  EXPECT_EQ(o.astat & FLAGS, AZ);
}

TEST(FixedAlu, NegateAndAbs) {
  Out o = run(0x22, 0x80000000, 0);
  EXPECT_EQ(o.r, 0x80000000u);
  EXPECT_EQ(o.astat & FLAGS, AV | AN);
  o = run(0x22, 0, 0);
  EXPECT_EQ(o.r, 0u);
  EXPECT_EQ(o.astat & FLAGS, AZ | AC);
  o = run(0x30, uint32_t(-5), 0);
  EXPECT_EQ(o.r, 5u);
  EXPECT_EQ(o.astat & FLAGS, AS);
  o = run(0x30, 0x80000000, 0);
  EXPECT_EQ(o.astat & (AV | AS), AV | AS);
}

TEST(FixedAlu, LogicOpsClearOverflowAndCarry) {
  Out o = run(0x40, 0xF0F0F0F0, 0x0FF00FF0, AV | AC);
  EXPECT_EQ(o.r, 0x00F000F0u);
  EXPECT_EQ(o.astat & FLAGS, 0u);
  EXPECT_EQ(run(0x41, 0xF0000000, 0x0000000F).r, 0xF000000Fu);
  EXPECT_EQ(run(0x42, 0xFFFF0000, 0xFF00FF00).r, 0x00FFFF00u);
  o = run(0x43, 0xFFFFFFFF, 0);
  EXPECT_EQ(o.r, 0u);
  EXPECT_EQ(o.astat & FLAGS, AZ);
  o = run(0x21, 0x80000000, 0);  // PASS
  EXPECT_EQ(o.astat & FLAGS, AN);
}

TEST(FixedAlu, MinMaxClipAreSigned) {
  EXPECT_EQ(run(0x61, uint32_t(-1), 1).r, uint32_t(-1));
  EXPECT_EQ(run(0x62, uint32_t(-1), 1).r, 1u);
  EXPECT_EQ(run(0x63, 100, 10).r, 10u);
  EXPECT_EQ(run(0x63, uint32_t(-100), 10).r, uint32_t(-10));
  EXPECT_EQ(run(0x63, 5, uint32_t(-10)).r, 5u);
}

TEST(FixedAlu, FloatFlagClearedByFixedOps) {
  EXPECT_EQ(run(0x01, 1, 1, AF | AI).astat & (AF | AI), 0u);
}

}  // namespace
}  // namespace bdda::sharc::iss
