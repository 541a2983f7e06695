// assemble(disassemble(w)) == w over every compute operation, every form and random valid words.
#include <gtest/gtest.h>

#include <random>

#include "bdda/sharc/assembler.h"
#include "bdda/sharc/disassembler.h"
#include "bdda/sharc/isa.h"

namespace sh = bdda::sharc;

namespace {

// All valid compute fields, found by walking every opcode with register patterns that cover
// every operand usage (unused fields must be 0, so one of the patterns fits each operation).
std::vector<std::uint32_t> all_computes() {
  std::vector<std::uint32_t> out;
  const std::uint32_t regs[] = {0x000, 0x123, 0x120, 0x100, 0x023, 0x020, 0x003, 0x103, 0x9AF};
  for (std::uint32_t cu = 0; cu < 4; ++cu)
    for (std::uint32_t op = 0; op < 256; ++op)
      for (std::uint32_t r : regs) {
        const std::uint32_t f = cu << 20 | op << 12 | r;
        if (f && sh::decode_compute(f).valid) out.push_back(f);
      }
  for (std::uint32_t top = 0; top < 64; ++top)
    for (std::uint32_t low : {0x0000u, 0x1855u, 0xF9FFu, 0x2300u, 0x6A00u})
      for (std::uint32_t rs : {0u, 7u}) {
        std::uint32_t f = 1u << 22 | top << 16 | low;
        if (top >= 32) f |= rs << 16;
        if (sh::decode_compute(f).valid) out.push_back(f);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void expect_round_trip(std::uint64_t w, std::uint32_t address = 0x20100) {
  const std::string text = sh::disassemble(w);
  std::uint64_t back = 0;
  try {
    back = sh::assemble_instruction(text, address);
  } catch (const std::exception& e) {
    ADD_FAILURE() << std::hex << w << " '" << text << "': " << e.what();
    return;
  }
  EXPECT_EQ(back, w) << std::hex << w << " '" << text << "' -> " << back;
}

}  // namespace

TEST(SharcRoundTrip, EveryComputeOperation) {
  const auto computes = all_computes();
  // 20 fixed ALU + 25 float ALU + 2 dual, multiplier forms, 21 shifter, 20 multifunction,
  // 2 multi-dual and 12 MR transfers: far more than 150 distinct fields.
  EXPECT_GT(computes.size(), 150u);
  for (std::uint32_t c : computes) {
    expect_round_trip(0x013E00000000ull | c);        // type 2, unconditional
    expect_round_trip(0x0100000000000ull >> 4 | c);  // type 2, IF EQ
  }
}

TEST(SharcRoundTrip, EverySourceFormReassembles) {
  const char* lines[] = {
      "R0 = R1 + R2, R3 = DM(I0, M1), R4 = PM(I8, M8);",
      "DM(I7, M7) = R15, PM(I15, M15) = R0;",
      "IF GT R1 = R2 - R3;",
      "IF NOT LCE R1 = PASS R2;",
      "R0 = DM(M1, I0);",
      "PM(I8, M9) = PX;",
      "IF LT DM(I2, M3) = R0;",
      "I1 = DM(M2, I3);",
      "R2 = DM(I3, -32);",
      "IF FLAG2_IN R0 = R0 + 1, DM(31, I4) = R9;",
      "IF NOT TF R2 = R3 + R4, R0 = R1;",
      "MODE1 = R0;",
      "R0 = MODE1;",
      "R1 = ROT R2 BY 7;",
      "IF SZ R3 = R3 OR FDEP R4 BY 3:5 (SE), PM(I9, M9) = R6;",
      "BTST R1 BY 31;",
      "R5 = BCLR R5 BY 2;",
      "IF AV MODIFY(I4, M5);",
      "JUMP 0xFFFFFF (DB) (LA) (CI);",
      "IF NBM CALL 0x20000;",
      "JUMP (PC, -8388608);",
      "CALL (M15, I14) (DB), R0 = R0 XOR R1;",
      "IF EQ JUMP (PC, -32), ELSE R3 = R3 - 1;",
      "IF EQ JUMP (M8, I8), ELSE R0 = R0 + 1, DM(I1, M1) = R4;",
      "IF NE RTS (DB), ELSE R0 = MIN(R1, R2);",
      "RTI, R0 = R0 + 1;",
      "LCNTR = 65535, DO (PC, 1) UNTIL LCE;",
      "LCNTR = CURLCNTR, DO (PC, -1) UNTIL LCE;",
      "DO (PC, 100) UNTIL GE;",
      "I3 = DM(0xFFFFFFFF);",
      "DM(0x28000) = MODE2;",
      "R0 = PM(-100, I8);",
      "DM(100000, I1) = L10;",
      "DM(I3, M2) = 0xFFFFFFFF;",
      "TPERIOD = 39999;",
      "BIT TGL USTAT2 0x80000000;",
      "MODIFY(I15, 2147483647);",
      "BITREV(I0, -2147483648);",
      "PUSH LOOP, POP LOOP, PUSH STS, POP STS, PUSH PCSTK, POP PCSTK, FLUSH CACHE;",
      "NOP;",
      "IDLE;",
      "MRF = 0;",
      "R7 = RND MRB (SF);",
      "F0 = F1 * F4, F8 = F9 - F13;",
      "F1 = F2 * F7, F10 = F11 + F15, F12 = F11 - F15;",
      "MRF = MRF - R3 * R7 (SSF), R11 = (R8 + R12) / 2;",
  };
  for (const char* src : lines) {
    std::uint64_t w = 0;
    try {
      w = sh::assemble_instruction(src, 0x20100);
    } catch (const std::exception& e) {
      ADD_FAILURE() << src << ": " << e.what();
      continue;
    }
    ASSERT_TRUE(sh::decode(w).valid) << src << " " << sh::decode(w).reason;
    expect_round_trip(w);
  }
}

TEST(SharcRoundTrip, RandomValidWordsOfEveryForm) {
  const auto computes = all_computes();
  std::mt19937_64 rng(20261213);
  int per_form_valid[64] = {};
  for (const auto& f : sh::forms()) {
    int tries = 0;
    while (per_form_valid[static_cast<int>(f.form)] < 300 && tries++ < 40000) {
      std::uint64_t w = (rng() & sh::kWordMask & ~f.mask) | f.match;
      bool has_compute = false;
      for (const auto& fs : f.fields) has_compute |= fs.field == sh::Field::Compute;
      if (has_compute && (rng() & 3)) {
        w &= ~std::uint64_t{0x7FFFFF};
        if (rng() & 7) w |= computes[rng() % computes.size()];
      }
      const auto d = sh::decode(w);
      if (!d.valid) continue;
      ++per_form_valid[static_cast<int>(f.form)];
      expect_round_trip(w);
      if (HasFailure()) return;
    }
    EXPECT_GT(per_form_valid[static_cast<int>(f.form)], 0) << f.name;
  }
}

TEST(SharcRoundTrip, InvalidWordsAreShownAsInvalid) {
  for (std::uint64_t w :
       {0x000000000001ull, 0x150000000000ull, 0x013E00300000ull, 0xFFFFFFFFFFFFull}) {
    if (sh::decode(w).valid) continue;
    const std::string text = sh::disassemble(w);
    EXPECT_EQ(text.rfind(".INVALID", 0), 0u) << text;
  }
}
