// Every cycle-timing rule of the ADSP-21062 model lives here (and only here): the rules of
// docs/sharc-timing.md §1 are the named parameters of TimingProfile, whose defaults are the
// modelled values. Each parameter's rule number, plausible range, source and confidence are in
// kTimingParameters (timing_profile.h); a profile is loaded at run time with `--timing FILE`
// (docs/sharc-timing.md §1b). Tests in tests/iss/timing_test.cpp pin each rule.
#pragma once

#include <cstdint>

namespace bdda::sharc::iss {

// One plain struct: one member per rule parameter (names as in docs/sharc-timing.md §1 in
// lower case). The defaults are the modelled values; every existing test runs with them.
struct TimingProfile {
  // 1: one instruction per cycle with internal code/data and no conflict (sharc.md §9.1).
  uint32_t base_cycles = 1;
  // 2: a taken non-delayed JUMP/CALL/RTS/RTI discards the two instructions in fetch and
  // decode: 1 + 2 cycles (CORROBORATED by the (DB) pipeline figure and ADI's compiler).
  uint32_t branch_abort_cycles = 2;
  // 3: a delayed (DB) branch costs nothing extra; its two delay slots execute ([U-3-11]).
  uint32_t delay_slots = 2;
  // 4: a conditional branch that is not taken costs 1 cycle (sharc.md §9.2 [MEM]).
  uint32_t untaken_branch_extra = 0;
  // 5: JUMP (LA) / (CI) cost as a plain jump (not found in a source).
  uint32_t loop_abort_jump_extra = 0;
  // 6: DO UNTIL set-up costs one cycle (set-up cost [MEM]); back-edges are free [U-3-1].
  uint32_t do_setup_extra = 0;
  // 7: the termination test is made while e-2 executes (slots before the end; [U-3-18]).
  uint32_t loop_test_offset = 2;
  // 8: short counter loops occupy max(count * length, SHORT_LOOP_MIN_SLOTS) cycles when the
  // body is shorter than that ([MEM low]).
  uint32_t short_loop_min_slots = 3;
  // 9: interrupt entry aborts the two instructions in fetch/decode (sharc.md §7.3 [MEM]).
  uint32_t interrupt_entry_cycles = 2;
  // 10: IRQ0-2 pins pass a synchroniser before they latch in IRPTL ([MEM low]).
  uint32_t irq_pin_sync_cycles = 1;
  // 11: VIRPT written by another master: cycles to the routine's first instruction [U-7.7.2].
  uint32_t virpt_latency = 6;
  // 12: no interrupt between a delayed branch and the end of its slots (1 = held; family).
  uint32_t delay_slot_interrupt_hold = 1;
  // 13: IDLE wake-up adds nothing beyond the interrupt entry ([MEM]).
  uint32_t idle_wakeup_extra = 0;
  // 14: MODE1/MODE2/IMASK/IRPTL/IMASKP writes take effect this many instructions later ([MEM]).
  uint32_t sysreg_effect_latency = 1;
  // 15: a DAG register loaded by one instruction and used by the next stalls ([MEM low]).
  uint32_t dag_load_use_stall = 1;
  // 16: two core accesses to one internal block in a cycle (sharc.md §9.3 [MEM medium]).
  uint32_t block_conflict_cycles = 1;
  // 17: instruction cache geometry ([U-3-40], [DS161]) and the miss cost ([MEM]).
  uint32_t cache_sets = 16;
  uint32_t cache_ways = 2;
  uint32_t cache_miss_cycles = 1;
  // 18: an external access takes EXTERNAL_BASE_CYCLES + the bank's wait states, combined with
  // the device's ACK per the wait mode (sharc.md §8.3 [MEM]).
  uint32_t external_base_cycles = 1;
  // 19: IOP register accesses by the core (sharc.md §9.5 [unconfirmed]).
  uint32_t iop_access_extra = 0;
  // 20: the timer starts counting this many cycles after TIMEN / a TCOUNT write, and reloads
  // from TPERIOD this many cycles after zero: period TPERIOD + TIMER_RELOAD_CYCLES ([MEM]).
  uint32_t timer_start_latency = 1;
  uint32_t timer_reload_cycles = 1;

  bool operator==(const TimingProfile& o) const;
  bool operator!=(const TimingProfile& o) const { return !(*this == o); }
};

namespace timing {

// The rule parameters as constants of the default profile (what the tests derive from).
constexpr TimingProfile kDefault{};

// Rule 8: extra cycles of a finished short counter loop: a body shorter than min_slots fetch
// slots occupies max(count * length, min_slots) cycles.
inline uint32_t short_loop_extra(uint32_t length, uint32_t count,
                                 uint32_t min_slots = kDefault.short_loop_min_slots) {
  if (length >= min_slots) return 0;
  const uint64_t slots = uint64_t(length) * count;
  return slots >= min_slots ? 0 : uint32_t(min_slots - slots);
}

// Rule 18: external accesses: the bank's wait mode (WAIT register, sharc.md §8.3 [MEM])
// combines the device's ACK-determined cycle count with the programmed wait states.
//   mode 00: ACK only, 01: internal wait states only, 10: both (the longer), 11: either (the
//   shorter). Returns the total cycles of the access (>= 1).
inline uint32_t external_cycles(uint32_t wait_mode, uint32_t wait_states, uint32_t device_cycles,
                                uint32_t base_cycles = kDefault.external_base_cycles) {
  const uint32_t internal = base_cycles + wait_states;
  if (device_cycles == 0) device_cycles = 1;
  switch (wait_mode & 3) {
    case 0:
      return device_cycles;
    case 1:
      return internal;
    case 2:
      return internal > device_cycles ? internal : device_cycles;
    default:
      return internal < device_cycles ? internal : device_cycles;
  }
}
// Bank of an external address: MS0..MS3 of 2^(MSIZE+13) words each from 0x400000, then the
// unbanked region (index 4) (sharc.md §8.2 [MEM]).
inline int external_bank(uint32_t address, uint32_t syscon) {
  const uint32_t msize = (syscon >> 12) & 0xF;
  const uint64_t bank_words = uint64_t(1) << (msize + 13);
  const uint64_t off = uint64_t(address) - 0x400000u;
  const uint64_t bank = off / bank_words;
  return bank < 4 ? int(bank) : 4;
}
// WAIT field of a region: mode bits +1..+0 and wait states +4..+2 at 5 * region.
inline void wait_fields(uint32_t wait, int region, uint32_t& mode, uint32_t& states) {
  const uint32_t f = (wait >> (5 * region)) & 0x1F;
  mode = f & 3;
  states = (f >> 2) & 7;
}

}  // namespace timing
}  // namespace bdda::sharc::iss
