// Execution of the program-flow instructions, Types 8 to 11 (include/bdda/sharc/isa.h;
// sharc.md §6.3): jumps, calls and returns, some with a compute or a DM transfer.
// Included by exec.cpp only, so that these inline into the interpreter loop.
#pragma once

#include "adsp21062/core/compute.h"
#include "adsp21062/core/core.h"
#include "adsp21062/core/core_hot.h"

namespace bdda::sharc::iss {

// Type 8: IF cond JUMP/CALL addr24, or (PC, rel24).
[[gnu::always_inline]] inline void Core::exec_jump(const Decoded& d, uint32_t pc) {
  if (!condition(d.cond)) {
    charge_untaken();
    return;
  }
  const uint32_t target = d.form == Form::Type8JumpRel ? pc + uint32_t(d.imm) : uint32_t(d.imm);
  jump_modifiers(d);
  branch(target, d.db, d.call, pc);
}

// The target of Types 9 and 10: (Md, Ic) when `indirect`, else (PC, rel6).
[[gnu::always_inline]] inline uint32_t Core::branch_target(const Decoded& d, bool indirect,
                                                           uint32_t pc) {
  if (!indirect) return pc + uint32_t(d.imm);
  note_dag_use(8 + d.pm_i, 8 + d.pm_m);
  return s_.dag.i[8 + d.pm_i] + uint32_t(m_value(8 + d.pm_m));
}

// Types 9 and 11: IF cond JUMP/CALL (Md, Ic) or (PC, rel6), or RTS/RTI, [ELSE] compute.
// With ELSE: true -> branch only, false -> compute only; without: true -> both.
[[gnu::always_inline]] inline void Core::exec_branch_compute(const Decoded& d,
                                                             const CompiledCompute& cc,
                                                             uint32_t pc) {
  const bool c = condition(d.cond);
  const bool do_compute = d.else_branch ? !c : c;
  if (do_compute) run_compute(cc);
  if (!c) {
    charge_untaken();
    return;
  }
  if (d.form == Form::Type11Return) {
    do_return(d.rti != 0, d.db != 0, d.lr != 0);
    return;
  }
  const uint32_t target = branch_target(d, d.form == Form::Type9Indirect, pc);
  jump_modifiers(d);
  branch(target, d.db, d.call, pc);
}

// Type 10: IF cond JUMP (Md, Ic) or (PC, rel6), ELSE compute, DM(Ia, Mb) <-> dreg.
[[gnu::always_inline]] inline void Core::exec_branch_else_move(const Decoded& d,
                                                               const CompiledCompute& cc,
                                                               uint32_t pc) {
  if (condition(d.cond)) {  // jump; no compute, no transfer
    branch(branch_target(d, d.form == Form::Type10Indirect, pc), false, false, pc);
    return;
  }
  charge_untaken();
  note_dag_use(d.dm_i, d.dm_m);
  const uint32_t a = dag_address(d.dm_i, m_value(d.dm_m), false, true);
  begin_data();
  const uint64_t v = dreg_transfer(a, false, d.dm_write, d.dm_dreg);
  run_compute(cc);
  if (!d.dm_write) load_dreg(d.dm_dreg, v);
  end_data(pc);
}

}  // namespace bdda::sharc::iss
