// The ADSP-21062 core: decode cache, instruction execution, sequencer (branches, loops, stacks),
// interrupts and the timer. Cycle rules come from timing.h; each is charged in one function
// below named after it (charge_*, take_interrupt, short-loop exit in loop_end_checks, timer in
// write_mode2/write_tcount/process_events).
#include "adsp21062/core/core.h"

#include <algorithm>
#include <cstdio>

#include "adsp21062/core/compute.h"
#include "adsp21062/core/core_hot.h"
#include "adsp21062/core/timing.h"

namespace bdda::sharc::iss {

Error::Error(uint32_t pc, uint64_t word, const std::string& what)
    : std::runtime_error("SHARC core stopped at PC " + hex(pc, 5) + " (word " + hex(word, 12) +
                         "): " + what),
      pc_(pc),
      word_(word) {}

Core::Core(ExternalPort& port) : port_(port), slots_(kSlots), slot_base_(slots_.data()) {
  reset();
}

void Core::reset() {
  s_ = State{};
  s_.iop.reg[IopRegisters::SYSCON] = IopRegisters::SYSCON_RESET;
  s_.iop.reg[IopRegisters::WAIT] = IopRegisters::WAIT_RESET;
  s_.iop.reg[IopRegisters::VIRPT] = irq::VECTOR_BASE + irq::VECTOR_STRIDE * irq::VIRPTI;
  idle_ = halted_ = false;
  delay_count_ = 0;
  hold_until_ = 0;
  bank_delay_ = 0;
  banks_mode1_ = pending_banks_ = 0;
  timer_on_ = false;
  timer_prev_zero_ = UINT64_MAX;
  pin_latch_at_ = {};
  pin_level_ = {};
  dag_loaded_ = 0;
  dag_load_at_ = 0;
  cache_valid_ = {};
  cache_lru_ = {};
  refresh_loop_cache();
  update_stack_flags();
  recompute_next_event();
}

// ---------------------------------------------------------------------------------------------
// Memory

void Core::invalidate_decoded(int block, uint32_t index32) {
  uint32_t w[2];
  const int n = mem_.overlapping48(index32, w);
  for (int k = 0; k < n; ++k) invalidate_slot(block * addr::BLOCK_INSTRUCTIONS + w[k]);
}

void Core::write_pm48(uint32_t address, uint64_t word) {
  int blk;
  uint32_t idx;
  if (internal_block(address, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS) {
    mem_.write48(blk, idx, word & kWordMask);
    invalidate_slot(blk * addr::BLOCK_INSTRUCTIONS + idx);
    return;
  }
  if (address >= addr::EXTERNAL_BEGIN) {
    ExternalAccess a{address, word & kWordMask, true, Bus::Pm, cycle_};
    port_.access(a);
    return;
  }
  throw Error(address, word, "no 48-bit memory at this address");
}

uint64_t Core::read_pm48(uint32_t address) {
  int blk;
  uint32_t idx;
  if (internal_block(address, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS)
    return mem_.read48(blk, idx);
  if (address >= addr::EXTERNAL_BEGIN) {
    ExternalAccess a{address, 0, false, Bus::Pm, cycle_};
    port_.access(a);
    return a.data & kWordMask;
  }
  throw Error(address, 0, "no 48-bit memory at this address");
}

void Core::write_dm32(uint32_t address, uint32_t value) {
  int blk;
  uint32_t idx;
  if (internal_block(address, blk, idx)) {
    mem_.write32(blk, idx, value);
    invalidate_overlapping(blk, idx);
  } else if (address < addr::IOP_END) {
    s_.iop.reg[address] = value;
  } else if (address >= addr::EXTERNAL_BEGIN) {
    ExternalAccess a{address, value, true, Bus::Dm, cycle_};
    port_.access(a);
  } else {
    throw Error(address, value, "no 32-bit memory at this address");
  }
}

uint32_t Core::read_dm32(uint32_t address) {
  int blk;
  uint32_t idx;
  if (internal_block(address, blk, idx)) return mem_.read32(blk, idx);
  if (address < addr::IOP_END) return s_.iop.reg[address];
  if (address >= addr::EXTERNAL_BEGIN) {
    ExternalAccess a{address, 0, false, Bus::Dm, cycle_};
    port_.access(a);
    return uint32_t(a.data);
  }
  throw Error(address, 0, "no 32-bit memory at this address");
}

// ---------------------------------------------------------------------------------------------
// DAGs (sharc.md §5)

// ---------------------------------------------------------------------------------------------
// Universal registers (sharc.md §4). Values in register layout: R registers 40 bits, 32-bit
// registers in bits 39..8, PX as its top 40 bits.

uint64_t Core::read_ureg(uint8_t code) {
  const int n = code & 0xF;
  switch (code >> 4) {
    case 0x0:
      return s_.r[n];
    case 0x1:
      return uint64_t(s_.dag.i[n]) << 8;
    case 0x2:
      return uint64_t(s_.dag.m[n]) << 8;
    case 0x3:
      return uint64_t(s_.dag.l[n]) << 8;
    case 0x4:
      return uint64_t(s_.dag.b[n]) << 8;
    default:
      break;
  }
  if (code == UREG_PX) return s_.px >> 8;  // PX as a 40-bit register value
  return uint64_t(read_ureg32(code)) << 8;
}

uint32_t Core::read_ureg32(uint8_t code) {
  const int n = code & 0xF;
  switch (code >> 4) {
    case 0x0:
      return s_.rf(n);
    case 0x1:
      return s_.dag.i[n];
    case 0x2:
      return s_.dag.m[n];
    case 0x3:
      return s_.dag.l[n];
    case 0x4:
      return s_.dag.b[n];
    default:
      break;
  }
  switch (code) {
    case 0x60:
      return s_.pc + 2;  // FADDR: the instruction being fetched
    case 0x61:
      return s_.pc + 1;  // DADDR: the instruction being decoded
    case 0x63:
      return s_.pc;
    case 0x64:
      return s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : 0xFFFFFFFFu;
    case 0x65:
      return uint32_t(s_.pcstkp);
    case 0x66:
      return s_.loop_sp ? s_.loop_stack[s_.loop_sp - 1].packed() : 0xFFFFFFFFu;
    case 0x67:
      return s_.curlcntr();
    case 0x68:
      return s_.lcntr;
    case 0xDB:
      return uint32_t(s_.px >> 16);  // 32-bit view of PX: PX2
    case 0xDC:
      return uint32_t(s_.px & 0xFFFF);
    case 0xDD:
      return uint32_t(s_.px >> 16);
    case 0xDE:
      return s_.timer.tperiod;
    case 0xDF:
      return tcount();
    default:
      break;
  }
  if ((code & 0xF0) == 0x70) return read_sysreg_by_sreg(code & 0xF);
  fail("read of unsupported register code " + hex(code, 2), code);
}

void Core::write_ureg(uint8_t code, uint64_t v) {
  declare(code);
  if (code < 0x10) {
    s_.r[code] = v & 0xFFFFFFFFFFull;
    return;
  }
  if (code == UREG_PX) {
    s_.px = (v & 0xFFFFFFFFFFull) << 8;
    return;
  }
  write_ureg32(code, uint32_t(v >> 8));
}

void Core::write_ureg32(uint8_t code, uint32_t v) {
  declare(code);
  const int n = code & 0xF;
  const bool dag2 = n >= 8;
  note_dag_load(code);
  switch (code >> 4) {
    case 0x0:
      s_.set_rf(n, v);
      return;
    case 0x1:
      s_.dag.i[n] = dag2 ? v & 0xFFFFFFu : v;
      return;
    case 0x2:
      s_.dag.m[n] = dag2 ? uint32_t(sext(v & 0xFFFFFFu, 24)) : v;
      return;
    case 0x3:
      s_.dag.l[n] = dag2 ? v & 0xFFFFFFu : v;
      return;
    case 0x4:  // writing B also loads I (sharc.md §4)
      s_.dag.b[n] = s_.dag.i[n] = dag2 ? v & 0xFFFFFFu : v;
      return;
    default:
      break;
  }
  switch (code) {
    case 0x64:
      if (s_.pcstkp) s_.pc_stack[s_.pcstkp - 1] = v & 0xFFFFFFu;
      return;
    case 0x65:
      s_.pcstkp = int(v > PC_STACK_DEPTH ? PC_STACK_DEPTH : v);
      update_stack_flags();
      return;
    case 0x66:
      if (s_.loop_sp) {
        LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
        e.end = v & 0xFFFFFFu;
        e.term = (v >> 24) & 0x1F;
        e.type = v >> 30;
        refresh_loop_cache();
      }
      return;
    case 0x67:
      if (s_.loop_sp) s_.lcntr_stack[s_.loop_sp - 1] = v;
      return;
    case 0x68:
      s_.lcntr = v;
      return;
    case 0xDB:
      s_.px = uint64_t(v) << 16;
      return;
    case 0xDC:
      s_.px = (s_.px & ~0xFFFFull) | (v & 0xFFFF);
      return;
    case 0xDD:
      s_.px = (s_.px & 0xFFFFull) | (uint64_t(v) << 16);
      return;
    case 0xDE:
      s_.timer.tperiod = v;
      return;
    case 0xDF:
      write_tcount(v);
      return;
    default:
      break;
  }
  if ((code & 0xF0) == 0x70) {
    write_sysreg_by_sreg(code & 0xF, v);
    return;
  }
  fail("write of unsupported register code " + hex(code, 2), code);
}

uint32_t Core::read_sysreg_by_sreg(unsigned sreg) {
  switch (sreg) {
    case 0x0:
      return s_.ustat1;
    case 0x1:
      return s_.ustat2;
    case 0x9:
      return s_.irptl;
    case 0xA:
      return s_.mode2;
    case 0xB:
      return s_.mode1;
    case 0xC:
      return s_.astat;
    case 0xD:
      return s_.imask;
    case 0xE:
      return s_.stky;
    case 0xF:
      return s_.imaskp;
    default:
      fail("unsupported system register " + hex(sreg, 1), sreg);
  }
}

void Core::write_sysreg_by_sreg(unsigned sreg, uint32_t v) {
  switch (sreg) {
    case 0x0:
      s_.ustat1 = v;
      return;
    case 0x1:
      s_.ustat2 = v;
      return;
    case 0x9:
      s_.irptl = v;
      hold_interrupts();
      return;
    case 0xA:
      write_mode2(v);
      return;
    case 0xB:
      write_mode1(v);
      return;
    case 0xC: {  // FLAG input bits follow the pins (sharc.md §2)
      const uint32_t flg = 0xFu << 19;
      const uint32_t outputs = (s_.mode2 >> 15) & 0xF;
      const uint32_t keep_pins = (~outputs & 0xF) << 19;
      s_.astat = (v & ~(flg & keep_pins)) | ((uint32_t(s_.flag_pins) << 19) & keep_pins);
      return;
    }
    case 0xD:
      s_.imask = v;
      hold_interrupts();
      return;
    case 0xE:
      s_.stky = v;
      update_stack_flags();
      return;
    case 0xF:
      s_.imaskp = v;
      hold_interrupts();
      return;
    default:
      fail("unsupported system register " + hex(sreg, 1), sreg);
  }
}

void Core::write_mode1(uint32_t v) {
  s_.mode1 = v;
  pending_banks_ = v;
  bank_delay_ = int(t_.sysreg_effect_latency) + 1;  // counted down after this instruction
  hold_interrupts();
}

void Core::apply_banks(uint32_t m) {
  const uint32_t diff = (banks_mode1_ ^ m) & mode1::BANK_SELECTS;
  if (!diff) {
    banks_mode1_ = m;
    return;
  }
  auto swap_r = [&](int from) {
    for (int k = from; k < from + 8; ++k) std::swap(s_.r[k], s_.r_alt[k]);
  };
  auto swap_dag = [&](int from) {
    for (int k = from; k < from + 4; ++k) {
      std::swap(s_.dag.i[k], s_.dag_alt.i[k]);
      std::swap(s_.dag.m[k], s_.dag_alt.m[k]);
      std::swap(s_.dag.l[k], s_.dag_alt.l[k]);
      std::swap(s_.dag.b[k], s_.dag_alt.b[k]);
    }
  };
  if (diff & mode1::SRRFL) swap_r(0);
  if (diff & mode1::SRRFH) swap_r(8);
  if (diff & mode1::SRD1L) swap_dag(0);
  if (diff & mode1::SRD1H) swap_dag(4);
  if (diff & mode1::SRD2L) swap_dag(8);
  if (diff & mode1::SRD2H) swap_dag(12);
  if (diff & mode1::SRCU) {
    std::swap(s_.mrf, s_.mrf_alt);
    std::swap(s_.mrb, s_.mrb_alt);
  }
  banks_mode1_ = m;
}

// ---------------------------------------------------------------------------------------------
// Timer (sharc.md §7.5; rules in timing.h)

uint32_t Core::tcount() {
  if (!timer_on_) return s_.timer.tcount;
  // TCOUNT as it stood at the end of the previous cycle.
  if (cycle_ >= 1 && timer_prev_zero_ == cycle_ - 1) return 0;
  return uint32_t(timer_zero_ - (cycle_ - 1));
}

void Core::write_tcount(uint32_t v) {
  s_.timer.tcount = v;
  if (timer_on_) {
    timer_zero_ = cycle_ + t_.timer_start_latency + v - 1;
    timer_prev_zero_ = UINT64_MAX;
    recompute_next_event();
  }
}

void Core::write_mode2(uint32_t v) {
  const bool was_on = (s_.mode2 & mode2::TIMEN) != 0, on = (v & mode2::TIMEN) != 0;
  if (was_on && !on && timer_on_) {  // stop: keep the count after this cycle's decrement
    s_.timer.tcount = timer_zero_ >= cycle_ ? uint32_t(timer_zero_ - cycle_) : 0;
    timer_on_ = false;
  }
  s_.mode2 = v;
  if (!was_on && on) {
    timer_on_ = true;
    timer_zero_ = cycle_ + t_.timer_start_latency + s_.timer.tcount - 1;
    timer_prev_zero_ = UINT64_MAX;
  }
  hold_interrupts();
  recompute_next_event();
}

// ---------------------------------------------------------------------------------------------
// Interrupts (sharc.md §7.2-7.3)

void Core::latch(int bit) {
  // While an interrupt is in service its IRPTL bit is held clear [H26-LATCH].
  if (s_.imaskp & (1u << bit)) return;
  s_.irptl |= 1u << bit;
  attention();
}

void Core::raise_irq(int pin) {
  if (pin < 0 || pin > 2) return;
  pin_latch_at_[pin] = cycle_ + t_.irq_pin_sync_cycles;
  pin_raised_at_[pin] = cycle_;
  recompute_next_event();
}

void Core::write_virpt_external(uint32_t value) {
  // Ignored while a vector interrupt is in service; a pending one takes the new vector.
  if (s_.imaskp & (1u << irq::VIRPTI)) return;
  s_.iop.reg[IopRegisters::VIRPT] = value;
  pin_latch_at_[3] = cycle_ + t_.virpt_latency - t_.interrupt_entry_cycles;
  pin_raised_at_[3] = cycle_;
  recompute_next_event();
}

void Core::set_irq_level(int pin, bool asserted) {
  if (pin < 0 || pin > 2) return;
  const bool rising = asserted && !pin_level_[pin];
  pin_level_[pin] = asserted;
  if (rising) raise_irq(pin);
}

void Core::set_flag_input(int flag, bool level) {
  if (flag < 0 || flag > 3) return;
  const uint8_t bit = uint8_t(1u << flag);
  s_.flag_pins = level ? (s_.flag_pins | bit) : (s_.flag_pins & ~bit);
  if (!((s_.mode2 >> (15 + flag)) & 1)) {
    s_.astat = (s_.astat & ~(1u << (19 + flag))) | (level ? 1u << (19 + flag) : 0);
  }
}

void Core::recompute_next_event() {
  uint64_t next = timer_on_ ? timer_zero_ + 1 : UINT64_MAX;
  if (pin_latch_at_[0] | pin_latch_at_[1] | pin_latch_at_[2] | pin_latch_at_[3]) {
    for (uint64_t at : pin_latch_at_)
      if (at && at < next) next = at;
  }
  real_next_event_ = next;
  next_event_ = attention_ ? 0 : next;
}

void Core::process_events() {
  if (timer_on_ && cycle_ > timer_zero_) {
    latch(irq::TMZHI);
    latch(irq::TMZLI);
    // At least one cycle (TPERIOD = 0 with no reload cycle would never move on).
    const uint64_t period =
        std::max<uint64_t>(1, uint64_t(s_.timer.tperiod) + t_.timer_reload_cycles);
    const uint64_t late = cycle_ - 1 - timer_zero_;
    const uint64_t k = late < period ? 0 : late / period;  // whole periods skipped (IDLE)
    timer_prev_zero_ = timer_zero_ + k * period;
    timer_zero_ = timer_prev_zero_ + period;
  }
  static constexpr int pin_bit[4] = {irq::IRQ0I, irq::IRQ1I, irq::IRQ2I, irq::VIRPTI};
  if (pin_latch_at_[0] | pin_latch_at_[1] | pin_latch_at_[2] | pin_latch_at_[3]) {
    for (int p = 0; p < 4; ++p) {
      if (pin_latch_at_[p] && cycle_ >= pin_latch_at_[p]) {
        latch(pin_bit[p]);
        pin_latch_at_[p] = 0;
      }
    }
  }
  recompute_next_event();
}

void Core::skip_idle_to(uint64_t to) {
  if (to <= cycle_) return;
  // The pending pin latch whose way (edge/write to latch) overlaps [cycle_, to) the most.
  uint64_t on_way = 0;
  int pin = -1;
  for (int p = 0; p < 4; ++p) {
    if (!pin_latch_at_[p]) continue;
    const uint64_t lo = std::max(cycle_, pin_raised_at_[p]), hi = std::min(to, pin_latch_at_[p]);
    if (hi > lo && hi - lo > on_way) {
      on_way = hi - lo;
      pin = p;
    }
  }
  if (pin >= 0) by_cause_[int(pin == 3 ? Cause::VirptLatency : Cause::PinSync)] += on_way;
  by_cause_[int(Cause::Idle)] += to - cycle_ - on_way;
  cycle_ = to;
}

int Core::acceptable_interrupt() const {
  const uint32_t pending = s_.irptl & s_.imask;
  // Rule 12: nothing between a delayed branch and the end of its slots.
  if (!pending || !(s_.mode1 & mode1::IRPTEN) || (delay_count_ && t_.delay_slot_interrupt_hold))
    return -1;
  const int bit = __builtin_ctz(pending);
  if (s_.imaskp) {
    if (!(s_.mode1 & mode1::NESTM)) return -1;
    if (bit >= __builtin_ctz(s_.imaskp)) return -1;
  }
  return bit;
}

void Core::take_interrupt(int bit) {
  if (hook_) {  // trace: record the entry as its own commit
    const State before = s_;
    const uint64_t start = cycle_;
    enter_interrupt(bit);
    emit_commit(before, before.pc, 0, start, bit);
    return;
  }
  enter_interrupt(bit);
}

void Core::enter_interrupt(int bit) {
  push_pc(s_.pc);
  if (irq::PUSHES_STATUS & (1u << bit)) push_status();
  s_.irptl &= ~(1u << bit);
  s_.imaskp |= 1u << bit;
  s_.pc = bit == irq::VIRPTI ? (s_.iop.reg[IopRegisters::VIRPT] & 0xFFFFFFu)
                             : irq::VECTOR_BASE + irq::VECTOR_STRIDE * uint32_t(bit);
  const bool woke = idle_;
  idle_ = false;
  if (s_.irptl & s_.imask) attention();  // another interrupt may be pending behind this one
  // Entry aborts the two instructions in fetch/decode (timing.h INTERRUPT_ENTRY_CYCLES).
  cycle_ += t_.interrupt_entry_cycles;
  by_cause_[int(Cause::InterruptEntry)] += t_.interrupt_entry_cycles;
  if (woke) {
    cycle_ += t_.idle_wakeup_extra;
    by_cause_[int(Cause::IdleWakeup)] += t_.idle_wakeup_extra;
  }
}

// ---------------------------------------------------------------------------------------------
// Stacks (sharc.md §6.2)

void Core::update_stack_flags() {
  uint32_t st = s_.stky & ~(stky::PCFL | stky::PCEM | stky::SSEM | stky::LSEM);
  if (s_.pcstkp == 0) st |= stky::PCEM;
  if (s_.pcstkp >= PC_STACK_DEPTH) st |= stky::PCFL;
  if (s_.status_sp == 0) st |= stky::SSEM;
  if (s_.loop_sp == 0) st |= stky::LSEM;
  s_.stky = st;
}

void Core::push_pc(uint32_t v) {
  if (s_.pcstkp >= PC_STACK_DEPTH) {  // overflow: the entry is lost
    latch(irq::SOVFI);
    return;
  }
  s_.pc_stack[s_.pcstkp++] = v & 0xFFFFFFu;
  update_stack_flags();
  if (s_.pcstkp == PC_STACK_DEPTH) latch(irq::SOVFI);  // PC stack full raises SOVFI
}

uint32_t Core::pop_pc() {
  if (s_.pcstkp == 0) return 0;  // underflow: PCEM stays set
  const uint32_t v = s_.pc_stack[--s_.pcstkp];
  update_stack_flags();
  return v;
}

void Core::push_status() {
  if (s_.status_sp >= STATUS_STACK_DEPTH) {
    s_.stky |= stky::SSOV;
    latch(irq::SOVFI);
    return;
  }
  s_.status_stack[s_.status_sp++] = {s_.astat, s_.mode1};
  update_stack_flags();
}

void Core::pop_status() {
  if (s_.status_sp == 0) return;
  const State::StatusEntry e = s_.status_stack[--s_.status_sp];
  if (s_.irptl & s_.imask) attention();  // MODE1 (IRPTEN, NESTM) restored
  s_.astat = e.astat;
  s_.mode1 = e.mode1;
  bank_delay_ = 0;
  if ((banks_mode1_ ^ e.mode1) & mode1::BANK_SELECTS) {
    apply_banks(e.mode1);
  } else {
    banks_mode1_ = e.mode1;  // no bank changes (the usual RTI)
  }
  update_stack_flags();
}

void Core::pop_loop() {
  if (s_.loop_sp == 0) return;
  --s_.loop_sp;
  update_stack_flags();
  refresh_loop_cache();
}

void Core::refresh_loop_cache() {
  if (s_.loop_sp == 0) {
    loop_test_pc_ = loop_end_pc_ = 0xFFFFFFFFu;
    return;
  }
  const LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
  loop_end_pc_ = e.end;
  // The termination test happens at e-2; shorter loops test at their last instruction.
  loop_test_pc_ = e.length >= 3 ? e.end - 2 : e.end;
}

void Core::start_loop(uint32_t end, unsigned term, uint32_t count, bool counter) {
  const uint32_t pc = s_.pc;
  if (counter && count == 0)
    fail("LCNTR = 0 at DO (the count is undefined on the 2106x, see docs/sharc-timing.md)", count);
  check_loop_layout(pc, end);
  // A DO at its enclosing loop's e-2 (its one-instruction loop at e-1): the enclosing loop's
  // test is made now, before the push; a finished loop then pops at its last instruction.
  if (pc == loop_test_pc_) loop_test(s_.loop_sp - 1, loop_cond_, true);
  push_pc(pc + 1);  // top of loop
  if (s_.loop_sp >= LOOP_STACK_DEPTH) {
    s_.stky |= stky::LSOV;
    latch(irq::SOVFI);
    return;
  }
  LoopEntry e;
  e.end = end & 0xFFFFFFu;
  e.term = uint8_t(term);
  e.start = pc + 1;
  e.length = end - pc;
  e.type = counter ? uint8_t(e.length == 1 ? 1 : e.length == 2 ? 2 : 3) : 0;
  e.count = count;
  s_.lcntr_stack[s_.loop_sp] = counter ? count : s_.curlcntr();
  s_.loop_stack[s_.loop_sp++] = e;
  update_stack_flags();
  refresh_loop_cache();
  charge(Cause::DoSetup, t_.do_setup_extra);
}

// A loop layout the manual forbids stops the core at the DO (sharc.md §6.4; the rules and their
// sources are in docs/sharc-timing.md §2, loops): nested loops that end on the same instruction
// or an inner loop ending after its outer loop, and a JUMP, RTS, RTI or delayed branch among the
// last three instructions of the body (a non-delayed CALL or JUMP (LA) may sit there).
void Core::check_loop_layout(uint32_t pc, uint32_t end) {
  if (end <= pc || end > 0xFFFFFFu)
    fail("DO loop end " + hex(end, 6) + " is not after the DO instruction", end);
  if (s_.loop_sp) {
    const LoopEntry& outer = s_.loop_stack[s_.loop_sp - 1];
    if (pc >= outer.start && pc <= outer.end) {
      if (end == outer.end)
        fail("nested loops end on the same instruction " + hex(end, 6) +
                 " (not allowed on the 2106x, docs/sharc-timing.md §2)",
             end);
      if (end > outer.end)
        fail("nested loop ends at " + hex(end, 6) + ", after the end " + hex(outer.end, 6) +
                 " of the loop it starts in",
             end);
    }
  }
  for (uint32_t a = end - 2 > pc ? end - 2 : pc + 1; a <= end; ++a) {
    const Decoded* d = decoded_at(a);
    if (!d) continue;
    switch (d->form) {
      case Form::Type8Jump:
      case Form::Type8JumpRel:
      case Form::Type9Indirect:
      case Form::Type9Rel6:
      case Form::Type10Indirect:
      case Form::Type10Rel6:
      case Form::Type11Return:
        if ((d->call && !d->db) || (d->la && !d->db)) break;  // CALL; JUMP (LA) leaves
        fail(std::string(d->form == Form::Type11Return ? (d->rti ? "RTI" : "RTS")
                         : d->call                     ? "delayed CALL"
                                                       : "JUMP") +
                 " at " + hex(a, 6) +
                 " is among the last three instructions of the loop ending at " + hex(end, 6) +
                 " (not allowed on the 2106x, docs/sharc-timing.md §2)",
             end);
      default:
        break;
    }
  }
}

// The decoded instruction at an internal address, or nullptr (external or not an instruction).
const Decoded* Core::decoded_at(uint32_t address) {
  int blk;
  uint32_t idx;
  if (!internal_block(address, blk, idx) || idx >= addr::BLOCK_INSTRUCTIONS) return nullptr;
  const uint32_t index = uint32_t(blk) * addr::BLOCK_INSTRUCTIONS + idx;
  Slot& slot = slots_[index];
  if (!slot.filled) fill(slot, index);
  return slot.ok ? &slot.d : nullptr;
}

void Core::stack_ops(unsigned bits) {
  if (bits & 0x40) {  // PUSH LOOP: new empty loop entry, counter = LCNTR
    if (s_.loop_sp >= LOOP_STACK_DEPTH) {
      s_.stky |= stky::LSOV;
      latch(irq::SOVFI);
    } else {
      s_.lcntr_stack[s_.loop_sp] = s_.lcntr;
      s_.loop_stack[s_.loop_sp++] = LoopEntry{};
    }
  }
  if (bits & 0x20) {  // POP LOOP (loop address and counter stacks only)
    if (s_.loop_sp) --s_.loop_sp;
  }
  if (bits & 0x10) push_status();
  if (bits & 0x08) pop_status();
  if (bits & 0x04) push_pc(0);
  if (bits & 0x02) pop_pc();
  if (bits & 0x01) cache_valid_ = {};  // FLUSH CACHE
  update_stack_flags();
  refresh_loop_cache();
}

// ---------------------------------------------------------------------------------------------
// Sequencer: branches

void Core::pc_stack_underflow(bool rti) {
  fail(std::string("PC stack underflow: ") + (rti ? "RTI" : "RTS") + " with an empty PC stack", 0);
}

void Core::do_return(bool rti, bool delayed, bool lr) {
  if (__builtin_expect(s_.pcstkp == 0, 0)) pc_stack_underflow(rti);
  const uint32_t target = pop_pc();
  // A return into the last instructions of the top loop after its test: with (LR) the decision
  // stands; without, the sequencer tests again when it fetches the last instruction (and a
  // counter loop loses a pass). RTI always resumes the interrupted pass. The unsigned test is
  // "target in (e-2, e]" of the top loop (empty when there is none: test = end).
  if (!rti && !lr && target - loop_test_pc_ - 1 < loop_end_pc_ - loop_test_pc_)
    s_.loop_stack[s_.loop_sp - 1].test = LoopTest::Pending;
  if (rti && s_.imaskp) end_interrupt();
  if (delayed) {
    delay_target_ = target;
    delay_count_ = int(t_.delay_slots) + 1;
  } else {
    next_pc_ = target;
    charge_branch_abort();
  }
}

// RTI: the interrupt in service (lowest IMASKP bit) ends.
void Core::end_interrupt() {
  const int bit = __builtin_ctz(s_.imaskp);
  s_.imaskp &= ~(1u << bit);
  if (irq::PUSHES_STATUS & (1u << bit)) pop_status();
  // A level-sensitive IRQ pin that is still asserted latches again.
  static constexpr int pin_of_bit[9] = {-1, -1, -1, -1, -1, -1, 2, 1, 0};
  if (bit >= irq::IRQ2I && bit <= irq::IRQ0I) {
    const int pin = pin_of_bit[bit];
    if (pin_level_[pin] && !((s_.mode2 >> pin) & 1)) raise_irq(pin);
  }
  hold_interrupts();
}

// ---------------------------------------------------------------------------------------------
// Timing rules (timing.h)

void Core::charge_external(uint32_t address, Bus bus, ExternalAccess& a) {
  a.bus = bus;
  const int region = timing::external_bank(address, s_.iop.reg[IopRegisters::SYSCON]);
  uint32_t mode, states;
  timing::wait_fields(s_.iop.reg[IopRegisters::WAIT], region, mode, states);
  const uint32_t device = port_.access(a);
  charge(Cause::ExternalWait,
         timing::external_cycles(mode, states, device, t_.external_base_cycles) - 1);
  if (stop_after_external_) {  // let run() return after this instruction
    external_stop_ = true;
    attention();
  }
}

// ---------------------------------------------------------------------------------------------
// Decode and execute

void Core::fail(const std::string& why, uint64_t word) {
  halted_ = true;
  (void)word;
  throw Error(s_.pc, word_at(s_.pc), why);
}

const Core::Slot& Core::slot_for(uint32_t pc) const {
  int blk;
  uint32_t idx;
  if (internal_block(pc, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS)
    return slots_[uint32_t(blk) * addr::BLOCK_INSTRUCTIONS + idx];
  return external_slot_;
}

uint64_t Core::word_at(uint32_t pc) const {
  int blk;
  uint32_t idx;
  if (internal_block(pc, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS) return mem_.read48(blk, idx);
  if (pc >= addr::EXTERNAL_BEGIN) return external_slot_.word;
  return 0;
}

const Core::Slot& Core::decoded_slow(uint32_t pc) {
  // Block 0 instructions live at 0x20000.., block 1 at 0x28000.. (aliases 0x30000, 0x38000).
  uint32_t index = pc - addr::INTERNAL_BEGIN;
  if (index >= addr::BLOCK_INSTRUCTIONS) {
    int blk;
    uint32_t idx;
    index = (internal_block(pc, blk, idx) && blk == 1 && idx < addr::BLOCK_INSTRUCTIONS)
                ? addr::BLOCK_INSTRUCTIONS + idx
                : kSlots;
  }
  if (index < kSlots) {
    Slot& slot = slots_[index];
    if (!slot.filled) fill(slot, index);
    if (!slot.ok) {
      fail(slot.d.valid ? "unsupported compute operation" : "illegal instruction: " + slot.d.reason,
           slot.word);
    }
    return slot;
  }
  if (pc > 0xFFFFFFu) fail("PC " + hex(pc, 7) + " is past the 24-bit program address space", 0);
  if (pc >= addr::EXTERNAL_BEGIN) {  // external code: fetched over the port each time
    ExternalAccess a{pc, 0, false, Bus::Fetch, cycle_};
    charge_external(pc, Bus::Fetch, a);
    external_slot_.word = a.data & kWordMask;
    external_slot_.d = decode(external_slot_.word);
    external_slot_.cc = compile_compute(external_slot_.d.compute);
    if (!external_slot_.d.valid || !compute_valid(external_slot_.d.compute))
      fail("illegal instruction: " + external_slot_.d.reason, external_slot_.word);
    return external_slot_;
  }
  fail("instruction fetch from an address without program memory", 0);
}

void Core::fill(Slot& slot, uint32_t index) {
  const int blk = index >= addr::BLOCK_INSTRUCTIONS ? 1 : 0;
  slot.word = mem_.read48(blk, index - uint32_t(blk) * addr::BLOCK_INSTRUCTIONS);
  slot.d = decode(slot.word);
  slot.ok = slot.d.valid && compute_valid(slot.d.compute);
  slot.cc = compile_compute(slot.d.compute);
  slot.filled = true;
  slot.ready = slot.ok;
  decoded_groups_[blk] |= 1u << ((index - uint32_t(blk) * addr::BLOCK_INSTRUCTIONS) >> 12);
}

// ---------------------------------------------------------------------------------------------
// Trace: the registers an instruction wrote, found by comparing the state before and after.

// Destination registers of a compute field (via the shared table's compute decoder).
void Core::compute_destinations(uint32_t field, std::vector<uint16_t>& out) {
  if (field == 0) return;
  const Compute c = decode_compute(field);
  auto mr = [&](bool b) {
    const uint16_t base = b ? pseudo::MR0B : pseudo::MR0F;
    for (uint16_t k = 0; k < 3; ++k) out.push_back(uint16_t(base + k));
  };
  switch (c.kind) {
    case ComputeKind::Alu:
      if (c.opcode != 0x0A && c.opcode != 0x8A) out.push_back(c.rn);
      break;
    case ComputeKind::AluDual:
      out.push_back(c.ra);
      out.push_back(c.rs);
      break;
    case ComputeKind::Mul: {
      const unsigned op = c.opcode;
      const bool to_mr = (op >> 6) != 0 ? ((op >> 2) & 1)
                                        : (op == 0x14 || op == 0x16 || ((op & 0x04) && op != 0x30));
      if (to_mr) {
        mr((op >> 1) & 1);
      } else {
        out.push_back(c.rn);
      }
      break;
    }
    case ComputeKind::Shift:
      if (c.opcode != 0xCC) out.push_back(c.rn);
      break;
    case ComputeKind::Multi: {
      const unsigned g = c.opcode & ~3u;
      if (g == 0x08 || g == 0x10) {
        mr(false);
      } else {
        out.push_back(c.rm);
      }
      out.push_back(c.ra);
      break;
    }
    case ComputeKind::MultiDual:
      out.push_back(c.rm);
      out.push_back(c.ra);
      out.push_back(c.rs);
      break;
    case ComputeKind::MrTransfer:
      if (c.mr_to_reg) {
        out.push_back(c.rk);
      } else {
        out.push_back(uint16_t(pseudo::MR0F + c.mreg));
      }
      break;
    default:
      break;
  }
}

uint64_t Core::current_value(uint16_t code) {
  switch (code) {
    case pseudo::MR0F:
      return s_.mrf.mr0;
    case pseudo::MR1F:
      return s_.mrf.mr1;
    case pseudo::MR2F:
      return s_.mrf.mr2;
    case pseudo::MR0B:
      return s_.mrb.mr0;
    case pseudo::MR1B:
      return s_.mrb.mr1;
    case pseudo::MR2B:
      return s_.mrb.mr2;
    default:
      break;
  }
  if (code < 0x10) return s_.r[code];
  if (code == UREG_PX) return s_.px;
  if (code == 0xDF) return tcount();
  return read_ureg32(uint8_t(code));
}

void Core::emit_commit(const State& b, uint32_t pc, uint64_t word, uint64_t start, int irq) {
  Commit c;
  c.cycle = start;
  c.cycles = uint32_t(cycle_ - start);
  c.pc = pc;
  c.word = word;
  c.interrupt = irq;
  c.compute_ran = irq < 0 && compute_ran_;
  auto reg = [&](uint16_t code, uint64_t before, uint64_t after) {
    if (before != after) c.regs.push_back({code, after});
  };
  for (int k = 0; k < 16; ++k) reg(uint16_t(k), b.r[k], s_.r[k]);
  for (int k = 0; k < 16; ++k) {
    reg(uint16_t(0x10 + k), b.dag.i[k], s_.dag.i[k]);
    reg(uint16_t(0x20 + k), b.dag.m[k], s_.dag.m[k]);
    reg(uint16_t(0x30 + k), b.dag.l[k], s_.dag.l[k]);
    reg(uint16_t(0x40 + k), b.dag.b[k], s_.dag.b[k]);
  }
  reg(0x64, b.pcstkp ? b.pc_stack[b.pcstkp - 1] : 0xFFFFFFFFu,
      s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : 0xFFFFFFFFu);
  reg(0x65, uint64_t(b.pcstkp), uint64_t(s_.pcstkp));
  reg(0x67, b.curlcntr(), s_.curlcntr());
  reg(0x68, b.lcntr, s_.lcntr);
  reg(0x70, b.ustat1, s_.ustat1);
  reg(0x71, b.ustat2, s_.ustat2);
  reg(0x79, b.irptl, s_.irptl);
  reg(0x7A, b.mode2, s_.mode2);
  reg(0x7B, b.mode1, s_.mode1);
  reg(0x7C, b.astat, s_.astat);
  reg(0x7D, b.imask, s_.imask);
  reg(0x7E, b.stky, s_.stky);
  reg(0x7F, b.imaskp, s_.imaskp);
  reg(0xDB, b.px, s_.px);
  reg(0xDE, b.timer.tperiod, s_.timer.tperiod);
  reg(pseudo::MR0F, b.mrf.mr0, s_.mrf.mr0);
  reg(pseudo::MR1F, b.mrf.mr1, s_.mrf.mr1);
  reg(pseudo::MR2F, b.mrf.mr2, s_.mrf.mr2);
  reg(pseudo::MR0B, b.mrb.mr0, s_.mrb.mr0);
  reg(pseudo::MR1B, b.mrb.mr1, s_.mrb.mr1);
  reg(pseudo::MR2B, b.mrb.mr2, s_.mrb.mr2);
  // Declared destinations whose value did not change are written too (as Spike logs them).
  for (uint16_t code : declared_) {
    bool listed = false;
    for (const RegWrite& w : c.regs) listed = listed || w.code == code;
    if (!listed) c.regs.push_back({code, current_value(code)});
  }
  declared_.clear();
  c.mem = mem_log_;
  mem_log_.clear();
  hook_->commit(c);
}

}  // namespace bdda::sharc::iss
