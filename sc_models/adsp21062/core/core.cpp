// The ADSP-21062 core: decode cache, instruction execution, sequencer (branches, loops, stacks),
// interrupts and the timer. Cycle rules come from timing.h; each is charged in one function
// below named after it (charge_*, take_interrupt, short-loop exit in loop_end_checks, timer in
// write_mode2/write_tcount/process_events).
#include "adsp21062/core/core.h"

#include <cstdio>

#include "adsp21062/core/compute.h"
#include "adsp21062/core/timing.h"

namespace bdda::sharc::iss {
namespace {

std::string hex(uint64_t v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return buf;
}

uint32_t bit_reverse(uint32_t v, int bits) {
  uint32_t r = 0;
  for (int k = 0; k < bits; ++k) r |= ((v >> k) & 1u) << (bits - 1 - k);
  return r;
}

constexpr uint8_t UREG_PX = 0xDB;

}  // namespace

Error::Error(uint32_t pc, uint64_t word, const std::string& what)
    : std::runtime_error("SHARC core stopped at PC " + hex(pc, 5) + " (word " + hex(word, 12) +
                         "): " + what),
      pc_(pc),
      word_(word) {}

Core::Core(ExternalPort& port) : port_(port), slots_(kSlots) {
  reset();
}

void Core::reset() {
  s_ = State{};
  s_.iop.reg[IopRegisters::SYSCON] = IopRegisters::SYSCON_RESET;
  s_.iop.reg[IopRegisters::WAIT] = IopRegisters::WAIT_RESET;
  s_.iop.reg[IopRegisters::VIRPT] = irq::VECTOR_BASE + irq::VECTOR_STRIDE * irq::VIRPTI;
  idle_ = halted_ = false;
  delay_count_ = 0;
  irq_hold_ = bank_delay_ = 0;
  banks_mode1_ = pending_banks_ = 0;
  timer_on_ = false;
  timer_prev_zero_ = UINT64_MAX;
  pin_latch_at_ = {};
  pin_level_ = {};
  dag_loaded_ = dag_loaded_prev_ = 0;
  cache_valid_ = {};
  cache_lru_ = {};
  refresh_loop_cache();
  update_stack_flags();
  recompute_next_event();
}

// ---------------------------------------------------------------------------------------------
// Memory

void Core::invalidate_overlapping(int block, uint32_t index32) {
  uint32_t w[2];
  const int n = mem_.overlapping48(index32, w);
  for (int k = 0; k < n; ++k) slots_[block * addr::BLOCK_INSTRUCTIONS + w[k]].filled = false;
}

void Core::write_pm48(uint32_t address, uint64_t word) {
  int blk;
  uint32_t idx;
  if (internal_block(address, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS) {
    mem_.write48(blk, idx, word & kWordMask);
    slots_[blk * addr::BLOCK_INSTRUCTIONS + idx].filled = false;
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

// A data read as the executing instruction does it. Returns the value in register layout
// (32-bit data in bits 39..8; 40-bit data when the block is in extended-word mode).
uint64_t Core::mem_read(uint32_t address, bool pm, bool wide48, uint8_t code) {
  int blk;
  uint32_t idx;
  (pm ? pm_access_ : dm_access_) = true;
  if (internal_block(address, blk, idx)) {
    (pm ? pm_block_ : dm_block_) = blk;
    const bool imdw = (s_.iop.reg[IopRegisters::SYSCON] >> (8 + blk)) & 1;
    if (wide48 || (imdw && code < 0x10)) {
      if (idx >= addr::BLOCK_INSTRUCTIONS) fail("48-bit access beyond the block", address);
      const uint64_t w = mem_.read48(blk, idx);
      return wide48 ? w : (w >> 8);
    }
    return uint64_t(mem_.read32(blk, idx)) << 8;
  }
  (pm ? pm_block_ : dm_block_) = -1;
  if (short_block(address, blk, idx)) {
    const uint16_t h = mem_.read16(blk, idx);
    const uint32_t v = (s_.mode1 & mode1::SSE) ? uint32_t(int32_t(int16_t(h))) : h;
    return uint64_t(v) << 8;
  }
  if (address < addr::IOP_END) {
    extra_ += timing::IOP_ACCESS_EXTRA;
    return uint64_t(s_.iop.reg[address]) << 8;
  }
  if (address >= 0x80000) {
    ExternalAccess a{address, 0, false, pm ? Bus::Pm : Bus::Dm, cycle_ + extra_};
    charge_external(address, a.bus, a);
    return wide48 ? (a.data & kWordMask) : (uint64_t(uint32_t(a.data)) << 8);
  }
  fail("data read from unmapped address " + hex(address, 8), address);
}

void Core::mem_write(uint32_t address, bool pm, uint64_t v, uint8_t code) {
  int blk;
  uint32_t idx;
  const bool wide48 = pm && code == UREG_PX;
  (pm ? pm_access_ : dm_access_) = true;
  if (hook_) mem_log_.push_back({address, wide48 ? v : uint64_t(uint32_t(v >> 8)), wide48});
  if (internal_block(address, blk, idx)) {
    (pm ? pm_block_ : dm_block_) = blk;
    const bool imdw = (s_.iop.reg[IopRegisters::SYSCON] >> (8 + blk)) & 1;
    if (wide48 || (imdw && code < 0x10)) {
      if (idx >= addr::BLOCK_INSTRUCTIONS) fail("48-bit access beyond the block", address);
      mem_.write48(blk, idx, wide48 ? v : (v << 8));
      slots_[blk * addr::BLOCK_INSTRUCTIONS + idx].filled = false;
    } else {
      mem_.write32(blk, idx, uint32_t(v >> 8));
      invalidate_overlapping(blk, idx);
    }
    return;
  }
  (pm ? pm_block_ : dm_block_) = -1;
  if (short_block(address, blk, idx)) {
    mem_.write16(blk, idx, uint16_t(v >> 8));
    invalidate_overlapping(blk, idx >> 1);
    return;
  }
  if (address < addr::IOP_END) {
    extra_ += timing::IOP_ACCESS_EXTRA;
    const uint32_t value = uint32_t(v >> 8);
    if (address == IopRegisters::SYSTAT) return;  // read-only
    s_.iop.reg[address] = value;
    if (address == IopRegisters::VIRPT) latch(irq::VIRPTI);  // writing VIRPT interrupts [U-7.7.2]
    return;
  }
  if (address >= 0x80000) {
    ExternalAccess a{address, wide48 ? v : uint32_t(v >> 8), true, pm ? Bus::Pm : Bus::Dm,
                     cycle_ + extra_};
    charge_external(address, a.bus, a);
    return;
  }
  fail("data write to unmapped address " + hex(address, 8), address);
}

// ---------------------------------------------------------------------------------------------
// DAGs (sharc.md §5)

int32_t Core::m_value(int mreg) const {
  return int32_t(s_.dag.m[mreg]);
}

uint32_t Core::post_modify(int ireg, int32_t modify) {
  Dags& g = s_.dag;
  int64_t n = int64_t(g.i[ireg]) + modify;
  const uint32_t len = g.l[ireg];
  if (len != 0) {  // circular buffer B .. B+L-1 (wrap when I >= B+L or I < B)
    const int64_t base = g.b[ireg];
    bool wrapped = false;
    if (modify >= 0 && n >= base + len) {
      n -= len;
      wrapped = true;
    } else if (modify < 0 && n < base) {
      n += len;
      wrapped = true;
    }
    if (wrapped && ireg == 7) {
      s_.stky |= stky::CB7S;
      latch(irq::CB7I);
    }
    if (wrapped && ireg == 15) {
      s_.stky |= stky::CB15S;
      latch(irq::CB15I);
    }
  }
  g.i[ireg] = ireg >= 8 ? uint32_t(n) & 0xFFFFFFu : uint32_t(n);
  return g.i[ireg];
}

void Core::note_dag_use(int ireg, int mreg) {
  uint64_t mask = (1ull << ireg) | (1ull << (32 + ireg)) | (1ull << (48 + ireg));
  if (mreg >= 0) mask |= 1ull << (16 + mreg);
  if (dag_loaded_prev_ & mask) charge_dag_stall();
}

void Core::note_dag_load(uint8_t code) {
  if (code >= 0x10 && code < 0x50) {
    dag_loaded_ |= 1ull << (code - 0x10);
    if (code >= 0x40) dag_loaded_ |= 1ull << (code - 0x40);  // B write loads I too
  }
}

// Address of a DAG access. `pre`: I + modify, no update; else I, then I += modify (circular).
uint32_t Core::dag_address(int ireg, int32_t modify, bool pre, bool update) {
  uint32_t a = pre ? s_.dag.i[ireg] + uint32_t(modify) : s_.dag.i[ireg];
  if (!pre && update) post_modify(ireg, modify);
  if (ireg == 0 && (s_.mode1 & mode1::BR0)) a = bit_reverse(a, 32);
  if (ireg == 8 && (s_.mode1 & mode1::BR8)) a = bit_reverse(a & 0xFFFFFFu, 24);
  return ireg >= 8 ? a & 0xFFFFFFu : a;
}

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
      irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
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
      s_.imask = v | (1u << irq::RSTI);
      irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
      return;
    case 0xE:
      s_.stky = v;
      update_stack_flags();
      return;
    case 0xF:
      s_.imaskp = v;
      irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
      return;
    default:
      fail("unsupported system register " + hex(sreg, 1), sreg);
  }
}

void Core::write_mode1(uint32_t v) {
  s_.mode1 = v;
  pending_banks_ = v;
  bank_delay_ = int(timing::SYSREG_EFFECT_LATENCY) + 1;  // counted down after this instruction
  irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
}

void Core::apply_banks(uint32_t m) {
  const uint32_t diff = (banks_mode1_ ^ m) & mode1::BANK_SELECTS;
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
    timer_zero_ = cycle_ + timing::TIMER_START_LATENCY + v - 1;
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
    timer_zero_ = cycle_ + timing::TIMER_START_LATENCY + s_.timer.tcount - 1;
    timer_prev_zero_ = UINT64_MAX;
  }
  irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
  recompute_next_event();
}

// ---------------------------------------------------------------------------------------------
// Interrupts (sharc.md §7.2-7.3)

void Core::latch(int bit) {
  // While an interrupt is in service its IRPTL bit is held clear [H26-LATCH].
  if (s_.imaskp & (1u << bit)) return;
  s_.irptl |= 1u << bit;
}

void Core::raise_irq(int pin) {
  if (pin < 0 || pin > 2) return;
  pin_latch_at_[pin] = cycle_ + timing::IRQ_PIN_SYNC_CYCLES;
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
  for (uint64_t at : pin_latch_at_)
    if (at && at < next) next = at;
  next_event_ = next;
}

void Core::process_events() {
  if (timer_on_ && cycle_ > timer_zero_) {
    latch(irq::TMZHI);
    latch(irq::TMZLI);
    const uint64_t period = uint64_t(s_.timer.tperiod) + timing::TIMER_RELOAD_CYCLES;
    const uint64_t k = (cycle_ - 1 - timer_zero_) / period;  // whole periods skipped (IDLE)
    timer_prev_zero_ = timer_zero_ + k * period;
    timer_zero_ = timer_prev_zero_ + period;
  }
  static constexpr int pin_bit[3] = {irq::IRQ0I, irq::IRQ1I, irq::IRQ2I};
  for (int p = 0; p < 3; ++p) {
    if (pin_latch_at_[p] && cycle_ >= pin_latch_at_[p]) {
      latch(pin_bit[p]);
      pin_latch_at_[p] = 0;
    }
  }
  recompute_next_event();
}

int Core::acceptable_interrupt() const {
  const uint32_t pending = s_.irptl & s_.imask;
  if (!pending || !(s_.mode1 & mode1::IRPTEN) || delay_count_) return -1;
  const int bit = __builtin_ctz(pending);
  if (s_.imaskp) {
    if (!(s_.mode1 & mode1::NESTM)) return -1;
    if (bit >= __builtin_ctz(s_.imaskp)) return -1;
  }
  return bit;
}

void Core::take_interrupt(int bit) {
  const uint64_t start = cycle_;
  State before;
  if (hook_) before = s_;
  push_pc(s_.pc);
  if (irq::PUSHES_STATUS & (1u << bit)) push_status();
  s_.irptl &= ~(1u << bit);
  s_.imaskp |= 1u << bit;
  s_.pc = bit == irq::VIRPTI ? (s_.iop.reg[IopRegisters::VIRPT] & 0xFFFFFFu)
                             : irq::VECTOR_BASE + irq::VECTOR_STRIDE * uint32_t(bit);
  const bool woke = idle_;
  idle_ = false;
  // Entry aborts the two instructions in fetch/decode (timing.h INTERRUPT_ENTRY_CYCLES).
  cycle_ += timing::INTERRUPT_ENTRY_CYCLES + (woke ? timing::IDLE_WAKEUP_EXTRA : 0);
  if (hook_) emit_commit(before, before.pc, 0, start, bit);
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
  s_.astat = e.astat;
  s_.mode1 = e.mode1;
  bank_delay_ = 0;
  apply_banks(e.mode1);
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
  push_pc(pc + 1);  // top of loop
  if (s_.loop_sp >= LOOP_STACK_DEPTH) {
    s_.stky |= stky::LSOV;
    latch(irq::SOVFI);
    return;
  }
  LoopEntry e;
  e.end = end & 0xFFFFFFu;
  e.term = uint8_t(term);
  e.length = end - pc;
  e.type = counter ? uint8_t(e.length == 1 ? 1 : e.length == 2 ? 2 : 3) : 0;
  e.count = count;
  s_.lcntr_stack[s_.loop_sp] = counter ? count : s_.curlcntr();
  s_.loop_stack[s_.loop_sp++] = e;
  update_stack_flags();
  refresh_loop_cache();
  extra_ += timing::DO_SETUP_EXTRA;
}

// After the instruction at `pc` completed with sequential flow.
void Core::loop_end_checks(uint32_t pc) {
  if (pc == loop_test_pc_) {
    LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    bool done;
    if (e.type != 0) {
      uint32_t& c = s_.lcntr_stack[s_.loop_sp - 1];
      done = c == 1;
      if (!done) --c;
    } else {
      done = e.term != 31 && loop_cond_;
    }
    if (done) {
      // Short counter loops: the sequencer fills up to three fetch slots (timing.h).
      if (e.type != 0) extra_ += timing::short_loop_extra(e.length, e.count);
      pop_pc();
      pop_loop();
    } else {
      e.back = true;
    }
  }
  if (pc == loop_end_pc_ && s_.loop_sp) {
    LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    if (e.back) {
      e.back = false;
      next_pc_ = s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : pc + 1;
    }
  }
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

void Core::branch(uint32_t target, bool delayed, bool is_call, uint32_t pc) {
  // CALL pushes n+1, CALL (DB) n+3 (sharc.md §6.3, [U-3-11]).
  if (is_call) push_pc(delayed ? pc + 3 : pc + 1);
  if (delayed) {
    delay_target_ = target & 0xFFFFFFu;
    delay_count_ = int(timing::DELAY_SLOTS) + 1;
  } else {
    next_pc_ = target & 0xFFFFFFu;
    charge_branch_abort();
  }
}

void Core::do_return(bool rti, bool delayed) {
  const uint32_t target = pop_pc();
  if (rti && s_.imaskp) {
    const int bit = __builtin_ctz(s_.imaskp);
    s_.imaskp &= ~(1u << bit);
    if (irq::PUSHES_STATUS & (1u << bit)) pop_status();
    // A level-sensitive IRQ pin that is still asserted latches again.
    static constexpr int pin_of_bit[9] = {-1, -1, -1, -1, -1, -1, 2, 1, 0};
    if (bit >= irq::IRQ2I && bit <= irq::IRQ0I) {
      const int pin = pin_of_bit[bit];
      if (pin_level_[pin] && !((s_.mode2 >> pin) & 1)) raise_irq(pin);
    }
    irq_hold_ = timing::SYSREG_EFFECT_LATENCY;
  }
  if (delayed) {
    delay_target_ = target;
    delay_count_ = int(timing::DELAY_SLOTS) + 1;
  } else {
    next_pc_ = target;
    charge_branch_abort();
  }
}

// ---------------------------------------------------------------------------------------------
// Timing rules (timing.h)

void Core::charge_branch_abort() {
  extra_ += timing::BRANCH_ABORT_CYCLES;
}

void Core::charge_dag_stall() {
  if (dag_stalled_) return;
  dag_stalled_ = true;
  extra_ += timing::DAG_LOAD_USE_STALL;
}

// The instruction fetched while `pc` executes: two slots ahead in program order.
uint32_t Core::fetch_address_during(uint32_t pc) const {
  if (delay_count_ == 2) return delay_target_;
  if (delay_count_ == 1) return delay_target_ + 1;
  if (s_.loop_sp) {
    const LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    const uint32_t top = s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : 0;
    if (e.back && e.length >= 3 && pc == e.end - 1) return top;
    if (e.back && e.length >= 3 && pc == e.end) return top + 1;
  }
  return pc + 2;
}

bool Core::cache_lookup_fill(uint32_t fa) {
  if (s_.mode2 & mode2::CADIS) return false;
  const unsigned set = fa & (timing::CACHE_SETS - 1);
  for (int w = 0; w < timing::CACHE_WAYS; ++w) {
    if (cache_valid_[set][w] && cache_tag_[set][w] == fa) {
      cache_lru_[set] = uint8_t(1 - w);  // the other way is now least recently used
      return true;
    }
  }
  if (!(s_.mode2 & mode2::CAFRZ)) {
    const int w = cache_lru_[set];
    cache_tag_[set][w] = fa;
    cache_valid_[set][w] = true;
    cache_lru_[set] = uint8_t(1 - w);
  }
  return false;
}

void Core::charge_memory_conflicts(uint32_t pc) {
  const uint32_t fa = fetch_address_during(pc);
  int fetch_block = -1;
  uint32_t idx;
  internal_block(fa, fetch_block, idx);
  bool fetch_conflict = false;
  if (pm_access_) fetch_conflict = true;  // PM data and the fetch share the PM bus
  if (dm_access_ && dm_block_ >= 0) {
    if (pm_access_ && pm_block_ == dm_block_) extra_ += timing::BLOCK_CONFLICT_CYCLES;
    if (!pm_access_ && fetch_block == dm_block_) fetch_conflict = true;
  }
  if (fetch_conflict && !cache_lookup_fill(fa)) extra_ += timing::CACHE_MISS_CYCLES;
}

void Core::charge_external(uint32_t address, Bus bus, ExternalAccess& a) {
  a.bus = bus;
  const int region = timing::external_bank(address, s_.iop.reg[IopRegisters::SYSCON]);
  uint32_t mode, states;
  timing::wait_fields(s_.iop.reg[IopRegisters::WAIT], region, mode, states);
  const uint32_t device = port_.access(a);
  extra_ += timing::external_cycles(mode, states, device) - 1;
}

// ---------------------------------------------------------------------------------------------
// Decode and execute

void Core::fail(const std::string& why, uint64_t word) {
  halted_ = true;
  (void)word;
  throw Error(s_.pc, current_word_, why);
}

const Decoded& Core::decoded(uint32_t pc, uint64_t& word) {
  int blk;
  uint32_t idx;
  if (internal_block(pc, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS) {
    Slot& slot = slots_[blk * addr::BLOCK_INSTRUCTIONS + idx];
    if (!slot.filled) {
      slot.word = mem_.read48(blk, idx);
      slot.d = decode(slot.word);
      slot.ok = slot.d.valid && compute_valid(slot.d.compute);
      slot.filled = true;
    }
    word = slot.word;
    current_word_ = word;
    if (!slot.ok) {
      fail(slot.d.valid ? "unsupported compute operation" : "illegal instruction: " + slot.d.reason,
           word);
    }
    return slot.d;
  }
  if (pc >= addr::EXTERNAL_BEGIN) {  // external code: fetched over the port each time
    ExternalAccess a{pc, 0, false, Bus::Fetch, cycle_};
    charge_external(pc, Bus::Fetch, a);
    word = a.data & kWordMask;
    current_word_ = word;
    external_decoded_ = decode(word);
    if (!external_decoded_.valid || !compute_valid(external_decoded_.compute))
      fail("illegal instruction: " + external_decoded_.reason, word);
    return external_decoded_;
  }
  current_word_ = 0;
  fail("instruction fetch from an address without program memory", 0);
}

bool Core::condition(unsigned code) const {
  const uint32_t a = s_.astat;
  bool t;
  switch (code & 0xF) {
    case 0:
      t = a & astat::AZ;
      break;
    case 1:
      t = !(a & astat::AZ) && (a & astat::AN);
      break;
    case 2:
      t = (a & astat::AZ) || (a & astat::AN);
      break;
    case 3:
      t = a & astat::AC;
      break;
    case 4:
      t = a & astat::AV;
      break;
    case 5:
      t = a & astat::MV;
      break;
    case 6:
      t = a & astat::MN;
      break;
    case 7:
      t = a & astat::SV;
      break;
    case 8:
      t = a & astat::SZ;
      break;
    case 9:
    case 10:
    case 11:
    case 12:
      t = (a >> (19 + (code & 0xF) - 9)) & 1;
      break;
    case 13:
      t = a & astat::BTF;
      break;
    case 14:
      t = false;
      break;  // BM: single-processor system, never bus master
    default:  // 15 = NOT LCE, 31 = TRUE
      return code == 31 ? true : s_.curlcntr() != 1;
  }
  return code >= 16 ? !t : t;
}

void Core::step() {
  const uint32_t pc = s_.pc;
  uint64_t word;
  const Decoded& d = decoded(pc, word);
  next_pc_ = pc + 1;
  extra_ = 0;
  dm_access_ = pm_access_ = false;
  dag_loaded_prev_ = dag_loaded_;
  dag_loaded_ = 0;
  dag_stalled_ = false;
  if (pc == loop_test_pc_) {
    const LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    loop_cond_ = e.type == 0 && condition(e.term);  // flags as seen by e-2
  }
  execute_form(d);
  if (dm_access_ || pm_access_) charge_memory_conflicts(pc);
  if (delay_count_) {
    if (--delay_count_ == 0) next_pc_ = delay_target_;
  } else if (next_pc_ == pc + 1) {
    loop_end_checks(pc);
  }
  if (bank_delay_ && --bank_delay_ == 0) apply_banks(pending_banks_);
  s_.pc = next_pc_;
  cycle_ += timing::BASE_CYCLES + extra_;
  ++instret_;
}

uint64_t Core::run(uint64_t max_cycles) {
  const uint64_t start = cycle_;
  const uint64_t limit = max_cycles > UINT64_MAX - start ? UINT64_MAX : start + max_cycles;
  if (halted_) return 0;
  end_run_ = false;
  while (cycle_ < limit && !end_run_) {
    if (cycle_ >= next_event_) process_events();
    int irq = -1;
    if (irq_hold_) {
      --irq_hold_;
    } else if (s_.irptl & s_.imask) {
      irq = acceptable_interrupt();
    }
    if (irq >= 0) {
      take_interrupt(irq);
      continue;
    }
    if (idle_) {  // wait for the next event, or give up if nothing can wake the core
      if (next_event_ == UINT64_MAX) break;
      cycle_ = next_event_ < limit ? next_event_ : limit;
      continue;
    }
    if (!hook_) {
      step();
    } else {
      const State before = s_;
      const uint64_t at = cycle_;
      const uint32_t pc = s_.pc;
      mem_log_.clear();
      step();
      emit_commit(before, pc, current_word_, at, -1);
    }
  }
  return cycle_ - start;
}

// ---------------------------------------------------------------------------------------------
// Trace: the registers an instruction wrote, found by comparing the state before and after.

void Core::emit_commit(const State& b, uint32_t pc, uint64_t word, uint64_t start, int irq) {
  Commit c;
  c.cycle = start;
  c.cycles = uint32_t(cycle_ - start);
  c.pc = pc;
  c.word = word;
  c.interrupt = irq;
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
  c.mem = mem_log_;
  mem_log_.clear();
  hook_->commit(c);
}

}  // namespace bdda::sharc::iss
