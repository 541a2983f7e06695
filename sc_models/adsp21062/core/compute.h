// The computation units of the ADSP-21062: fixed- and floating-point ALU, multiplier,
// shifter, and the compute-field interpreter (bits 22..0 of an instruction, sharc.md §3).
//
// Every unit function is pure apart from the flags it is given: it reads its operands, returns
// its result and updates ASTAT/STKY exactly as sharc.md §3.5 and §7.4 describe.
#pragma once

#include <cstdint>

#include "adsp21062/core/state.h"

namespace bdda::sharc::iss {

// Flags and modes a unit reads and writes.
struct Flags {
  uint32_t astat;
  uint32_t stky;
  uint32_t mode1;
};

// Fixed-point ALU (CU = 00, op8 < 0x80, sharc.md §3.2). Returns the result; `writes` is false for
// COMP (no destination). Operands and result are 32-bit fixed-point.
uint32_t alu_fixed(unsigned op8, uint32_t x, uint32_t y, Flags& f, bool& writes);
// Whether op8 is a fixed-point ALU operation this core implements.
bool alu_fixed_valid(unsigned op8);

// Floating-point ALU (CU = 00, op8 >= 0x80). Operands and result are 40-bit register values.
uint64_t alu_float(unsigned op8, uint64_t x, uint64_t y, Flags& f, bool& writes);
bool alu_float_valid(unsigned op8);

// Multiplier (CU = 01, sharc.md §3.3). `mrf`/`mrb` are the accumulators; the function writes the
// selected accumulator for MR destinations and returns the 40-bit value for Rn destinations
// (`writes_rn` says which).
uint64_t multiply(unsigned op8, uint64_t x, uint64_t y, MulResult& mrf, MulResult& mrb, Flags& f,
                  bool& writes_rn);
bool multiply_valid(unsigned op8);

// Shifter (CU = 10, sharc.md §3.4). `rn` is the old destination value (for the OR forms).
// `y` is the count/bit-field operand: Ry for register forms, the 12-bit immediate for type 6.
uint32_t shift(unsigned op8, uint32_t x, uint32_t y, uint32_t rn, Flags& f, bool& writes);
bool shift_valid(unsigned op8);

// Whether a whole 23-bit compute field encodes an operation this core implements.
bool compute_valid(uint32_t field);

// Execute a 23-bit compute field on the state (all operands read before any result is
// written, sharc.md §3.6).
void execute_compute(State& s, uint32_t field);

// Execute the shifter part of a type 6 immediate shift: shiftop6, 12-bit data, Rn, Rx.
void execute_immediate_shift(State& s, unsigned shiftop6, uint32_t data12, int rn, int rx);

// 40-bit float helpers (also used by tests): IEEE single <-> 40-bit register layout.
inline uint64_t float_to_reg(uint32_t ieee) {
  return uint64_t(ieee) << 8;
}
inline uint32_t reg_to_float(uint64_t reg) {
  return uint32_t(reg >> 8);
}

}  // namespace bdda::sharc::iss
