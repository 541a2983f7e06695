// ADSP-21062 instruction-set simulator core: cycle-accurate, standalone (no SystemC).
//
// API for the SystemC wrapper and the standalone runner
// ------------------------------------------------------
//   ExternalPort& port = ...;        // memory.h: the board implements access() -> cycles
//   Core core(port);                 // constructed in the reset state
//   core.load(image);                // an assembled image (bdda/sharc/image.h); sets no PC
//   core.state().pc = image.entry;   //   (reset leaves PC at the RSTI vector 0x20004)
//   core.write_pm48(addr, word);     // or load code (48-bit words) / data (write_dm32)
//   core.reset();                    // RSTI: registers to reset values, PC = 0x20004; memory
//                                    // and the cycle counter are kept
//   uint64_t n = core.run(max);      // run at most `max` cycles; returns the cycles that passed
//                                    // (may exceed `max` by the penalty cycles of the last
//                                    // instruction). Time spent in IDLE counts; while idle the
//                                    // core skips ahead to its next internal event (timer
//                                    // expiry, pin latch). Returns early (n < max) only when it
//                                    // sits in IDLE and nothing internal can wake it.
//   core.idle_until(c);              // while in IDLE: let time pass up to cycle c (a wrapper
//                                    // calls this before raising the event that wakes the core)
//   core.raise_irq(0..2);            // edge on IRQ0..2 (latched IRQ_PIN_SYNC_CYCLES later)
//   core.set_irq_level(pin, level);  // pin level; level-sensitive pins (MODE2.IRQxE = 0)
//                                    // re-request after each RTI while held
//   core.write_virpt_external(v);    // a host / other master writes VIRPT (vector interrupt)
//   core.end_run();                  // from inside ExternalPort::access(): run() returns after
//                                    // the instruction in progress
//   core.set_flag_input(n, level);   // FLAG0..3 inputs
//   core.cycle();                    // cycles since construction
//   core.instructions();             // instructions executed
//   core.idle();  core.halted();     // in IDLE / stopped by an Error
//   core.state();                    // the architectural state (state.h); may be read and
//                                    // changed between run() calls
//   core.tcount(); read_ureg32(code); write_ureg32(code, v);  // registers by ureg code
//   core.set_stop_after_external(true);  // run() returns after each instruction that used the
//                                    // external port (in addition to the synchronous callback)
//   core.set_timing(profile);        // the timing rules (timing.h; default: the modelled values)
//   core.cycles_by_cause();          // the cycles so far by cause (timing_profile.h); they sum
//                                    // to core.cycle()
//   core.set_commit_hook(&hook);     // commit log: one Commit per executed instruction and per
//                                    // interrupt entry (cycle, cycles, PC, word, registers and
//                                    // memory words written); nullptr (default) = off, and then
//                                    // it costs nothing
//
// External accesses are synchronous: during ExternalPort::access() the access's start cycle is
// in ExternalAccess::cycle (== core.cycle() + cycles already spent in the instruction), so a
// wrapper can annotate time. The device's cycle count (ACK) is combined with the WAIT
// register's wait states and wait mode (timing.h external_cycles). External addresses are
// >= 0x400000 (banks MS0-3, then unbanked) and the multiprocessor space 0x80000-0x3FFFFF.
//
// Errors: an illegal or unsupported instruction word, a fetch or data access where there is no
// memory, or LCNTR = 0 at a DO throws sharc::iss::Error naming the PC and the word; the core
// stays stopped (halted(), run() returns 0).
//
// Decoding goes through the shared instruction table (bdda/sharc/isa.h); decoded words are
// cached per internal instruction address and the cache is invalidated by writes to the
// overlapping memory, so self-modifying code and reloads work.
//
// Timing: every timing rule is in timing.h and applied in one place each (charge_* functions,
// take_interrupt, loop_end_checks, the timer in write_mode2 / write_tcount / process_events);
// docs/sharc-timing.md lists them with sources and confidence.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "adsp21062/core/compiled_compute.h"
#include "adsp21062/core/memory.h"
#include "adsp21062/core/state.h"
#include "adsp21062/core/timing_profile.h"
#include "bdda/sharc/image.h"
#include "bdda/sharc/isa.h"

namespace bdda::sharc::iss {

class Error : public std::runtime_error {
 public:
  Error(uint32_t pc, uint64_t word, const std::string& what);
  uint32_t pc() const { return pc_; }
  uint64_t word() const { return word_; }

 private:
  uint32_t pc_;
  uint64_t word_;
};

// One register write of a committed instruction; `code` is the ureg code (sharc.md §4) or one
// of the pseudo codes below for state that has no ureg code.
struct RegWrite {
  uint16_t code;
  uint64_t value;
};
namespace pseudo {
constexpr uint16_t MR0F = 0x100, MR1F = 0x101, MR2F = 0x102, MR0B = 0x104, MR1B = 0x105,
                   MR2B = 0x106;
}  // namespace pseudo
struct MemWrite {
  uint32_t address;
  uint64_t value;
  bool pm48;
};

// The commit record of one executed instruction (or interrupt entry).
struct Commit {
  uint64_t cycle;   // cycle at which the instruction started executing
  uint32_t cycles;  // cycles it took (incl. penalties)
  uint32_t pc;
  uint64_t word;
  int interrupt;             // -1, or the IRPTL bit number when this record is an interrupt entry
  bool compute_ran = false;  // the instruction's compute operation executed (its condition held)
  std::vector<RegWrite> regs;
  std::vector<MemWrite> mem;
};

class CommitHook {
 public:
  virtual ~CommitHook() = default;
  virtual void commit(const Commit& c) = 0;
};

class Core {
 public:
  explicit Core(ExternalPort& port);

  void reset();
  uint64_t run(uint64_t max_cycles);
  void idle_until(uint64_t cycle);
  void load(const Image& image);

  void raise_irq(int pin);
  void set_irq_level(int pin, bool asserted);
  // Another bus master (host, second DSP) writes this core's VIRPT register.
  void write_virpt_external(uint32_t value);
  void set_flag_input(int flag, bool level);

  uint64_t cycle() const { return cycle_; }
  bool idle() const { return idle_; }
  bool halted() const { return halted_; }
  uint64_t instructions() const { return instret_; }
  // The timing rules in use (set before the first run; the defaults are the modelled values).
  void set_timing(const TimingProfile& t) { t_ = t; }
  const TimingProfile& timing() const { return t_; }
  CauseCycles cycles_by_cause() const {
    CauseCycles c = by_cause_;
    c[int(Cause::Base)] = instret_ * t_.base_cycles;
    return c;
  }
  State& state() { return s_; }
  const State& state() const { return s_; }
  void set_commit_hook(CommitHook* hook) { hook_ = hook; }
  // With this on, run() returns right after every instruction that used the external port (so
  // a wrapper can synchronise its clock with the access it just served).
  void set_stop_after_external(bool on) { stop_after_external_ = on; }
  // Makes the current run() return after the instruction in progress (a SystemC wrapper whose
  // external access just scheduled a board event the core must not run past).
  void end_run() {
    external_stop_ = true;
    attention();
  }

  // Memory as the core sees it (internal, IOP, external through the port; no timing).
  void write_pm48(uint32_t address, uint64_t word);
  uint64_t read_pm48(uint32_t address);
  void write_dm32(uint32_t address, uint32_t value);
  uint32_t read_dm32(uint32_t address);

  // Universal registers by ureg code (sharc.md §4), 32-bit views (R registers: bits 39..8).
  uint32_t read_ureg32(uint8_t code);
  void write_ureg32(uint8_t code, uint32_t value);
  uint32_t tcount();

 private:
  // Decode cache (Spike-style): one slot per internal 48-bit instruction address.
  struct Slot {
    bool filled = false;
    bool ok = false;
    bool ready = false;  // filled && ok
    uint64_t word = 0;
    CompiledCompute cc;
    Decoded d;
  };
  static constexpr uint32_t kSlots = 2 * addr::BLOCK_INSTRUCTIONS;
  const Slot& decoded(uint32_t pc) {
    const uint32_t index = pc - addr::INTERNAL_BEGIN;
    if (index < addr::BLOCK_INSTRUCTIONS && slot_base_[index].ready) return slot_base_[index];
    return decoded_slow(pc);
  }
  const Slot& decoded_slow(uint32_t pc);
  void fill(Slot& slot, uint32_t index);
  uint64_t word_at(uint32_t pc) const;
  const Slot& slot_for(uint32_t pc) const;
  // Normal words of group g (4096 words) overlap 48-bit groups 2(g/3) and 2(g/3)+1: nothing to
  // do unless one of those holds decoded instructions (checked inline: every data write).
  void invalidate_overlapping(int block, uint32_t index32) {
    const uint32_t pair = (index32 >> 12) / 3;
    if ((decoded_groups_[block] >> (2 * pair)) & 3u) invalidate_decoded(block, index32);
  }
  void invalidate_decoded(int block, uint32_t index32);
  void invalidate_slot(uint32_t index) { slots_[index].filled = slots_[index].ready = false; }

  // Execution of one instruction; see exec.cpp.
  void step();
  void execute_form(const Decoded& d, const CompiledCompute& cc);
  // One per instruction type (exec_move.h, exec_branch.h, exec_loop.h, exec_immediate.h,
  // exec_system.h); `pc` is the executing instruction's address.
  void exec_dual_move(const Decoded& d, const CompiledCompute& cc, uint32_t pc);
  void exec_compute(const Decoded& d, const CompiledCompute& cc);
  void exec_dag_move(const Decoded& d, const CompiledCompute& cc, uint32_t pc);
  void exec_ureg_move(const Decoded& d, const CompiledCompute& cc);
  void exec_shift_move(const Decoded& d, uint32_t pc);
  void exec_shift(const Decoded& d);
  void exec_modify(const Decoded& d, const CompiledCompute& cc);
  void exec_jump(const Decoded& d, uint32_t pc);
  void exec_branch_compute(const Decoded& d, const CompiledCompute& cc, uint32_t pc);
  void exec_branch_else_move(const Decoded& d, const CompiledCompute& cc, uint32_t pc);
  uint32_t branch_target(const Decoded& d, bool indirect, uint32_t pc);
  void exec_counter_loop(const Decoded& d, uint32_t pc, uint32_t n);
  void exec_do_until(const Decoded& d, uint32_t pc);
  void exec_immediate_address_move(const Decoded& d, uint32_t pc);
  void exec_immediate_to_memory(const Decoded& d, uint32_t pc);
  void exec_immediate_to_ureg(const Decoded& d);
  void exec_bit(const Decoded& d);
  void exec_modify_immediate(const Decoded& d);
  void exec_idle();
  void jump_modifiers(const Decoded& d);
  bool condition(unsigned code) const {
    if (code == 31) return true;
    return condition_slow(code);
  }
  bool condition_slow(unsigned code) const;
  [[noreturn]] void fail(const std::string& why, uint64_t word);

  // Data moves.
  uint64_t read_ureg(uint8_t code);
  void write_ureg(uint8_t code, uint64_t v);
  uint64_t mem_read(uint32_t address, bool pm, bool wide48, uint8_t ureg_code);
  void mem_write(uint32_t address, bool pm, uint64_t v, uint8_t ureg_code);
  uint64_t dreg_transfer(uint32_t address, bool pm, bool write, int dreg);
  uint32_t dag_address(int dag_reg, int32_t modify, bool pre, bool update);
  uint32_t post_modify(int ireg, int32_t modify);
  int32_t m_value(int mreg) const;
  void note_dag_use(int ireg, int mreg);
  void note_dag_load(uint8_t code);

  // Sequencer.
  void branch(uint32_t target, bool delayed, bool is_call, uint32_t pc);
  void do_return(bool rti, bool delayed, bool lr);
  [[noreturn, gnu::cold, gnu::noinline]] void pc_stack_underflow(bool rti);
  [[gnu::noinline]] void end_interrupt();
  void start_loop(uint32_t end, unsigned term, uint32_t count, bool counter);
  void check_loop_layout(uint32_t pc, uint32_t end);
  const Decoded* decoded_at(uint32_t address);
  void loop_end_checks(uint32_t pc);
  void loop_test(int k, bool cond, bool pushed);
  void loop_last_instruction(bool called);
  void refresh_loop_cache();
  void pop_loop();
  void push_pc(uint32_t v);
  uint32_t pop_pc();
  void push_status();
  void pop_status();
  void update_stack_flags();
  void stack_ops(unsigned bits);

  // System registers with side effects.
  void write_mode1(uint32_t v);
  void apply_banks(uint32_t new_mode1);
  void write_mode2(uint32_t v);
  void write_tcount(uint32_t v);
  void write_sysreg_by_sreg(unsigned sreg, uint32_t v);
  uint32_t read_sysreg_by_sreg(unsigned sreg);

  // Interrupts and events (timer, pin latches).
  void process_events();
  void latch(int bit);
  int acceptable_interrupt() const;
  void take_interrupt(int bit);
  void enter_interrupt(int bit);
  void recompute_next_event();
  // Make the interpreter loop look at interrupts/events at the next instruction boundary.
  void attention() {
    attention_ = true;
    next_event_ = 0;
  }
  void hold_interrupts();
  // What run() does after service(): stop, look again (time passed or an interrupt was
  // entered), or execute the next instruction.
  enum class Service { Stop, Again, Step };
  Service service(uint64_t limit);
  void traced_step();
  uint32_t fetch_address_during(uint32_t pc) const;

  // Timing rules (timing.h), one function each.
  void charge_branch_abort();
  void charge_dag_stall();
  void charge_memory_conflicts(uint32_t pc);
  void charge(Cause c, uint32_t n) {
    extra_ += n;
    by_cause_[int(c)] += n;
  }
  void charge_untaken() { charge(Cause::UntakenBranch, t_.untaken_branch_extra); }
  // IDLE: time passes to cycle `to`; the cycles an IRQ pin edge or a VIRPT write spends on its
  // way to IRPTL count as its latency, the rest as idle.
  void skip_idle_to(uint64_t to);
  // Trace support: a compute that ran, and registers an instruction loads (reported in the
  // commit log even when the value does not change).
  void run_compute(const CompiledCompute& cc) {
    cc.run(s_);
    compute_ran_ = true;
  }
  void declare(uint16_t code) {
    if (hook_) declared_.push_back(code);
  }
  void load_dreg(int n, uint64_t v) {
    s_.r[n] = v;
    declare(uint16_t(n));
  }
  static void compute_destinations(uint32_t field, std::vector<uint16_t>& out);
  uint64_t current_value(uint16_t code);
  void begin_data() { dm_access_ = pm_access_ = false; }
  void end_data(uint32_t pc) { charge_memory_conflicts(pc); }
  void charge_external(uint32_t address, Bus bus, ExternalAccess& a);
  bool cache_lookup_fill(uint32_t fetch_address);

  // Trace support.
  void emit_commit(const State& before, uint32_t pc, uint64_t word, uint64_t start, int irq);

  ExternalPort& port_;
  TimingProfile t_;
  CauseCycles by_cause_{};  // all causes but Base (counted by instret_)
  State s_;
  InternalMemory mem_;
  std::vector<Slot> slots_;
  Slot* slot_base_ = nullptr;
  std::array<uint32_t, 2> decoded_groups_{};  // bit per 4096-instruction group with decoded slots

  uint64_t cycle_ = 0;
  uint64_t instret_ = 0;
  bool idle_ = false;
  bool halted_ = false;
  bool end_run_ = false;

  // Per-instruction scratch.
  uint32_t next_pc_ = 0;
  uint32_t extra_ = 0;
  int dm_block_ = -1, pm_block_ = -1;  // internal block used by this instruction's data
  bool dm_access_ = false, pm_access_ = false;
  // DAG registers loaded by instruction number dag_load_at_ (bit per ureg 0x10-0x4F).
  uint64_t dag_loaded_ = 0, dag_load_at_ = 0;

  // Delayed branch.
  int delay_count_ = 0;
  uint32_t delay_target_ = 0;

  // Loops: test and end addresses of the top loop (0xFFFFFFFF if none).
  uint32_t loop_test_pc_ = 0xFFFFFFFFu, loop_end_pc_ = 0xFFFFFFFFu;
  bool loop_cond_ = false;
  uint32_t call_pc_ = 0xFFFFFFFFu;  // address of the last taken non-delayed CALL

  // System-register effect latency.
  uint64_t hold_until_ = 0;  // no interrupt recognition before this instruction count
  int bank_delay_ = 0;
  uint32_t banks_mode1_ = 0;  // MODE1 whose bank selects are in effect
  uint32_t pending_banks_ = 0;

  // Timer: cycle at whose end TCOUNT reaches zero (valid while timer_on_), and the previous one.
  bool timer_on_ = false;
  uint64_t timer_zero_ = 0;
  uint64_t timer_prev_zero_ = UINT64_MAX;

  // Pins.
  std::array<uint64_t, 4> pin_latch_at_{};   // IRQ0-2 / VIRPT latch cycle (0 = none)
  std::array<uint64_t, 4> pin_raised_at_{};  // cycle of the edge / write that set it
  std::array<bool, 3> pin_level_{};
  uint64_t next_event_ = UINT64_MAX;       // 0 while attention_ is set
  uint64_t real_next_event_ = UINT64_MAX;  // next timer expiry or pin latch
  bool attention_ = false;

  // Instruction cache: tags per set and way, LRU way per set.
  std::array<std::array<uint32_t, 2>, 16> cache_tag_{};
  std::array<std::array<bool, 2>, 16> cache_valid_{};
  std::array<uint8_t, 16> cache_lru_{};

  Slot external_slot_;
  CommitHook* hook_ = nullptr;
  std::vector<MemWrite> mem_log_;
  std::vector<uint16_t> declared_;
  bool compute_ran_ = false;
  bool stop_after_external_ = false, external_stop_ = false;
};

}  // namespace bdda::sharc::iss
