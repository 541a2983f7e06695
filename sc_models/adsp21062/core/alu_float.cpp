// Floating-point ALU operations, sharc.md §3.2 (opcode list); arithmetic in float40.cpp.
// Flags: AZ result zero or underflow, AN negative, AV overflow, AI invalid, AF = 1, AC = AS = 0;
// sticky AUS/AVS/AIS (sharc.md §7.4).
#include <cmath>

#include "adsp21062/core/compute.h"
#include "adsp21062/core/float40.h"

namespace bdda::sharc::iss {
namespace {

using f40::Status;

f40::Rounding rounding(const Flags& f) {
  return {(f.mode1 & mode1::TRUNCATE) != 0, (f.mode1 & mode1::RND32) != 0};
}

// Round a float result to the precision MODE1 selects (PASS/ABS/MIN/... deliver it too).
uint64_t to_precision(uint64_t v, f40::Rounding r, Status& st) {
  const f40::Unpacked u = f40::unpack(v);
  if (u.kind == f40::Kind::NaN) return f40::NAN_VALUE;
  if (u.kind != f40::Kind::Normal) return v & ~0xFFull & 0xFFFFFFFFFFull;
  return f40::round_pack(u.sign, u.exp, uint64_t(u.mant) << 32, false, r, st);
}

// Reciprocal / reciprocal-square-root seed: the exact value cut to 8 significant bits
// (round towards zero). The 2106x takes its seed from a ROM; see docs/sharc-timing.md.
uint64_t seed(uint64_t x, bool rsqrt, Status& st) {
  const f40::Unpacked u = f40::unpack(x);
  if (u.kind == f40::Kind::NaN || (rsqrt && u.sign && u.kind != f40::Kind::Zero)) {
    st.invalid = true;
    return f40::NAN_VALUE;
  }
  const uint64_t sign = u.sign ? f40::SIGN : 0;
  if (u.kind == f40::Kind::Zero) return sign | (0xFFull << 31);  // 1/0 = infinity
  if (u.kind == f40::Kind::Inf) return sign;                     // 1/inf = 0
  const double v = std::ldexp(double(u.mant), u.exp - 127 - 31);
  const double s = rsqrt ? 1.0 / std::sqrt(v) : 1.0 / v;
  int e = 0;
  const double m = std::frexp(s, &e);  // s = m * 2^e, m in [0.5, 1)
  const uint64_t sig = uint64_t(std::ldexp(m, 8)) << 56;
  f40::Status ignore;
  return f40::round_pack(u.sign, e - 1 + 127, sig, false, {true, true}, ignore);
}

void set_flags(Flags& f, uint64_t result, bool is_float_result, const Status& st) {
  using namespace astat;
  bool zero, neg;
  if (is_float_result) {
    const f40::Unpacked u = f40::unpack(result);
    zero = u.kind == f40::Kind::Zero;
    neg = u.sign && u.kind != f40::Kind::NaN;
  } else {
    zero = uint32_t(result >> 8) == 0;
    neg = (result >> 39) & 1;
  }
  f.astat = (f.astat & ~ALU_FLAGS) | AF | (zero || st.underflow ? AZ : 0) | (neg ? AN : 0) |
            (st.overflow ? AV : 0) | (st.invalid ? AI : 0);
  if (st.underflow) f.stky |= stky::AUS;
  if (st.overflow) f.stky |= stky::AVS;
  if (st.invalid) f.stky |= stky::AIS;
}

uint64_t fixed(int32_t v) {
  return uint64_t(uint32_t(v)) << 8;
}
int32_t fixed_of(uint64_t reg) {
  return int32_t(uint32_t(reg >> 8));
}
uint64_t abs_of(uint64_t v) {
  return v & ~f40::SIGN;
}

}  // namespace

bool alu_float_valid(unsigned op) {
  switch (op) {
    case 0x81:
    case 0x82:
    case 0x89:
    case 0x8A:
    case 0x91:
    case 0x92:
    case 0xA1:
    case 0xA2:
    case 0xA5:
    case 0xAD:
    case 0xB0:
    case 0xBD:
    case 0xC1:
    case 0xC4:
    case 0xC5:
    case 0xC9:
    case 0xCA:
    case 0xCD:
    case 0xD9:
    case 0xDA:
    case 0xDD:
    case 0xE0:
    case 0xE1:
    case 0xE2:
    case 0xE3:
      return true;
    default:
      return false;
  }
}

uint64_t alu_float(unsigned op, uint64_t x, uint64_t y, Flags& f, bool& writes) {
  const f40::Rounding rnd = rounding(f);
  const bool toward_zero = rnd.truncate;
  Status st;
  uint64_t r = 0;
  bool float_result = true;
  writes = true;
  auto is_nan = [](uint64_t v) { return f40::unpack(v).kind == f40::Kind::NaN; };
  switch (op) {
    case 0x81:
      r = f40::add(x, y, false, rnd, st);
      break;
    case 0x82:
      r = f40::add(x, y, true, rnd, st);
      break;
    case 0x89: {  // (Fx + Fy) / 2
      r = f40::add(x, y, false, rnd, st);
      r = f40::scale(r, -1, rnd, st);
      break;
    }
    case 0x8A: {  // COMP(Fx, Fy)
      writes = false;
      using namespace astat;
      const bool invalid = is_nan(x) || is_nan(y);
      const int c = invalid ? 0 : f40::compare(x, y);
      uint32_t cacc = (f.astat >> CACC_SHIFT) & 0xFF;
      cacc = (cacc >> 1) | (c > 0 ? 0x80u : 0u);
      f.astat = (f.astat & ~(ALU_FLAGS | 0xFF000000u)) | (cacc << CACC_SHIFT) | AF |
                (!invalid && c == 0 ? AZ : 0) | (c < 0 ? AN : 0) | (invalid ? AI : 0);
      if (invalid) f.stky |= stky::AIS;
      return 0;
    }
    case 0x91:
      r = abs_of(f40::add(x, y, false, rnd, st));
      break;
    case 0x92:
      r = abs_of(f40::add(x, y, true, rnd, st));
      break;
    case 0xA1:
      r = to_precision(x, rnd, st);
      st.invalid = is_nan(x);
      break;
    case 0xA2:
      r = is_nan(x) ? f40::NAN_VALUE : to_precision(x ^ f40::SIGN, rnd, st);
      st.invalid = is_nan(x);
      break;
    case 0xA5:
      r = to_precision(x, {toward_zero, true}, st);
      st.invalid = is_nan(x);
      break;
    case 0xAD: {  // MANT Fx: significand with hidden bit, unsigned 1.31
      const f40::Unpacked u = f40::unpack(x);
      r = fixed(u.kind == f40::Kind::Normal ? int32_t(u.mant) : 0);
      float_result = false;
      break;
    }
    case 0xB0:
      r = is_nan(x) ? f40::NAN_VALUE : to_precision(abs_of(x), rnd, st);
      st.invalid = is_nan(x);
      break;
    case 0xBD:
      r = f40::scale(x, fixed_of(y), rnd, st);
      break;      // SCALB Fx BY Ry
    case 0xC1: {  // LOGB Fx: unbiased exponent
      const f40::Unpacked u = f40::unpack(x);
      int32_t e = 0;
      if (u.kind == f40::Kind::Normal) e = u.exp - 127;
      if (u.kind == f40::Kind::Zero) {
        e = INT32_MIN;
        st.overflow = true;
      }
      if (u.kind == f40::Kind::Inf) {
        e = INT32_MAX;
        st.overflow = true;
      }
      if (u.kind == f40::Kind::NaN) {
        e = -1;
        st.invalid = true;
      }
      r = fixed(e);
      float_result = false;
      break;
    }
    case 0xC4:
      r = seed(x, false, st);
      break;
    case 0xC5:
      r = seed(x, true, st);
      break;
    case 0xC9:
      r = fixed(f40::to_int(x, 0, toward_zero, st));
      float_result = false;
      break;
    case 0xCD:
      r = fixed(f40::to_int(x, 0, true, st));
      float_result = false;
      break;
    case 0xD9:
      r = fixed(f40::to_int(x, fixed_of(y), toward_zero, st));
      float_result = false;
      break;
    case 0xDD:
      r = fixed(f40::to_int(x, fixed_of(y), true, st));
      float_result = false;
      break;
    case 0xCA:
      r = f40::from_int(fixed_of(x), rnd, st);
      break;
    case 0xDA: {  // FLOAT Rx BY Ry
      r = f40::from_int(fixed_of(x), {false, false}, st);
      r = f40::scale(r, fixed_of(y), rnd, st);
      break;
    }
    case 0xE0:  // COPYSIGN Fx BY Fy
      r = is_nan(x) || is_nan(y) ? f40::NAN_VALUE
                                 : to_precision(abs_of(x) | (y & f40::SIGN), rnd, st);
      st.invalid = is_nan(x) || is_nan(y);
      break;
    case 0xE1:
    case 0xE2: {  // MIN / MAX
      if (is_nan(x) || is_nan(y)) {
        r = f40::NAN_VALUE;
        st.invalid = true;
        break;
      }
      const int c = f40::compare(x, y);
      const uint64_t pick = (op == 0xE1) == (c < 0) ? x : y;
      r = to_precision(pick, rnd, st);
      break;
    }
    case 0xE3: {  // CLIP Fx BY Fy: limit |Fx| to |Fy|, keep the sign of Fx
      if (is_nan(x) || is_nan(y)) {
        r = f40::NAN_VALUE;
        st.invalid = true;
        break;
      }
      const uint64_t lim = abs_of(y);
      r = f40::compare(abs_of(x), lim) > 0 ? (lim | (x & f40::SIGN)) : x;
      r = to_precision(r, rnd, st);
      break;
    }
    default:
      writes = false;
      return 0;
  }
  if (float_result && st.underflow) r &= f40::SIGN;  // flushed result
  set_flags(f, r, float_result, st);
  return r;
}

}  // namespace bdda::sharc::iss
