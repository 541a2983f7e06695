// Timing profiles: the parameters of TimingProfile (timing.h) with their rule number in
// docs/sharc-timing.md §1, plausible range, source and confidence, and their JSON file
// (`--timing FILE`, format in docs/sharc-timing.md §1b; the default is data/timing/default.json).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "adsp21062/core/timing.h"

namespace bdda::sharc::iss {

struct TimingParameter {
  int rule;                         // row of docs/sharc-timing.md §1
  const char* name;                 // as in the table's timing.h column
  uint32_t TimingProfile::*member;  // the value in the struct
  uint32_t low, high;               // plausible range (low == high: the model implements one)
  const char* source;
  const char* confidence;  // confirmed / family / corroborated / guess
  bool guess;              // a best guess: varied by `bdda budget --sensitivity`
};

constexpr int kTimingParameterCount = 23;
extern const std::array<TimingParameter, kTimingParameterCount> kTimingParameters;

// A profile as loaded: its values and each parameter's range (a file may narrow a range).
struct TimingProfileFile {
  TimingProfile profile;
  std::array<uint32_t, kTimingParameterCount> low{}, high{};
  std::string name = "default";
  static TimingProfileFile defaults();
};

// Reads a profile file: a JSON object {"name": ..., "parameters": {NAME: {"value": N, ...}}};
// parameters not listed keep their default. Throws bdda::InputError naming the file, the line
// and the cause for bad JSON, an unknown parameter, a value or range outside the plausible
// range, or a rule number that does not match.
TimingProfileFile load_timing_profile(const std::string& path);
TimingProfileFile parse_timing_profile(const std::string& text, const std::string& path);
// The profile as such a file (every parameter with its value, range, source and confidence).
std::string timing_profile_json(const TimingProfileFile& f);

// Cycles by cause (Core::cycles_by_cause): every cycle of a run is charged to one cause, so
// they sum to Core::cycle().
enum class Cause : int {
  Base,            // rule 1: one cycle per instruction
  BranchAbort,     // rule 2: taken non-delayed branches, RTS, RTI
  UntakenBranch,   // rule 4
  LoopAbortJump,   // rule 5: JUMP (LA) / (CI) beyond a plain jump
  DoSetup,         // rule 6
  ShortLoop,       // rule 8
  InterruptEntry,  // rule 9
  IdleWakeup,      // rule 13
  PinSync,         // rule 10: idle cycles while an IRQ pin edge passes the synchroniser
  VirptLatency,    // rule 11: idle cycles while a VIRPT write is on its way
  DagStall,        // rule 15
  BlockConflict,   // rule 16
  CacheMiss,       // rule 17
  ExternalWait,    // rule 18: external access cycles beyond the first
  IopAccess,       // rule 19
  Idle,            // in IDLE waiting for the timer or an interrupt (no rule)
  kCount
};
constexpr int kCauseCount = int(Cause::kCount);
const char* cause_name(Cause c);  // snake_case, as in the JSON summaries
int cause_rule(Cause c);          // the rule of docs/sharc-timing.md §1 (0: none)
using CauseCycles = std::array<uint64_t, kCauseCount>;

}  // namespace bdda::sharc::iss
