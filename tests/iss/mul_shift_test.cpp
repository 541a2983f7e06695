// Multiplier (sharc.md §3.3) and shifter (§3.4) results and flags, worked out by hand.
#include <gtest/gtest.h>

#include "adsp21062/core/compute.h"
#include "words.h"

namespace bdda::sharc::iss {
namespace {

using namespace astat;

uint64_t reg(uint32_t v) {
  return uint64_t(v) << 8;
}

struct Mul {
  MulResult mrf, mrb;
  Flags f{0, 0, 0};
  uint32_t operator()(unsigned op, uint32_t x, uint32_t y) {
    bool w = false;
    return uint32_t(multiply(op, reg(x), reg(y), mrf, mrb, f, w) >> 8);
  }
};

TEST(Multiplier, SignedIntegerProduct) {
  Mul m;
  EXPECT_EQ(m(0x70, 3, uint32_t(-4)), uint32_t(-12));  // Rn = Rx * Ry (SSI)
  EXPECT_EQ(m.f.astat & MUL_FLAGS, MN);
}

TEST(Multiplier, IntegerOverflowSetsMvAndMos) {
  Mul m;
  EXPECT_EQ(m(0x70, 0x10000, 0x10000), 0u);  // 2^32 does not fit 32 bits
  EXPECT_EQ(m.f.astat & MUL_FLAGS, MV);
  EXPECT_EQ(m.f.stky, stky::MOS);
  Mul u;
  EXPECT_EQ(u(0x40, 0xFFFFFFFF, 2), 0xFFFFFFFEu);  // UUI: 0x1FFFFFFFE
  EXPECT_TRUE(u.f.astat & MV);
  Mul ok;
  EXPECT_EQ(ok(0x40, 0xFFFF, 0x10001), 0xFFFFFFFFu);  // UUI fits: no MV, MN from bit 31
  EXPECT_FALSE(ok.f.astat & MV);
}

TEST(Multiplier, FractionalProductIsShiftedLeft) {
  Mul m;
  EXPECT_EQ(m(0x78, 0x40000000, 0x40000000), 0x20000000u);  // 0.5 * 0.5 = 0.25 (SSF)
  EXPECT_EQ(m.f.astat & MUL_FLAGS, 0u);
  Mul o;
  o(0x78, 0x80000000, 0x80000000);  // -1 * -1 = +1 does not fit 1.31
  EXPECT_TRUE(o.f.astat & MV);
}

TEST(Multiplier, FractionalRoundingIsToNearestEven) {
  Mul m;
  // 0.5 * 3*2^-31: shifted product 3 * 2^31 -> high word 1, low word exactly half: round to 2.
  EXPECT_EQ(m(0x79, 0x40000000, 3), 2u);
  // 0.5 * 2^-31: high 0, low half: stays 0 (even).
  EXPECT_EQ(m(0x79, 0x40000000, 1), 0u);
  // Without R the high word is truncated.
  EXPECT_EQ(m(0x78, 0x40000000, 3), 1u);
}

TEST(Multiplier, AccumulateIntoMr) {
  Mul m;
  m.mrf.mr0 = 10;
  m(0xB4, 3, 4);  // MRF = MRF + Rx * Ry (SSI)
  EXPECT_EQ(m.mrf.mr0, 22u);
  EXPECT_EQ(m.mrf.mr1, 0u);
  m(0xF4, 10, 3);  // MRF = MRF - Rx * Ry (SSI): 22 - 30 = -8 (80-bit)
  EXPECT_EQ(m.mrf.mr0, uint32_t(-8));
  EXPECT_EQ(m.mrf.mr1, 0xFFFFFFFFu);
  EXPECT_EQ(m.mrf.mr2, 0xFFFFFFFFu);  // MR2 reads sign-extended
  EXPECT_TRUE(m.f.astat & MN);
  // Rn = MRF + Rx*Ry leaves MRF alone.
  EXPECT_EQ(m(0xB0, 2, 4), 0u);
  EXPECT_EQ(m.mrf.mr0, uint32_t(-8));
  // MRB is separate.
  m(0x76, 5, 5);  // MRB = Rx * Ry (SSI)
  EXPECT_EQ(m.mrb.mr0, 25u);
}

TEST(Multiplier, SaturateAndClear) {
  Mul m;
  m.mrf.mr1 = 1;                          // MRF = 2^32
  EXPECT_EQ(m(0x01, 0, 0), 0x7FFFFFFFu);  // Rn = SAT MRF (SI)
  EXPECT_EQ(m(0x00, 0, 0), 0xFFFFFFFFu);  // Rn = SAT MRF (UI)
  m(0x14, 0, 0);                          // MRF = 0
  EXPECT_EQ(m.mrf.mr0 | m.mrf.mr1 | m.mrf.mr2, 0u);
}

TEST(Multiplier, RoundMr) {
  Mul m;
  m.mrf.mr1 = 5;
  m.mrf.mr0 = 0x80000001;        // above half: rounds up
  EXPECT_EQ(m(0x19, 0, 0), 6u);  // Rn = RND MRF (SF)
}

TEST(Multiplier, FloatProduct) {
  Mul m;
  m.f.mode1 = mode1::RND32;
  EXPECT_EQ(m(0x30, 0x3FC00000, 0x3FC00000), 0x40100000u);  // 1.5 * 1.5 = 2.25
  EXPECT_EQ(m(0x30, 0x7F7FFFFF, 0x40000000), 0x7F800000u);  // overflow to +inf
  EXPECT_TRUE(m.f.astat & MV);
  EXPECT_TRUE(m.f.stky & stky::MVS);
  EXPECT_EQ(m(0x30, 0x00800000, 0x3F000000), 0u);  // smallest normal * 0.5 flushes to 0
  EXPECT_TRUE(m.f.astat & MU);
  EXPECT_TRUE(m.f.stky & stky::MUS);
}

struct Sh {
  Flags f{0, 0, 0};
  bool writes = false;
  uint32_t operator()(unsigned op, uint32_t x, uint32_t y, uint32_t rn = 0) {
    return shift(op, x, y, rn, f, writes);
  }
};

TEST(Shifter, LogicalShifts) {
  Sh s;
  EXPECT_EQ(s(0x00, 1, 4), 0x10u);
  EXPECT_EQ(s.f.astat & SHIFT_FLAGS, SV);  // left shift by more than 0
  EXPECT_EQ(s(0x00, 0x80000000, uint32_t(-31)), 1u);
  EXPECT_EQ(s.f.astat & SHIFT_FLAGS, 0u);
  EXPECT_EQ(s(0x00, 0xFFFFFFFF, 32), 0u);
  EXPECT_TRUE(s.f.astat & SZ);
  EXPECT_EQ(s(0x00, 1, 0x104), 0x10u);   // only the low 8 bits of Ry count
  EXPECT_EQ(s(0x20, 1, 4, 0x3), 0x13u);  // Rn OR LSHIFT
}

TEST(Shifter, ArithmeticShiftAndRotate) {
  Sh s;
  EXPECT_EQ(s(0x04, 0x80000000, uint32_t(-4)), 0xF8000000u);
  EXPECT_EQ(s(0x04, 0x80000000, uint32_t(-40)), 0xFFFFFFFFu);
  EXPECT_EQ(s(0x08, 0x80000001, 1), 3u);
  EXPECT_EQ(s(0x08, 0x80000001, uint32_t(-1)), 0xC0000000u);
}

TEST(Shifter, BitOperations) {
  Sh s;
  EXPECT_EQ(s(0xC0, 0, 5), 0x20u);
  EXPECT_EQ(s(0xC4, 0xFF, 0), 0xFEu);
  EXPECT_EQ(s(0xC8, 0x1, 1), 0x3u);
  s(0xCC, 0x20, 5);  // BTST: bit set -> SZ = 0
  EXPECT_FALSE(s.f.astat & SZ);
  EXPECT_FALSE(s.writes);
  s(0xCC, 0x00, 5);
  EXPECT_TRUE(s.f.astat & SZ);
  s(0xC0, 0, 40);  // bit number >= 32
  EXPECT_TRUE(s.f.astat & SV);
}

TEST(Shifter, FieldExtractAndDeposit) {
  Sh s;
  const uint32_t by_8_8 = (8u << 6) | 8u;  // len6 = 8 (bits 11..6), bit6 = 8 (bits 5..0)
  EXPECT_EQ(s(0x40, 0x0000AB00, by_8_8), 0xABu);
  EXPECT_EQ(s(0x48, 0x00008000, by_8_8), 0xFFFFFF80u);  // (SE)
  EXPECT_EQ(s(0x44, 0x000000AB, by_8_8), 0x0000AB00u);
  EXPECT_EQ(s(0x64, 0x000000AB, by_8_8, 0x11), 0x0000AB11u);  // Rn OR FDEP
  EXPECT_EQ(s(0x4C, 0x00000080, by_8_8), 0xFFFF8000u);        // FDEP (SE)
  s(0x40, 1, (8u << 6) | 28u);                                // 28 + 8 > 32
  EXPECT_TRUE(s.f.astat & SV);
}

TEST(Shifter, ExponentAndLeadingCounts) {
  Sh s;
  EXPECT_EQ(s(0x80, 0x00000001, 0), uint32_t(-30));
  EXPECT_EQ(s(0x80, 0x40000000, 0), 0u);
  EXPECT_EQ(s(0x80, 0xFFFFFFFF, 0), uint32_t(-31));
  EXPECT_TRUE(s.f.astat & SS);  // input sign
  EXPECT_EQ(s(0x88, 0x00010000, 0), 15u);
  EXPECT_EQ(s(0x88, 0, 0), 32u);
  EXPECT_EQ(s(0x8C, 0xF0000000, 0), 4u);
}

// Type 6 words from sharc.md §1.4/§1.5 (the second confirmed by ADI's own assembler).
TEST(Shifter, ImmediateShiftWords) {
  using namespace iss_test;
  Machine m({load_imm(4, 0x00000AB0), 0x023E08100834ull,  // R3 = FEXT R4 BY 8:4
             load_imm(5, 0x80), 0x023E7800FD45ull,        // R4 = LSHIFT R5 BY -3
             IDLE});
  m.run();
  EXPECT_EQ(m.r(3), 0xAu);
  EXPECT_EQ(m.r(4), 0x10u);
}

}  // namespace
}  // namespace bdda::sharc::iss
