// Shifter, sharc.md §3.4 (opcodes, count semantics) and §3.5 (SZ/SV/SS flags).
#include "adsp21062/core/compute.h"
#include "adsp21062/core/float40.h"

namespace bdda::sharc::iss {
namespace {

uint32_t lshift(uint32_t x, int n) {
  if (n >= 32 || n <= -32) return 0;
  return n >= 0 ? x << n : x >> -n;
}

uint32_t ashift(uint32_t x, int n) {
  if (n >= 32) return 0;
  if (n <= -32) return (x & 0x80000000u) ? 0xFFFFFFFFu : 0;
  return n >= 0 ? x << n : uint32_t(int32_t(x) >> -n);
}

uint32_t rot(uint32_t x, int n) {
  const unsigned k = unsigned(n) & 31u;
  return k == 0 ? x : (x << k) | (x >> (32 - k));
}

uint32_t field_mask(unsigned len) {
  return len >= 32 ? 0xFFFFFFFFu : (1u << len) - 1;
}

uint32_t sign_extend_field(uint32_t v, unsigned len) {
  if (len == 0 || len >= 32) return v;
  return (v >> (len - 1)) & 1 ? v | ~field_mask(len) : v;
}

// 16-bit short float (FPACK/FUNPACK): sign, 4-bit exponent with bias 7, 11-bit fraction.
// Layout from memory of the ADSP-2106x manual; listed as unconfirmed in docs/sharc-timing.md.
uint32_t fpack(uint64_t v, bool& overflow) {
  const f40::Unpacked u = f40::unpack(v);
  const uint32_t sign = u.sign ? 0x8000u : 0;
  overflow = false;
  if (u.kind == f40::Kind::Zero) return sign;
  if (u.kind != f40::Kind::Normal) {
    overflow = true;
    return sign | 0x7FFFu;
  }
  const int e = u.exp - 127 + 7;
  if (e > 15) {
    overflow = true;
    return sign | 0x7FFFu;
  }
  const uint32_t frac = (u.mant >> 20) & 0x7FFu;  // truncation
  if (e >= 1) return sign | (uint32_t(e) << 11) | frac;
  const int sh = 1 - e;  // denormal: hidden bit becomes explicit
  const uint32_t m = sh >= 12 ? 0 : ((0x800u | frac) >> sh);
  return sign | m;
}

uint64_t funpack(uint32_t v) {
  const uint64_t sign = (v & 0x8000u) ? f40::SIGN : 0;
  const int e = int((v >> 11) & 0xF);
  uint32_t frac = v & 0x7FFu;
  if (e == 0) {
    if (frac == 0) return sign;
    int shift = 0;
    while (!(frac & 0x800u)) {
      frac <<= 1;
      ++shift;
    }
    return sign | (uint64_t(127 - 7 + 1 - shift) << 31) | (uint64_t(frac & 0x7FFu) << 20);
  }
  return sign | (uint64_t(e - 7 + 127) << 31) | (uint64_t(frac) << 20);
}

}  // namespace

bool shift_valid(unsigned op) {
  switch (op) {
    case 0x00:
    case 0x20:
    case 0x04:
    case 0x24:
    case 0x08:
    case 0xC0:
    case 0xC4:
    case 0xC8:
    case 0xCC:
    case 0x40:
    case 0x48:
    case 0x44:
    case 0x4C:
    case 0x64:
    case 0x6C:
    case 0x80:
    case 0x84:
    case 0x88:
    case 0x8C:
    case 0x90:
    case 0x94:
      return true;
    default:
      return false;
  }
}

uint32_t shift(unsigned op, uint32_t x, uint32_t y, uint32_t rn, Flags& f, bool& writes) {
  using namespace astat;
  const int count = int8_t(uint8_t(y));
  const unsigned bitpos = y & 0x3F, len = (y >> 6) & 0x3F;
  uint32_t r = 0;
  bool sv = false, ss = false;
  bool sz_from_result = true, sz = false;
  writes = true;
  switch (op) {
    case 0x00:
      r = lshift(x, count);
      sv = count > 0;
      break;
    case 0x20:
      r = rn | lshift(x, count);
      sv = count > 0;
      break;
    case 0x04:
      r = ashift(x, count);
      sv = count > 0;
      break;
    case 0x24:
      r = rn | ashift(x, count);
      sv = count > 0;
      break;
    case 0x08:
      r = rot(x, count);
      break;
    case 0xC0:
    case 0xC4:
    case 0xC8:
    case 0xCC: {
      const unsigned bit = y & 0xFF;
      sv = bit >= 32;
      const uint32_t m = sv ? 0 : (1u << bit);
      if (op == 0xC0) r = x | m;
      if (op == 0xC4) r = x & ~m;
      if (op == 0xC8) r = x ^ m;
      if (op == 0xCC) {  // BTST: SZ = tested bit is 0, no result
        writes = false;
        sz_from_result = false;
        sz = (x & m) == 0;
      }
      break;
    }
    case 0x40:
    case 0x48: {  // FEXT Rx BY bit:len [(SE)]
      sv = bitpos + len > 32;
      r = (bitpos >= 32 ? 0 : x >> bitpos) & field_mask(len);
      if (op == 0x48) r = sign_extend_field(r, len);
      break;
    }
    case 0x44:
    case 0x4C:
    case 0x64:
    case 0x6C: {  // [Rn OR] FDEP Rx BY bit:len [(SE)]
      sv = bitpos + len > 32;
      uint32_t fld = x & field_mask(len);
      if (op == 0x4C || op == 0x6C) fld = sign_extend_field(fld, len);
      r = bitpos >= 32 ? 0 : fld << bitpos;
      if (op == 0x64 || op == 0x6C) r |= rn;
      break;
    }
    case 0x80:
    case 0x84: {  // EXP Rx [(EX)]: minus the number of redundant sign bits
      const bool ext = op == 0x84 && (f.astat & AV);
      ss = ((x >> 31) != 0) != ext;
      r = ext ? 1u : uint32_t(-__builtin_clrsb(int32_t(x)));
      break;
    }
    case 0x88:
      r = x == 0 ? 32 : __builtin_clz(x);
      sv = r == 32;
      break;  // LEFTZ
    case 0x8C:
      r = ~x == 0 ? 32 : __builtin_clz(~x);
      sv = r == 32;
      break;      // LEFTO
    case 0x90: {  // Rn = FPACK Fx (the low 8 bits of a 40-bit Fx are below the 11 kept bits)
      bool ovf = false;
      r = fpack(uint64_t(x) << 8, ovf);
      sv = ovf;
      break;
    }
    case 0x94:
      r = reg_to_float(funpack(x));
      break;  // Fn = FUNPACK Rx
    default:
      writes = false;
      return 0;
  }
  if (sz_from_result) sz = r == 0;
  f.astat = (f.astat & ~SHIFT_FLAGS) | (sz ? SZ : 0) | (sv ? SV : 0) | (ss ? SS : 0);
  return r;
}

}  // namespace bdda::sharc::iss
