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

ComputeFn fixed_alu_handler(unsigned op) {
  switch (op) {
#define BDDA_FIXED_OP(n) \
  case n:                \
    return &fixed_alu<n>;
    BDDA_FIXED_OP(0x01)
    BDDA_FIXED_OP(0x02)
    BDDA_FIXED_OP(0x05) BDDA_FIXED_OP(0x06) BDDA_FIXED_OP(0x09) BDDA_FIXED_OP(0x0A)
        BDDA_FIXED_OP(0x21) BDDA_FIXED_OP(0x22) BDDA_FIXED_OP(0x25) BDDA_FIXED_OP(0x26)
            BDDA_FIXED_OP(0x29) BDDA_FIXED_OP(0x2A) BDDA_FIXED_OP(0x30) BDDA_FIXED_OP(0x40)
                BDDA_FIXED_OP(0x41) BDDA_FIXED_OP(0x42) BDDA_FIXED_OP(0x43) BDDA_FIXED_OP(0x61)
                    BDDA_FIXED_OP(0x62) BDDA_FIXED_OP(0x63)
#undef BDDA_FIXED_OP
                        default : return &generic;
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
