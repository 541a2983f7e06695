#include "adsp21062/core/timing_profile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "bdda/error.h"

namespace bdda::sharc::iss {

using P = TimingProfile;

// The rows of docs/sharc-timing.md §1 (sources and confidence as there).
const std::array<TimingParameter, kTimingParameterCount> kTimingParameters = {{
    {1, "BASE_CYCLES", &P::base_cycles, 1, 1, "sharc.md §9.1, [U-3-1]", "confirmed", false},
    {2, "BRANCH_ABORT_CYCLES", &P::branch_abort_cycles, 1, 3,
     "[U-3-11] figure logic, [G21K] (DB); nop; nop padding", "corroborated", false},
    {3, "DELAY_SLOTS", &P::delay_slots, 2, 2, "[U-3-11]", "confirmed", false},
    {4, "UNTAKEN_BRANCH_EXTRA", &P::untaken_branch_extra, 0, 1, "sharc.md §9.2", "guess", true},
    {5, "LOOP_ABORT_JUMP_EXTRA", &P::loop_abort_jump_extra, 0, 1, "not found", "guess", true},
    {6, "DO_SETUP_EXTRA", &P::do_setup_extra, 0, 1, "[U-3-1] zero overhead; set-up [MEM]", "guess",
     true},
    {7, "LOOP_TEST_OFFSET", &P::loop_test_offset, 2, 2, "[U-3-18], [H26-3-26], [H26-3-33]",
     "confirmed", false},
    {8, "SHORT_LOOP_MIN_SLOTS", &P::short_loop_min_slots, 1, 4,
     "sharc.md §9.2 [MEM low]; the loop-type field of [U-3-18]", "guess", true},
    {9, "INTERRUPT_ENTRY_CYCLES", &P::interrupt_entry_cycles, 1, 4,
     "sharc.md §7.3 [MEM]; [H368-4-66] 4-cycle stall", "guess", true},
    {10, "IRQ_PIN_SYNC_CYCLES", &P::irq_pin_sync_cycles, 1, 3, "sharc.md §7.3 [MEM low]", "guess",
     true},
    {11, "VIRPT_LATENCY", &P::virpt_latency, 6, 6, "[U-7.7.2]", "confirmed", false},
    {12, "DELAY_SLOT_INTERRUPT_HOLD", &P::delay_slot_interrupt_hold, 1, 1, "[H26-3-16], MAME",
     "family", false},
    {13, "IDLE_WAKEUP_EXTRA", &P::idle_wakeup_extra, 0, 2,
     "sharc.md §9.2 [MEM]; resume after IDLE [G21K-2]", "guess", true},
    {14, "SYSREG_EFFECT_LATENCY", &P::sysreg_effect_latency, 0, 2,
     "sharc.md §7.4 [MEM], [LJ] practitioner code", "guess", true},
    {15, "DAG_LOAD_USE_STALL", &P::dag_load_use_stall, 0, 2, "sharc.md §5.5 [MEM low]", "guess",
     true},
    {16, "BLOCK_CONFLICT_CYCLES", &P::block_conflict_cycles, 0, 2, "sharc.md §9.3, ports [U-5-1]",
     "guess", true},
    {17, "CACHE_SETS", &P::cache_sets, 16, 16, "[U-3-40], [DS161] size", "family", false},
    {17, "CACHE_WAYS", &P::cache_ways, 2, 2, "[U-3-40], [DS161] size", "family", false},
    {17, "CACHE_MISS_CYCLES", &P::cache_miss_cycles, 0, 2, "[U-3-40], [PAT]; miss cost [MEM]",
     "guess", true},
    {18, "EXTERNAL_BASE_CYCLES", &P::external_base_cycles, 1, 2, "sharc.md §8.3/§9.4, [UKR-5]",
     "guess", true},
    {19, "IOP_ACCESS_EXTRA", &P::iop_access_extra, 0, 2, "sharc.md §9.5", "guess", true},
    {20, "TIMER_START_LATENCY", &P::timer_start_latency, 0, 2,
     "sharc.md §7.5 [MEM], [CSDN-T] order", "guess", true},
    {20, "TIMER_RELOAD_CYCLES", &P::timer_reload_cycles, 0, 2,
     "sharc.md §7.5 [MEM], [CSDN-T] order", "guess", true},
}};

bool TimingProfile::operator==(const TimingProfile& o) const {
  for (const auto& p : kTimingParameters)
    if (this->*p.member != o.*p.member) return false;
  return true;
}

TimingProfileFile TimingProfileFile::defaults() {
  TimingProfileFile f;
  for (int k = 0; k < kTimingParameterCount; ++k) {
    f.low[k] = kTimingParameters[k].low;
    f.high[k] = kTimingParameters[k].high;
  }
  return f;
}

namespace {

using nlohmann::json;

// The line of the first `"key"` at or after `from` in the text (1 when not found).
int line_of(const std::string& text, const std::string& key, size_t from = 0) {
  const size_t at = text.find("\"" + key + "\"", from);
  if (at == std::string::npos) return 1;
  return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

std::string range_text(uint32_t lo, uint32_t hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

uint32_t as_count(const json& v, const std::string& path, int line, const std::string& what) {
  if (!v.is_number_unsigned())
    throw InputError(path, line, 0, what + " must be a whole number >= 0, got " + v.dump());
  const auto n = v.get<uint64_t>();
  if (n > 0xFFFFFFFFu) throw InputError(path, line, 0, what + " is too large: " + v.dump());
  return uint32_t(n);
}

}  // namespace

TimingProfileFile parse_timing_profile(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const size_t at = std::min<size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
    throw InputError(path, line, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(path, 1, 0, "a timing profile is a JSON object");
  TimingProfileFile f = TimingProfileFile::defaults();
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() != "name" && it.key() != "format" && it.key() != "parameters" &&
        it.key() != "comment")
      throw InputError(
          path, line_of(text, it.key()), 0,
          "unknown key '" + it.key() + "' (a profile has format, name, comment and parameters)");
  }
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw InputError(path, line_of(text, "name"), 0, "name: a string");
    f.name = j["name"];
  }
  if (!j.contains("parameters") || !j["parameters"].is_object())
    throw InputError(path, 1, 0, "no \"parameters\" object");
  const size_t params_at = text.find("\"parameters\"");
  for (auto it = j["parameters"].begin(); it != j["parameters"].end(); ++it) {
    const std::string& name = it.key();
    const int line = line_of(text, name, params_at == std::string::npos ? 0 : params_at);
    int k = 0;
    while (k < kTimingParameterCount && name != kTimingParameters[k].name) ++k;
    if (k == kTimingParameterCount) {
      std::string known;
      for (const auto& p : kTimingParameters)
        known += std::string(known.empty() ? "" : ", ") + p.name;
      throw InputError(
          path, line, 0,
          "unknown timing parameter '" + name + "' (docs/sharc-timing.md §1: " + known + ")");
    }
    const TimingParameter& p = kTimingParameters[k];
    const json& e = it.value();
    if (!e.is_object() || !e.contains("value"))
      throw InputError(path, line, 0, "parameter " + name + ": an object with a \"value\"");
    for (auto f_it = e.begin(); f_it != e.end(); ++f_it) {
      const std::string& key = f_it.key();
      if (key != "value" && key != "rule" && key != "range" && key != "source" &&
          key != "confidence" && key != "guess")
        throw InputError(path, line, 0,
                         "parameter " + name + ": unknown field '" + key +
                             "' (value, rule, range, source, confidence, guess)");
    }
    if (e.contains("rule") && as_count(e["rule"], path, line, name + " rule") != uint32_t(p.rule))
      throw InputError(path, line, 0,
                       "parameter " + name + " is rule " + std::to_string(p.rule) +
                           " of docs/sharc-timing.md §1, the file says " + e["rule"].dump());
    uint32_t lo = p.low, hi = p.high;
    if (e.contains("range")) {
      const json& r = e["range"];
      if (!r.is_array() || r.size() != 2)
        throw InputError(path, line, 0, "parameter " + name + ": range is [LOW, HIGH]");
      lo = as_count(r[0], path, line, name + " range");
      hi = as_count(r[1], path, line, name + " range");
      if (lo > hi || lo < p.low || hi > p.high)
        throw InputError(path, line, 0,
                         "parameter " + name + ": range " + range_text(lo, hi) +
                             " is not inside its plausible range " + range_text(p.low, p.high));
    }
    const uint32_t v = as_count(e["value"], path, line, name);
    if (v < lo || v > hi)
      throw InputError(path, line, 0,
                       "parameter " + name + " = " + std::to_string(v) + " is outside its range " +
                           range_text(lo, hi));
    f.profile.*p.member = v;
    f.low[k] = lo;
    f.high[k] = hi;
  }
  return f;
}

TimingProfileFile load_timing_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read the timing profile");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_timing_profile(s.str(), path);
}

std::string timing_profile_json(const TimingProfileFile& f) {
  using ordered = nlohmann::ordered_json;  // the table's order
  ordered params = ordered::object();
  for (int k = 0; k < kTimingParameterCount; ++k) {
    const auto& p = kTimingParameters[k];
    params[p.name] = ordered{
        {"rule", p.rule},     {"value", f.profile.*p.member}, {"range", {f.low[k], f.high[k]}},
        {"source", p.source}, {"confidence", p.confidence},   {"guess", p.guess}};
  }
  ordered j = ordered::object();
  j["format"] = "bdda-timing-profile/1";
  j["name"] = f.name;
  j["parameters"] = params;
  return j.dump(2) + "\n";
}

const char* cause_name(Cause c) {
  static constexpr const char* kNames[kCauseCount] = {
      "base",       "branch_abort",  "untaken_branch",  "loop_abort_jump",
      "do_setup",   "short_loop",    "interrupt_entry", "idle_wakeup",
      "pin_sync",   "virpt_latency", "dag_stall",       "block_conflict",
      "cache_miss", "external_wait", "iop_access",      "idle"};
  return kNames[int(c)];
}

int cause_rule(Cause c) {
  static constexpr int kRules[kCauseCount] = {1,  2,  4,  5,  6,  8,  9,  13,
                                              10, 11, 15, 16, 17, 18, 19, 0};
  return kRules[int(c)];
}

}  // namespace bdda::sharc::iss
