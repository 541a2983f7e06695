// Fixed-point ALU, sharc.md §3.2 (opcodes) and §3.5 (flags). Inline so that the compiled
// compute handlers (compiled_compute.cpp) specialise it per opcode.
#pragma once

#include "adsp21062/core/compute.h"

namespace bdda::sharc::iss {
namespace detail {

struct AddResult {
  uint32_t value;
  bool carry, overflow;
};

// x + y + cin on 32 bits: carry out of bit 31 and signed overflow.
inline AddResult add32(uint32_t x, uint32_t y, uint32_t cin) {
  const uint64_t sum = uint64_t(x) + y + cin;
  const uint32_t r = uint32_t(sum);
  return {r, (sum >> 32) != 0, (((x ^ r) & (y ^ r)) >> 31) != 0};
}

// ALUSAT (MODE1 bit 13): an overflowed result saturates towards the sign of the true result.
inline uint32_t saturate_if(bool on, const AddResult& a) {
  if (!on || !a.overflow) return a.value;
  return (a.value & 0x80000000u) ? 0x7FFFFFFFu : 0x80000000u;
}

}  // namespace detail

inline uint32_t alu_fixed_impl(unsigned op, uint32_t x, uint32_t y, Flags& f, bool& writes) {
  using namespace detail;
  using namespace astat;
  const bool sat = (f.mode1 & mode1::ALUSAT) != 0;
  const uint32_t ci = (f.astat & AC) ? 1 : 0;
  uint32_t r = 0;
  bool carry = false, overflow = false;
  uint32_t extra = 0;  // AS or CACC updates
  writes = true;
  auto arith = [&](uint32_t a, uint32_t b, uint32_t cin) {
    const AddResult s = add32(a, b, cin);
    carry = s.carry;
    overflow = s.overflow;
    r = saturate_if(sat, s);
  };
  switch (op) {
    case 0x01:
      arith(x, y, 0);
      break;  // Rx + Ry
    case 0x02:
      arith(x, ~y, 1);
      break;  // Rx - Ry (carry = NOT borrow)
    case 0x05:
      arith(x, y, ci);
      break;  // Rx + Ry + CI
    case 0x06:
      arith(x, ~y, ci);
      break;      // Rx - Ry + CI - 1
    case 0x09: {  // (Rx + Ry) / 2, 33-bit signed sum halved
      const int64_t sum = int64_t(int32_t(x)) + int32_t(y);
      r = uint32_t(sum >> 1);
      carry = add32(x, y, 0).carry;
      break;
    }
    case 0x0A: {  // COMP(Rx, Ry): AZ equal, AN less (signed); CACC shifts in "greater"
      writes = false;
      const int32_t a = int32_t(x), b = int32_t(y);
      uint32_t cacc = (f.astat >> CACC_SHIFT) & 0xFF;
      cacc = (cacc >> 1) | (a > b ? 0x80u : 0u);
      f.astat = (f.astat & ~(ALU_FLAGS | 0xFF000000u)) | (cacc << CACC_SHIFT) | (a == b ? AZ : 0) |
                (a < b ? AN : 0);
      return 0;
    }
    case 0x21:
      r = x;
      break;  // PASS Rx
    case 0x22:
      arith(0, ~x, 1);
      break;  // -Rx
    case 0x25:
      arith(x, 0, ci);
      break;  // Rx + CI
    case 0x26:
      arith(x, 0xFFFFFFFFu, ci);
      break;  // Rx + CI - 1
    case 0x29:
      arith(x, 1, 0);
      break;  // Rx + 1
    case 0x2A:
      arith(x, 0xFFFFFFFFu, 0);
      break;      // Rx - 1
    case 0x30: {  // ABS Rx: AS = sign of Rx, AV for 0x80000000
      extra = (x & 0x80000000u) ? AS : 0;
      overflow = x == 0x80000000u;
      r = (x & 0x80000000u) ? 0u - x : x;
      if (overflow && sat) r = 0x7FFFFFFFu;
      break;
    }
    case 0x40:
      r = x & y;
      break;
    case 0x41:
      r = x | y;
      break;
    case 0x42:
      r = x ^ y;
      break;
    case 0x43:
      r = ~x;
      break;
    case 0x61:
      r = int32_t(x) < int32_t(y) ? x : y;
      break;  // MIN
    case 0x62:
      r = int32_t(x) > int32_t(y) ? x : y;
      break;      // MAX
    case 0x63: {  // CLIP Rx BY Ry: limit Rx to [-|Ry|, |Ry|]
      const int64_t lim = int64_t(int32_t(y)) < 0 ? -int64_t(int32_t(y)) : int64_t(int32_t(y));
      int64_t v = int32_t(x);
      if (v > lim) v = lim;
      if (v < -lim) v = -lim;
      r = uint32_t(v);
      break;
    }
    default:
      writes = false;
      return 0;
  }
  f.astat = (f.astat & ~ALU_FLAGS) | (r == 0 ? AZ : 0) | ((r & 0x80000000u) ? AN : 0) |
            (overflow ? AV : 0) | (carry ? AC : 0) | extra;
  if (overflow) f.stky |= stky::AOS;
  return r;
}

}  // namespace bdda::sharc::iss
