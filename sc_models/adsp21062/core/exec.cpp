// Execution of one decoded instruction, per form of the shared instruction table
// (include/bdda/sharc/isa.h; semantics sharc.md §1.3, §5, §6). Transfer sources are read
// before the compute runs and loaded registers are written after it (sharc.md §3.6).
#include "adsp21062/core/compute.h"
#include "adsp21062/core/core.h"
#include "adsp21062/core/core_hot.h"
#include "adsp21062/core/timing.h"

namespace bdda::sharc::iss {
namespace {

constexpr uint8_t NOT_A_DREG = 0xFF;

}  // namespace

[[gnu::always_inline]] inline void Core::execute_form(const Decoded& d, const CompiledCompute& cc) {
  const uint32_t pc = s_.pc;
  switch (d.form) {
    case Form::Type1DualMove: {
      const int di = d.dm_i, dmr = d.dm_m, pi = 8 + d.pm_i, pmr = 8 + d.pm_m;
      begin_data();
      note_dag_use(di, dmr);
      note_dag_use(pi, pmr);
      const uint32_t da = dag_address(di, m_value(dmr), false, true);
      const uint32_t pa = dag_address(pi, m_value(pmr), false, true);
      uint64_t dv = 0, pv = 0;
      if (d.dm_write) {
        mem_write(da, false, s_.r[d.dm_dreg], d.dm_dreg);
      } else {
        dv = mem_read(da, false, false, d.dm_dreg);
      }
      if (d.pm_write) {
        mem_write(pa, true, s_.r[d.pm_dreg], d.pm_dreg);
      } else {
        pv = mem_read(pa, true, false, d.pm_dreg);
      }
      run_compute(cc);
      if (!d.dm_write) load_dreg(d.dm_dreg, dv);
      if (!d.pm_write) load_dreg(d.pm_dreg, pv);
      end_data(pc);
      return;
    }
    case Form::Type2Compute:
      if (d.cond == 31 || condition(d.cond)) run_compute(cc);
      return;
    case Form::Type3UregMem:
    case Form::Type4DregImmMod: {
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
      return;
    }
    case Form::Type5UregUreg: {
      if (!condition(d.cond)) return;
      const uint64_t v = read_ureg(d.src_ureg);
      run_compute(cc);
      write_ureg(d.ureg, v);
      return;
    }
    case Form::Type6ShiftMove: {
      if (!condition(d.cond)) return;
      const bool pm = d.g != 0;
      const int ir = pm ? 8 + d.i : d.i, mr = pm ? 8 + d.m : d.m;
      note_dag_use(ir, mr);
      const uint32_t a = dag_address(ir, m_value(mr), false, true);
      uint64_t v = 0;
      begin_data();
      if (d.d) {
        mem_write(a, pm, s_.r[d.dreg], d.dreg);
      } else {
        v = mem_read(a, pm, false, d.dreg);
      }
      execute_immediate_shift(s_, d.shiftop, uint32_t(d.imm) & 0xFFF, d.rn, d.rx);
      compute_ran_ = true;
      if (!d.d) load_dreg(d.dreg, v);
      end_data(pc);
      return;
    }
    case Form::Type6Shift:
      if (condition(d.cond)) {
        execute_immediate_shift(s_, d.shiftop, uint32_t(d.imm) & 0xFFF, d.rn, d.rx);
        compute_ran_ = true;
      }
      return;
    case Form::Type7Modify: {
      if (!condition(d.cond)) return;
      const int ir = d.g ? 8 + d.i : d.i, mr = d.g ? 8 + d.m : d.m;
      note_dag_use(ir, mr);
      const int32_t modify = m_value(mr);
      run_compute(cc);
      post_modify(ir, modify);
      return;
    }
    case Form::Type8Jump:
    case Form::Type8JumpRel: {
      if (!condition(d.cond)) {
        charge_untaken();
        return;
      }
      const uint32_t target = d.form == Form::Type8JumpRel ? pc + uint32_t(d.imm) : uint32_t(d.imm);
      jump_modifiers(d);
      branch(target, d.db, d.call, pc);
      return;
    }
    case Form::Type9Indirect:
    case Form::Type9Rel6:
    case Form::Type11Return: {
      // With ELSE: true -> branch only, false -> compute only; without: true -> both.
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
      uint32_t target;
      if (d.form == Form::Type9Indirect) {
        note_dag_use(8 + d.pm_i, 8 + d.pm_m);
        target = s_.dag.i[8 + d.pm_i] + uint32_t(m_value(8 + d.pm_m));
      } else {
        target = pc + uint32_t(d.imm);
      }
      jump_modifiers(d);
      branch(target, d.db, d.call, pc);
      return;
    }
    case Form::Type10Indirect:
    case Form::Type10Rel6: {
      if (condition(d.cond)) {  // jump; no compute, no transfer
        uint32_t target;
        if (d.form == Form::Type10Indirect) {
          note_dag_use(8 + d.pm_i, 8 + d.pm_m);
          target = s_.dag.i[8 + d.pm_i] + uint32_t(m_value(8 + d.pm_m));
        } else {
          target = pc + uint32_t(d.imm);
        }
        branch(target, false, false, pc);
        return;
      }
      charge_untaken();
      note_dag_use(d.dm_i, d.dm_m);
      const uint32_t a = dag_address(d.dm_i, m_value(d.dm_m), false, true);
      uint64_t v = 0;
      begin_data();
      if (d.dm_write) {
        mem_write(a, false, s_.r[d.dm_dreg], d.dm_dreg);
      } else {
        v = mem_read(a, false, false, d.dm_dreg);
      }
      run_compute(cc);
      if (!d.dm_write) load_dreg(d.dm_dreg, v);
      end_data(pc);
      return;
    }
    case Form::Type12LoopImm:
      s_.lcntr = d.count;
      start_loop(pc + uint32_t(d.imm), 15, d.count, true);
      return;
    case Form::Type12LoopUreg: {
      const uint32_t n = read_ureg32(d.ureg);
      s_.lcntr = n;
      start_loop(pc + uint32_t(d.imm), 15, n, true);
      return;
    }
    case Form::Type13Do:
      if (d.cond == 15) {  // DO UNTIL LCE with LCNTR loaded earlier
        start_loop(pc + uint32_t(d.imm), 15, s_.lcntr, true);
      } else {
        start_loop(pc + uint32_t(d.imm), d.cond, 0, false);
      }
      return;
    case Form::Type14Direct:
    case Form::Type15Offset: {
      const bool pm = d.g != 0;
      uint32_t a;
      if (d.form == Form::Type14Direct) {
        a = uint32_t(d.imm);
        if (pm) a &= 0xFFFFFFu;
      } else {
        const int ir = pm ? 8 + d.i : d.i;
        note_dag_use(ir, -1);
        a = dag_address(ir, int32_t(d.imm), true, false);
      }
      const bool px48 = pm && d.ureg == UREG_PX;
      begin_data();
      if (d.d) {
        mem_write(a, pm, px48 ? s_.px : read_ureg(d.ureg), d.ureg);
      } else {
        const uint64_t v = mem_read(a, pm, px48, d.ureg);
        if (px48) {
          s_.px = v;
          declare(UREG_PX);
        } else {
          write_ureg(d.ureg, v);
        }
      }
      end_data(pc);
      return;
    }
    case Form::Type16ImmToMem: {
      const bool pm = d.g != 0;
      const int ir = pm ? 8 + d.i : d.i, mr = pm ? 8 + d.m : d.m;
      note_dag_use(ir, mr);
      const uint32_t a = dag_address(ir, m_value(mr), false, true);
      begin_data();
      mem_write(a, pm, uint64_t(uint32_t(d.imm)) << 8, NOT_A_DREG);
      end_data(pc);
      return;
    }
    case Form::Type17ImmToUreg:
      write_ureg(d.ureg, uint64_t(uint32_t(d.imm)) << 8);
      return;
    case Form::Type18Bit: {
      const uint32_t v = read_sysreg_by_sreg(d.sreg), mask = uint32_t(d.imm);
      switch (d.bop) {
        case 0:
          write_sysreg_by_sreg(d.sreg, v | mask);
          return;
        case 1:
          write_sysreg_by_sreg(d.sreg, v & ~mask);
          return;
        case 2:
          write_sysreg_by_sreg(d.sreg, v ^ mask);
          return;
        case 4:  // TST: BTF = all mask bits set
          s_.astat = (s_.astat & ~astat::BTF) | ((v & mask) == mask ? astat::BTF : 0);
          return;
        case 5:  // XOR: BTF = register equals the mask
          s_.astat = (s_.astat & ~astat::BTF) | (v == mask ? astat::BTF : 0);
          return;
        default:
          fail("unsupported BIT operation", d.bop);
      }
    }
    case Form::Type19ModifyImm: {
      const int ir = d.g ? 8 + d.i : d.i;
      note_dag_use(ir, -1);
      if (d.bitrev) {  // BITREV(I, imm): I = bit-reversed (I + imm)
        const int bits = ir >= 8 ? 24 : 32;
        const uint32_t sum = s_.dag.i[ir] + uint32_t(d.imm);
        s_.dag.i[ir] = bit_reverse(ir >= 8 ? sum & 0xFFFFFFu : sum, bits);
      } else {
        post_modify(ir, int32_t(d.imm));
      }
      return;
    }
    case Form::Type20Stack:
      stack_ops(d.stack);
      return;
    case Form::Type21Nop:
      return;
    case Form::Type22Idle:
    case Form::Type22Idle16:  // IDLE16 (low-power IDLE of later parts): the same wait here
      idle_ = true;
      attention();
      return;
    default:
      fail("instruction form not executable", 0);
  }
}

// (LA): leave one loop level, popping the loop stacks and the PC stack [U-3-18];
// (CI): the current interrupt is no longer in service: status popped if it was pushed, its
// IMASKP bit cleared, PC stack left alone (sharc.md §6.3).
void Core::jump_modifiers(const Decoded& d) {
  if (d.la || d.ci) charge(Cause::LoopAbortJump, t_.loop_abort_jump_extra);
  if (d.la && s_.loop_sp) {
    pop_pc();
    pop_loop();
  }
  if (d.ci && s_.imaskp) {
    attention();
    const int bit = __builtin_ctz(s_.imaskp);
    s_.imaskp &= ~(1u << bit);
    if (irq::PUSHES_STATUS & (1u << bit)) pop_status();
  }
}

// ---------------------------------------------------------------------------------------------
// The interpreter loop (kept with execute_form so that both inline into run()).

[[gnu::always_inline]] inline void Core::step() {
  const uint32_t pc = s_.pc;
  const Slot& slot = decoded(pc);
  next_pc_ = pc + 1;
  extra_ = 0;
  if (pc == loop_test_pc_) {
    const LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    loop_cond_ = e.type == 0 && condition(e.term);  // flags as seen by e-2
  }
  execute_form(slot.d, slot.cc);
  if (__builtin_expect((delay_count_ | bank_delay_) != 0, 0)) {
    if (bank_delay_ && --bank_delay_ == 0) apply_banks(pending_banks_);
    if (delay_count_ && --delay_count_ == 0) {
      next_pc_ = delay_target_;
      if (s_.irptl & s_.imask) attention();  // held off during the slots
    } else if (!delay_count_ && pc - loop_test_pc_ <= loop_end_pc_ - loop_test_pc_) {
      loop_end_checks(pc);
    }
  } else if (pc - loop_test_pc_ <= loop_end_pc_ - loop_test_pc_) {
    // pc within [e-2, e] of the top loop (shorter loops: test and end coincide)
    loop_end_checks(pc);
  }
  s_.pc = next_pc_;
  cycle_ += t_.base_cycles + extra_;
  ++instret_;
}

void Core::traced_step() {
  const State before = s_;
  const uint64_t at = cycle_;
  const uint32_t pc = s_.pc;
  mem_log_.clear();
  declared_.clear();
  compute_ran_ = false;
  step();
  if (compute_ran_) {
    const Decoded& d = slot_for(pc).d;
    compute_destinations(d.compute, declared_);
    // Type 6 immediate shifts carry their operation outside the compute field (BTST: no Rn).
    if ((d.form == Form::Type6Shift || d.form == Form::Type6ShiftMove) && d.shiftop != 0x33)
      declared_.push_back(d.rn);
  }
  emit_commit(before, pc, word_at(pc), at, -1);
}

// The slow path at an instruction boundary: events, interrupt recognition, IDLE. Returns false
// when the core sits in IDLE and nothing internal can wake it.
Core::Service Core::service(uint64_t limit) {
  if (external_stop_) {  // the previous instruction accessed the external port
    external_stop_ = false;
    attention();  // look at events again when run() is called next
    return Service::Stop;
  }
  attention_ = false;
  if (cycle_ >= real_next_event_) {
    process_events();
  } else {
    next_event_ = real_next_event_;
  }
  if (instret_ < hold_until_) {  // right after a system-register write: no recognition
    if (s_.irptl & s_.imask) attention();
  } else if (s_.irptl & s_.imask) {
    const int irq = acceptable_interrupt();
    if (irq >= 0) {
      // The latches just taken need no second look: enter_interrupt() asks for one again if
      // another interrupt is still pending (saves a service() call per interrupt).
      attention_ = false;
      next_event_ = real_next_event_;
      take_interrupt(irq);
      return Service::Again;
    }
  }
  if (idle_) {
    attention_ = false;
    recompute_next_event();
    if (real_next_event_ == UINT64_MAX) return Service::Stop;
    skip_idle_to(real_next_event_ < limit ? real_next_event_ : limit);
    return Service::Again;
  }
  return Service::Step;
}

uint64_t Core::run(uint64_t max_cycles) {
  const uint64_t start = cycle_;
  const uint64_t limit = max_cycles > UINT64_MAX - start ? UINT64_MAX : start + max_cycles;
  if (halted_) return 0;
  external_stop_ = false;
  attention();  // the state may have been changed from outside since the last run
  if (hook_) {
    while (cycle_ < limit) {
      if (cycle_ >= next_event_) {
        const Service r = service(limit);
        if (r == Service::Stop) break;
        if (r == Service::Again) continue;
      }
      traced_step();
    }
  } else {
    while (cycle_ < limit) {
      if (__builtin_expect(cycle_ >= next_event_, 0)) {
        const Service r = service(limit);
        if (r == Service::Stop) break;
        if (r == Service::Again) continue;
      }
      step();
    }
  }
  return cycle_ - start;
}

}  // namespace bdda::sharc::iss
