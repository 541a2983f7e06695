// A compute field compiled once, when its instruction enters the decode cache: a handler
// specialised for the operation plus its register numbers, so that executing it needs no
// field decoding (the Spike-style fast path). Semantics are exactly execute_compute()'s.
#pragma once

#include <cstdint>

#include "adsp21062/core/state.h"

namespace bdda::sharc::iss {

struct CompiledCompute;
using ComputeFn = void (*)(State&, const CompiledCompute&);

struct CompiledCompute {
  ComputeFn fn = nullptr;  // nullptr: no compute (field 0)
  uint32_t field = 0;
  uint8_t rn = 0, rx = 0, ry = 0;
  void run(State& s) const {
    if (fn) fn(s, *this);
  }
};

CompiledCompute compile_compute(uint32_t field);

}  // namespace bdda::sharc::iss
