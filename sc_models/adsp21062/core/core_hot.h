// The core's per-instruction helpers (data memory access, DAG arithmetic, loop sequencing,
// conflict timing, conditions), defined inline so that the interpreter loop in exec.cpp inlines
// them. Included by core.cpp and exec.cpp only.
#pragma once

#include <cstdio>
#include <string>

#include "adsp21062/core/compute.h"
#include "adsp21062/core/core.h"
#include "adsp21062/core/timing.h"

namespace bdda::sharc::iss {

namespace hot {
constexpr uint8_t UREG_PX = 0xDB;
inline std::string hex(uint64_t v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return buf;
}
inline uint32_t bit_reverse(uint32_t v, int bits) {
  uint32_t r = 0;
  for (int k = 0; k < bits; ++k) r |= ((v >> k) & 1u) << (bits - 1 - k);
  return r;
}
}  // namespace hot
using hot::bit_reverse;
using hot::hex;
using hot::UREG_PX;

// A data read as the executing instruction does it. Returns the value in register layout
// (32-bit data in bits 39..8; 40-bit data when the block is in extended-word mode).
inline uint64_t Core::mem_read(uint32_t address, bool pm, bool wide48, uint8_t code) {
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
    charge(Cause::IopAccess, t_.iop_access_extra);
    return uint64_t(s_.iop.reg[address]) << 8;
  }
  if (address >= 0x80000) {
    ExternalAccess a{address, 0, false, pm ? Bus::Pm : Bus::Dm, cycle_ + extra_};
    charge_external(address, a.bus, a);
    return wide48 ? (a.data & kWordMask) : (uint64_t(uint32_t(a.data)) << 8);
  }
  fail("data read from unmapped address " + hex(address, 8), address);
}

inline void Core::mem_write(uint32_t address, bool pm, uint64_t v, uint8_t code) {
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
      invalidate_slot(blk * addr::BLOCK_INSTRUCTIONS + idx);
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
    charge(Cause::IopAccess, t_.iop_access_extra);
    const uint32_t value = uint32_t(v >> 8);
    if (address == IopRegisters::SYSTAT) return;  // read-only
    s_.iop.reg[address] = value;
    // A processor writing its own VIRPT is ignored as an interrupt [U-7.7.2]; other bus masters
    // use write_virpt_external().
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

// The memory transfer of a data register in Types 1, 6 and 10: a write stores R[dreg] before
// the compute; a read returns the value, which the caller loads with load_dreg() after the
// compute (sharc.md §3.6).
[[gnu::always_inline]] inline uint64_t Core::dreg_transfer(uint32_t address, bool pm, bool write,
                                                           int dreg) {
  if (write) {
    mem_write(address, pm, s_.r[dreg], uint8_t(dreg));
    return 0;
  }
  return mem_read(address, pm, false, uint8_t(dreg));
}

inline int32_t Core::m_value(int mreg) const {
  return int32_t(s_.dag.m[mreg]);
}

[[gnu::always_inline]] inline uint32_t Core::post_modify(int ireg, int32_t modify) {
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

inline void Core::note_dag_use(int ireg, int mreg) {
  uint64_t mask = (1ull << ireg) | (1ull << (32 + ireg)) | (1ull << (48 + ireg));
  if (mreg >= 0) mask |= 1ull << (16 + mreg);
  if (dag_load_at_ + 1 == instret_ && (dag_loaded_ & mask)) charge_dag_stall();
}

inline void Core::note_dag_load(uint8_t code) {
  if (code >= 0x10 && code < 0x50) {
    if (dag_load_at_ != instret_) {  // first DAG load of this instruction
      dag_loaded_ = 0;
      dag_load_at_ = instret_;
    }
    dag_loaded_ |= 1ull << (code - 0x10);
    if (code >= 0x40) dag_loaded_ |= 1ull << (code - 0x40);  // B write loads I too
  }
}

// Address of a DAG access. `pre`: I + modify, no update; else I, then I += modify (circular).
[[gnu::always_inline]] inline uint32_t Core::dag_address(int ireg, int32_t modify, bool pre,
                                                         bool update) {
  uint32_t a = pre ? s_.dag.i[ireg] + uint32_t(modify) : s_.dag.i[ireg];
  if (!pre && update) post_modify(ireg, modify);
  if (ireg == 0 && (s_.mode1 & mode1::BR0)) a = bit_reverse(a, 32);
  if (ireg == 8 && (s_.mode1 & mode1::BR8)) a = bit_reverse(a & 0xFFFFFFu, 24);
  return ireg >= 8 ? a & 0xFFFFFFu : a;
}

// The termination test of loop stack entry k (sharc.md §6.4): counter loops decrement CURLCNTR
// unless it is 1 (the last pass); `cond` is the arithmetic condition as e-2 sees the flags.
// `pushed`: the testing instruction pushed the PC or loop stack (CALL, nested DO), so the pop of
// a finished loop waits for its last instruction (docs/sharc-timing.md §2, loops).
inline void Core::loop_test(int k, bool cond, bool pushed) {
  LoopEntry& e = s_.loop_stack[k];
  bool done;
  if (e.type != 0) {
    uint32_t& c = s_.lcntr_stack[k];
    done = c == 1;
    if (!done) --c;
  } else {
    done = e.term != 31 && cond;
  }
  if (!done) {
    e.test = LoopTest::Back;
    return;
  }
  // Short counter loops: the sequencer fills up to three fetch slots (timing.h).
  if (e.type != 0)
    charge(Cause::ShortLoop, timing::short_loop_extra(e.length, e.count, t_.short_loop_min_slots));
  if (pushed) {
    e.test = LoopTest::Exit;
    return;
  }
  pop_pc();
  pop_loop();
}

// After the instruction at `pc`, which lies in [e-2, e] of the top loop. (A nested DO at e-2
// makes its enclosing loop's test in start_loop, before it pushes.)
inline void Core::loop_end_checks(uint32_t pc) {
  const bool sequential = next_pc_ == pc + 1;
  const bool called = !sequential && call_pc_ == pc;  // a taken non-delayed CALL
  if (!sequential && !called) return;                 // a jump or return: no test, no back-edge
  if (pc == loop_test_pc_) loop_test(s_.loop_sp - 1, loop_cond_, called);
  if (pc == loop_end_pc_ && s_.loop_sp) loop_last_instruction(called);
}

// The top loop's last instruction has executed (sequentially, or it was a taken CALL).
inline void Core::loop_last_instruction(bool called) {
  LoopEntry* e = &s_.loop_stack[s_.loop_sp - 1];
  if (e->test == LoopTest::Pending) {
    // Not tested this pass: its e-2 ran while an inner loop was on top, or a return without
    // (LR) re-entered the last instructions; the sequencer tests when it fetches e.
    const int k = s_.loop_sp - 1;
    loop_test(k, e->type == 0 && condition(e->term), called);
    if (s_.loop_sp == k) return;  // finished and popped
    e = &s_.loop_stack[k];
  }
  if (e->test == LoopTest::Back) {
    e->test = LoopTest::Pending;
    if (!called) {
      next_pc_ = s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : e->start;
    } else if (s_.pcstkp >= 2) {
      // A CALL as the last instruction returns to the top of the loop: the address it pushes is
      // the next one in the pipeline, which the sequencer has already redirected there.
      s_.pc_stack[s_.pcstkp - 1] = s_.pc_stack[s_.pcstkp - 2];
    }
    return;
  }
  // Exit decided earlier (by a CALL or nested DO at e-2): pop now. Under a CALL made here the
  // loop's top-of-loop entry lies below the return address.
  if (called && s_.pcstkp >= 2) {
    s_.pc_stack[s_.pcstkp - 2] = s_.pc_stack[s_.pcstkp - 1];
  }
  pop_pc();
  pop_loop();
}

inline void Core::charge_branch_abort() {
  charge(Cause::BranchAbort, t_.branch_abort_cycles);
}

inline void Core::charge_dag_stall() {
  dag_loaded_ = 0;  // at most one stall per instruction
  charge(Cause::DagStall, t_.dag_load_use_stall);
}

// The instruction fetched while `pc` executes: two slots ahead in program order.
inline uint32_t Core::fetch_address_during(uint32_t pc) const {
  if (delay_count_ == 2) return delay_target_;
  if (delay_count_ == 1) return delay_target_ + 1;
  if (s_.loop_sp) {
    const LoopEntry& e = s_.loop_stack[s_.loop_sp - 1];
    const uint32_t top = s_.pcstkp ? s_.pc_stack[s_.pcstkp - 1] : 0;
    const bool back = e.test == LoopTest::Back;
    if (back && e.length >= 3 && pc == e.end - 1) return top;
    if (back && e.length >= 3 && pc == e.end) return top + 1;
  }
  return pc + 2;
}

inline bool Core::cache_lookup_fill(uint32_t fa) {
  if (s_.mode2 & mode2::CADIS) return false;
  const unsigned set = fa & (int(timing::kDefault.cache_sets) - 1);
  for (int w = 0; w < int(timing::kDefault.cache_ways); ++w) {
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

inline void Core::charge_memory_conflicts(uint32_t pc) {
  const uint32_t fa = fetch_address_during(pc);
  int fetch_block = -1;
  uint32_t idx;
  internal_block(fa, fetch_block, idx);
  bool fetch_conflict = false;
  if (pm_access_) fetch_conflict = true;  // PM data and the fetch share the PM bus
  if (dm_access_ && dm_block_ >= 0) {
    if (pm_access_ && pm_block_ == dm_block_)
      charge(Cause::BlockConflict, t_.block_conflict_cycles);
    if (!pm_access_ && fetch_block == dm_block_) fetch_conflict = true;
  }
  if (fetch_conflict && !cache_lookup_fill(fa)) charge(Cause::CacheMiss, t_.cache_miss_cycles);
}

inline bool Core::condition_slow(unsigned code) const {
  // Condition codes 0-13 (sharc.md §2) read ASTAT; all but LT and LE are one ASTAT bit, found
  // by table instead of a switch (an indirect jump on every conditional instruction).
  static constexpr uint8_t kAstatBit[16] = {0, 0, 0, 3, 1, 7, 6, 11, 12, 19, 20, 21, 22, 18, 0, 0};
  static_assert(astat::AZ == 1u << 0 && astat::AC == 1u << 3 && astat::AV == 1u << 1 &&
                    astat::MV == 1u << 7 && astat::MN == 1u << 6 && astat::SV == 1u << 11 &&
                    astat::SZ == 1u << 12 && astat::FLG0 == 1u << 19 && astat::BTF == 1u << 18,
                "kAstatBit follows the ASTAT layout");
  const uint32_t a = s_.astat;
  const unsigned c = code & 0xF;
  bool t;
  if (c == 15) return code == 31 ? true : s_.curlcntr() != 1;  // 15 = NOT LCE, 31 = TRUE
  if (c == 1) {                                                // LT: not zero and negative
    t = !(a & astat::AZ) && (a & astat::AN);
  } else if (c == 2) {  // LE: zero or negative
    t = (a & astat::AZ) || (a & astat::AN);
  } else if (c == 14) {  // BM: single-processor system, never bus master
    t = false;
  } else {
    t = (a >> kAstatBit[c]) & 1;
  }
  return code >= 16 ? !t : t;
}

inline void Core::hold_interrupts() {
  // Called while instruction number instret_ executes: recognition resumes at the boundary
  // after the next SYSREG_EFFECT_LATENCY instructions.
  hold_until_ = instret_ + 1 + t_.sysreg_effect_latency;
  if (s_.irptl & s_.imask) attention();
}

inline void Core::branch(uint32_t target, bool delayed, bool is_call, uint32_t pc) {
  // CALL pushes n+1, CALL (DB) n+3 (sharc.md §6.3, [U-3-11]).
  if (is_call) push_pc(delayed ? pc + 3 : pc + 1);
  if (is_call && !delayed) call_pc_ = pc;  // loop_end_checks: a CALL at e-2 or e
  if (delayed) {
    delay_target_ = target & 0xFFFFFFu;
    delay_count_ = int(t_.delay_slots) + 1;
  } else {
    next_pc_ = target & 0xFFFFFFu;
    charge_branch_abort();
  }
}

}  // namespace bdda::sharc::iss
