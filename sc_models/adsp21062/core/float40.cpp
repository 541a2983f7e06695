// 40-bit SHARC floating point arithmetic (see float40.h for the rules).
#include "adsp21062/core/float40.h"

#include <utility>

namespace bdda::sharc::iss::f40 {
namespace {

int top_bit(uint64_t v) {
  return 63 - __builtin_clzll(v);
}

uint64_t make_zero(bool sign) {
  return sign ? SIGN : 0;
}
uint64_t make_inf(bool sign) {
  return (sign ? SIGN : 0) | (0xFFull << 31);
}

}  // namespace

Unpacked unpack(uint64_t v) {
  const bool sign = (v & SIGN) != 0;
  const int exp = int((v >> 31) & 0xFF);
  const uint32_t frac = uint32_t(v & 0x7FFFFFFFu);
  if (exp == 0) return {Kind::Zero, sign, 0, 0};  // denormals flush to zero on input
  if (exp == 0xFF) return {frac ? Kind::NaN : Kind::Inf, sign, exp, 0};
  return {Kind::Normal, sign, exp, 0x80000000u | frac};
}

uint64_t round_pack(bool sign, int exp, uint64_t sig, bool sticky, Rounding r, Status& st) {
  if (sig == 0) return make_zero(sign);
  const int p = r.rnd32 ? 24 : 32;
  const int drop = 64 - p;
  uint64_t keep = sig >> drop;
  const uint64_t rem = sig & ((1ull << drop) - 1);
  const uint64_t half = 1ull << (drop - 1);
  if (!r.truncate) {
    if (rem > half || (rem == half && (sticky || (keep & 1)))) ++keep;
    if (keep >> p) {
      keep >>= 1;
      ++exp;
    }
  }
  if (exp >= 0xFF) {
    st.overflow = true;
    if (r.truncate) {  // round-to-zero overflows to the largest finite magnitude
      const uint64_t frac = (0x7FFFFFFFull >> (32 - p)) << (32 - p);
      return (sign ? SIGN : 0) | (0xFEull << 31) | frac;
    }
    return make_inf(sign);
  }
  if (exp <= 0) {
    st.underflow = true;
    return make_zero(sign);
  }
  const uint64_t frac = (keep << (32 - p)) & 0x7FFFFFFFull;
  return (sign ? SIGN : 0) | (uint64_t(exp) << 31) | frac;
}

uint64_t add(uint64_t x, uint64_t y, bool subtract, Rounding r, Status& st) {
  Unpacked a = unpack(x), b = unpack(y);
  if (subtract) b.sign = !b.sign;
  if (a.kind == Kind::NaN || b.kind == Kind::NaN) {
    st.invalid = true;
    return NAN_VALUE;
  }
  if (a.kind == Kind::Inf || b.kind == Kind::Inf) {
    if (a.kind == Kind::Inf && b.kind == Kind::Inf && a.sign != b.sign) {
      st.invalid = true;
      return NAN_VALUE;
    }
    return make_inf(a.kind == Kind::Inf ? a.sign : b.sign);
  }
  if (a.kind == Kind::Zero && b.kind == Kind::Zero) return make_zero(a.sign && b.sign);
  if (a.kind == Kind::Zero) return round_pack(b.sign, b.exp, uint64_t(b.mant) << 32, false, r, st);
  if (b.kind == Kind::Zero) return round_pack(a.sign, a.exp, uint64_t(a.mant) << 32, false, r, st);
  if (a.exp < b.exp || (a.exp == b.exp && a.mant < b.mant)) std::swap(a, b);
  // Significands at bit 62 (room for the carry); the smaller one is aligned with its lost
  // bits jammed into bit 0, which is far below any rounding position.
  const uint64_t sa = uint64_t(a.mant) << 31;
  uint64_t sb = uint64_t(b.mant) << 31;
  const int d = a.exp - b.exp;
  if (d >= 63) {
    sb = 1;
  } else if (d > 0) {
    const bool lost = (sb & ((1ull << d) - 1)) != 0;
    sb = (sb >> d) | (lost ? 1 : 0);
  }
  const uint64_t sum = (a.sign == b.sign) ? sa + sb : sa - sb;
  if (sum == 0) return make_zero(false);
  const int p = top_bit(sum);
  return round_pack(a.sign, a.exp + (p - 62), sum << (63 - p), false, r, st);
}

uint64_t mul(uint64_t x, uint64_t y, Rounding r, Status& st) {
  const Unpacked a = unpack(x), b = unpack(y);
  const bool sign = a.sign != b.sign;
  if (a.kind == Kind::NaN || b.kind == Kind::NaN) {
    st.invalid = true;
    return NAN_VALUE;
  }
  if (a.kind == Kind::Inf || b.kind == Kind::Inf) {
    if (a.kind == Kind::Zero || b.kind == Kind::Zero) {
      st.invalid = true;
      return NAN_VALUE;
    }
    return make_inf(sign);
  }
  if (a.kind == Kind::Zero || b.kind == Kind::Zero) return make_zero(sign);
  const uint64_t prod = uint64_t(a.mant) * b.mant;  // value prod / 2^62 in [1, 4)
  int exp = a.exp + b.exp - 127;
  uint64_t sig = prod;
  if (prod >> 63) {
    ++exp;
  } else {
    sig <<= 1;
  }
  return round_pack(sign, exp, sig, false, r, st);
}

uint64_t scale(uint64_t x, int32_t n, Rounding r, Status& st) {
  const Unpacked a = unpack(x);
  if (a.kind == Kind::NaN) {
    st.invalid = true;
    return NAN_VALUE;
  }
  if (a.kind == Kind::Inf) return make_inf(a.sign);
  if (a.kind == Kind::Zero) return make_zero(a.sign);
  int64_t e = int64_t(a.exp) + n;
  if (e > 1000) e = 1000;
  if (e < -1000) e = -1000;
  return round_pack(a.sign, int(e), uint64_t(a.mant) << 32, false, r, st);
}

uint64_t from_int(int32_t v, Rounding r, Status& st) {
  if (v == 0) return 0;
  const bool sign = v < 0;
  const uint64_t mag = sign ? uint64_t(-int64_t(v)) : uint64_t(v);
  const int p = top_bit(mag);
  return round_pack(sign, 127 + p, mag << (63 - p), false, r, st);
}

int32_t to_int(uint64_t x, int32_t scale_by, bool toward_zero, Status& st) {
  const Unpacked a = unpack(x);
  if (a.kind == Kind::NaN) {
    st.invalid = true;
    return -1;
  }
  if (a.kind == Kind::Zero) return 0;
  if (a.kind == Kind::Inf) {
    st.overflow = true;
    return a.sign ? INT32_MIN : INT32_MAX;
  }
  const int64_t e = int64_t(a.exp) - 127 + scale_by;  // value = mant / 2^31 * 2^e
  if (e >= 32) {
    st.overflow = true;
    return a.sign ? INT32_MIN : INT32_MAX;
  }
  uint64_t q;
  bool round_up = false;
  if (e >= 31) {
    q = uint64_t(a.mant) << (e - 31);
  } else {
    const int64_t shift = 31 - e;
    if (shift >= 64) {
      q = 0;
    } else {
      q = uint64_t(a.mant) >> shift;
      const uint64_t rem = uint64_t(a.mant) & ((1ull << shift) - 1);
      const uint64_t half = 1ull << (shift - 1);
      if (!toward_zero) round_up = rem > half || (rem == half && (q & 1));
    }
    if (shift >= 64 && !toward_zero) round_up = false;  // |x| < 2^-32 rounds to 0
  }
  if (round_up) ++q;
  if (a.sign) {
    if (q > 0x80000000ull) {
      st.overflow = true;
      return INT32_MIN;
    }
    return int32_t(-int64_t(q));
  }
  if (q > 0x7FFFFFFFull) {
    st.overflow = true;
    return INT32_MAX;
  }
  return int32_t(q);
}

int compare(uint64_t x, uint64_t y) {
  const Unpacked a = unpack(x), b = unpack(y);
  auto key = [](const Unpacked& u) -> int64_t {
    int64_t mag = 0;
    if (u.kind == Kind::Inf) mag = int64_t(0xFF) << 32;
    if (u.kind == Kind::Normal) mag = (int64_t(u.exp) << 32) | u.mant;
    return u.sign ? -mag : mag;
  };
  const int64_t ka = key(a), kb = key(b);
  return ka < kb ? -1 : (ka > kb ? 1 : 0);
}

}  // namespace bdda::sharc::iss::f40
