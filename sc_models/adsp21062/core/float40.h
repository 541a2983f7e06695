// 40-bit SHARC floating point (1 sign, 8 exponent, 31 fraction bits; IEEE single is the same
// layout with the low 8 fraction bits zero), as the 2106x computes it:
// denormal inputs read as zero, results that underflow flush to zero, results rounded to
// 32 bits (MODE1.RND32) or 40 bits, round-to-nearest-even or round-to-zero (MODE1.TRUNCATE).
#pragma once

#include <cstdint>

namespace bdda::sharc::iss::f40 {

enum class Kind { Zero, Normal, Inf, NaN };

struct Unpacked {
  Kind kind;
  bool sign;
  int exp;        // biased exponent of a Normal number
  uint32_t mant;  // significand with the hidden bit at bit 31
};

constexpr uint64_t NAN_VALUE = 0xFFFFFFFFFFull;  // all ones: the 2106x's NaN result
constexpr uint64_t SIGN = 1ull << 39;

Unpacked unpack(uint64_t v);

// Outcome flags of one rounding step.
struct Status {
  bool overflow = false, underflow = false, invalid = false;
};

struct Rounding {
  bool truncate;  // MODE1.TRUNCATE: round towards zero
  bool rnd32;     // MODE1.RND32: round to 24-bit significand (IEEE single)
};

// Round sign * sig * 2^(exp2) with `sig` having its top bit at bit 63 (and `sticky` for any
// bits below), pack it. `exp` is the biased exponent that sig's bit 63 stands for.
uint64_t round_pack(bool sign, int exp, uint64_t sig, bool sticky, Rounding r, Status& st);

uint64_t add(uint64_t x, uint64_t y, bool subtract, Rounding r, Status& st);
uint64_t mul(uint64_t x, uint64_t y, Rounding r, Status& st);
// x * 2^n (SCALB).
uint64_t scale(uint64_t x, int32_t n, Rounding r, Status& st);
// Signed integer -> float.
uint64_t from_int(int32_t v, Rounding r, Status& st);
// Float -> signed integer; `toward_zero` selects truncation, else nearest even. Saturates.
int32_t to_int(uint64_t x, int32_t scale_by, bool toward_zero, Status& st);

inline bool is_negative(uint64_t v) {
  return (v & SIGN) != 0;
}
// Comparison of two non-NaN values: -1, 0, 1 (+0 == -0).
int compare(uint64_t x, uint64_t y);

}  // namespace bdda::sharc::iss::f40
