// Compute handlers specialised per opcode (see compiled_compute.h). Fixed-point ALU operations
// get their own instantiation of alu_fixed_impl; everything else runs execute_compute().
#include "adsp21062/core/compiled_compute.h"

#include "adsp21062/core/alu_fixed_impl.h"
#include "adsp21062/core/compute.h"

namespace bdda::sharc::iss {
namespace {

template <unsigned OP>
void fixed_alu(State& s, const CompiledCompute& c) {
  Flags f{s.astat, s.stky, s.mode1};
  bool writes = false;
  const uint32_t r = alu_fixed_impl(OP, s.rf(c.rx), s.rf(c.ry), f, writes);
  if (writes) s.set_rf(c.rn, r);
  s.astat = f.astat;
  s.stky = f.stky;
}

void generic(State& s, const CompiledCompute& c) {
  execute_compute(s, c.field);
}

// Hand-specialised add/subtract family (Rx + Ry, Rx - Ry, Rx + 1, Rx - 1): the same results and
// flags as alu_fixed_impl (sharc.md §3.5) with fewer operations; ALUSAT takes the general path.
template <unsigned OP>
void fast_add(State& s, const CompiledCompute& c) {
  if (s.mode1 & mode1::ALUSAT) return fixed_alu<OP>(s, c);
  const uint32_t x = s.rf(c.rx);
  uint32_t y = 0xFFFFFFFFu, cin = 0;  // 0x2A: Rx - 1
  if (OP == 0x01) y = s.rf(c.ry);
  if (OP == 0x02) {
    y = ~s.rf(c.ry);
    cin = 1;
  }
  if (OP == 0x29) y = 1;
  const uint64_t sum = uint64_t(x) + y + cin;
  const uint32_t r = uint32_t(sum);
  const uint32_t ov = ((x ^ r) & (y ^ r)) >> 31;
  const uint32_t carry = uint32_t(sum >> 32);
  s.astat = (s.astat & ~astat::ALU_FLAGS) | (r == 0 ? astat::AZ : 0u) | ((r >> 31) << 2) |
            (ov << 1) | (carry << 3);
  s.stky |= ov << 2;  // AOS
  s.set_rf(c.rn, r);
}

// Logic operations and PASS: AZ and AN only.
template <unsigned OP>
void fast_logic(State& s, const CompiledCompute& c) {
  const uint32_t x = s.rf(c.rx), y = s.rf(c.ry);
  uint32_t r = x;  // 0x21 PASS
  if (OP == 0x40) r = x & y;
  if (OP == 0x41) r = x | y;
  if (OP == 0x42) r = x ^ y;
  s.astat = (s.astat & ~astat::ALU_FLAGS) | (r == 0 ? astat::AZ : 0u) | ((r >> 31) << 2);
  s.set_rf(c.rn, r);
}

// COMP(Rx, Ry): AZ equal, AN less (signed), CACC shifted with "greater" in bit 31.
void fast_comp(State& s, const CompiledCompute& c) {
  const int32_t a = int32_t(s.rf(c.rx)), b = int32_t(s.rf(c.ry));
  const uint32_t cacc = ((s.astat >> 1) & 0x7F000000u) | (a > b ? 0x80000000u : 0u);
  s.astat = (s.astat & ~(astat::ALU_FLAGS | 0xFF000000u)) | cacc | (a == b ? astat::AZ : 0u) |
            (a < b ? astat::AN : 0u);
}

ComputeFn fixed_alu_handler(unsigned op) {
  switch (op) {
    case 0x01:
      return &fast_add<0x01>;
    case 0x02:
      return &fast_add<0x02>;
    case 0x29:
      return &fast_add<0x29>;
    case 0x2A:
      return &fast_add<0x2A>;
    case 0x21:
      return &fast_logic<0x21>;
    case 0x40:
      return &fast_logic<0x40>;
    case 0x41:
      return &fast_logic<0x41>;
    case 0x42:
      return &fast_logic<0x42>;
    case 0x0A:
      return &fast_comp;
    case 0x05:
      return &fixed_alu<0x05>;
    case 0x06:
      return &fixed_alu<0x06>;
    case 0x09:
      return &fixed_alu<0x09>;
    case 0x22:
      return &fixed_alu<0x22>;
    case 0x25:
      return &fixed_alu<0x25>;
    case 0x26:
      return &fixed_alu<0x26>;
    case 0x30:
      return &fixed_alu<0x30>;
    case 0x43:
      return &fixed_alu<0x43>;
    case 0x61:
      return &fixed_alu<0x61>;
    case 0x62:
      return &fixed_alu<0x62>;
    case 0x63:
      return &fixed_alu<0x63>;
    default:
      return &generic;
  }
}

}  // namespace

CompiledCompute compile_compute(uint32_t field) {
  CompiledCompute c;
  field &= 0x7FFFFF;
  c.field = field;
  if (field == 0) return c;
  c.rn = (field >> 8) & 0xF;
  c.rx = (field >> 4) & 0xF;
  c.ry = field & 0xF;
  const unsigned cu = (field >> 20) & 3, op8 = (field >> 12) & 0xFF;
  const bool single_fixed_alu = !(field & 0x400000) && cu == 0 && op8 < 0x70;
  c.fn = single_fixed_alu ? fixed_alu_handler(op8) : &generic;
  return c;
}

}  // namespace bdda::sharc::iss
