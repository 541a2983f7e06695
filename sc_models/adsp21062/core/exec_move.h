// Execution of the compute-and-move instructions, Types 1 to 7 (include/bdda/sharc/isa.h;
// sharc.md §1.3, §5): a compute with a register or memory transfer. Transfer sources are read
// before the compute runs and loaded registers are written after it (sharc.md §3.6).
// Included by exec.cpp only, so that these inline into the interpreter loop.
#pragma once

#include "adsp21062/core/compute.h"
#include "adsp21062/core/core.h"
#include "adsp21062/core/core_hot.h"

namespace bdda::sharc::iss {

// Type 1: compute, dreg <-> DM(Ia, Mb), dreg <-> PM(Ic, Md).
[[gnu::always_inline]] inline void Core::exec_dual_move(const Decoded& d, const CompiledCompute& cc,
                                                        uint32_t pc) {
  const int di = d.dm_i, dmr = d.dm_m, pi = 8 + d.pm_i, pmr = 8 + d.pm_m;
  begin_data();
  note_dag_use(di, dmr);
  note_dag_use(pi, pmr);
  const uint32_t da = dag_address(di, m_value(dmr), false, true);
  const uint32_t pa = dag_address(pi, m_value(pmr), false, true);
  const uint64_t dv = dreg_transfer(da, false, d.dm_write, d.dm_dreg);
  const uint64_t pv = dreg_transfer(pa, true, d.pm_write, d.pm_dreg);
  run_compute(cc);
  if (!d.dm_write) load_dreg(d.dm_dreg, dv);
  if (!d.pm_write) load_dreg(d.pm_dreg, pv);
  end_data(pc);
}

// Type 2: IF cond compute.
[[gnu::always_inline]] inline void Core::exec_compute(const Decoded& d, const CompiledCompute& cc) {
  if (d.cond == 31 || condition(d.cond)) run_compute(cc);
}

// Types 3 and 4: IF cond compute, ureg <-> DM/PM(I, M) (Type 3) or dreg <-> DM/PM(I, imm6)
// (Type 4), pre-modify or post-modify.
[[gnu::always_inline]] inline void Core::exec_dag_move(const Decoded& d, const CompiledCompute& cc,
                                                       uint32_t pc) {
  if (!condition(d.cond)) return;
  const bool pm = d.g != 0, post = d.u != 0;
  const int ir = pm ? 8 + d.i : d.i;
  int32_t modify;
  uint8_t code;
  if (d.form == Form::Type3UregMem) {
    const int mr = pm ? 8 + d.m : d.m;
    note_dag_use(ir, mr);
    modify = m_value(mr);
    code = d.ureg;
  } else {
    note_dag_use(ir, -1);
    modify = int32_t(d.imm);
    code = d.dreg;
  }
  const uint32_t a = dag_address(ir, modify, !post, post);
  const bool px48 = pm && code == UREG_PX;
  begin_data();
  if (d.d) {
    mem_write(a, pm, px48 ? s_.px : read_ureg(code), code);
    run_compute(cc);
  } else {
    const uint64_t v = mem_read(a, pm, px48, code);
    run_compute(cc);
    if (px48) {
      s_.px = v;
      declare(UREG_PX);
    } else {
      write_ureg(code, v);
    }
  }
  end_data(pc);
}

// Type 5: IF cond compute, ureg = ureg.
[[gnu::always_inline]] inline void Core::exec_ureg_move(const Decoded& d,
                                                        const CompiledCompute& cc) {
  if (!condition(d.cond)) return;
  const uint64_t v = read_ureg(d.src_ureg);
  run_compute(cc);
  write_ureg(d.ureg, v);
}

// Type 6 with a transfer: IF cond immediate shift, dreg <-> DM/PM(I, M).
[[gnu::always_inline]] inline void Core::exec_shift_move(const Decoded& d, uint32_t pc) {
  if (!condition(d.cond)) return;
  const bool pm = d.g != 0;
  const int ir = pm ? 8 + d.i : d.i, mr = pm ? 8 + d.m : d.m;
  note_dag_use(ir, mr);
  const uint32_t a = dag_address(ir, m_value(mr), false, true);
  begin_data();
  const uint64_t v = dreg_transfer(a, pm, d.d, d.dreg);
  execute_immediate_shift(s_, d.shiftop, uint32_t(d.imm) & 0xFFF, d.rn, d.rx);
  compute_ran_ = true;
  if (!d.d) load_dreg(d.dreg, v);
  end_data(pc);
}

// Type 6 without a transfer: IF cond immediate shift.
[[gnu::always_inline]] inline void Core::exec_shift(const Decoded& d) {
  if (condition(d.cond)) {
    execute_immediate_shift(s_, d.shiftop, uint32_t(d.imm) & 0xFFF, d.rn, d.rx);
    compute_ran_ = true;
  }
}

// Type 7: IF cond compute, MODIFY(I, M).
[[gnu::always_inline]] inline void Core::exec_modify(const Decoded& d, const CompiledCompute& cc) {
  if (!condition(d.cond)) return;
  const int ir = d.g ? 8 + d.i : d.i, mr = d.g ? 8 + d.m : d.m;
  note_dag_use(ir, mr);
  const int32_t modify = m_value(mr);
  run_compute(cc);
  post_modify(ir, modify);
}

}  // namespace bdda::sharc::iss
