// Timing profiles (docs/sharc-timing.md §1b): the shipped default file equals the built-in
// profile, the defaults are the values of the table in docs/sharc-timing.md §1, and bad files
// are named errors (file, line, parameter, range).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "adsp21062/core/timing_profile.h"
#include "bdda/error.h"

namespace {

namespace iss = bdda::sharc::iss;

const std::string kShipped = std::string(BDDA_SOURCE_DIR) + "/data/timing/default.json";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TimingProfile, BuiltInDefaultEqualsTheShippedFile) {
  const auto shipped = iss::load_timing_profile(kShipped);
  const auto builtin = iss::TimingProfileFile::defaults();
  EXPECT_TRUE(shipped.profile == builtin.profile);
  EXPECT_EQ(shipped.low, builtin.low);
  EXPECT_EQ(shipped.high, builtin.high);
  // Sources, confidence and guess flags too: the file is the built-in profile written out.
  EXPECT_EQ(read(kShipped), iss::timing_profile_json(builtin))
      << "data/timing/default.json should read:\n"
      << iss::timing_profile_json(builtin);
}

TEST(TimingProfile, DefaultsAreTheTableOfSharcTiming) {
  // docs/sharc-timing.md §1, column timing.h.
  const iss::TimingProfile t;
  EXPECT_EQ(t.base_cycles, 1u);
  EXPECT_EQ(t.branch_abort_cycles, 2u);
  EXPECT_EQ(t.delay_slots, 2u);
  EXPECT_EQ(t.untaken_branch_extra, 0u);
  EXPECT_EQ(t.do_setup_extra, 0u);
  EXPECT_EQ(t.short_loop_min_slots, 3u);
  EXPECT_EQ(t.interrupt_entry_cycles, 2u);
  EXPECT_EQ(t.irq_pin_sync_cycles, 1u);
  EXPECT_EQ(t.virpt_latency, 6u);
  EXPECT_EQ(t.idle_wakeup_extra, 0u);
  EXPECT_EQ(t.sysreg_effect_latency, 1u);
  EXPECT_EQ(t.dag_load_use_stall, 1u);
  EXPECT_EQ(t.block_conflict_cycles, 1u);
  EXPECT_EQ(t.cache_sets, 16u);
  EXPECT_EQ(t.cache_ways, 2u);
  EXPECT_EQ(t.cache_miss_cycles, 1u);
  EXPECT_EQ(t.iop_access_extra, 0u);
  EXPECT_EQ(t.timer_start_latency, 1u);
  EXPECT_EQ(t.timer_reload_cycles, 1u);
  // Every rule of the table has a parameter, and the guesses are the rules the table marks so
  // (4, 5, 6, 8, 9, 10, 13, 14, 15, 16, 17 miss cost, 18, 19, 20).
  std::set<int> rules, guesses;
  for (const auto& p : iss::kTimingParameters) {
    rules.insert(p.rule);
    if (p.guess) guesses.insert(p.rule);
    EXPECT_LE(p.low, iss::TimingProfile{}.*p.member) << p.name;
    EXPECT_GE(p.high, iss::TimingProfile{}.*p.member) << p.name;
  }
  EXPECT_EQ(rules.size(), 20u);
  EXPECT_EQ(guesses, (std::set<int>{4, 5, 6, 8, 9, 10, 13, 14, 15, 16, 17, 18, 19, 20}));
}

// The cause of the InputError `text` raises, as "line N: cause".
std::string error_of(const std::string& text) {
  try {
    iss::parse_timing_profile(text, "p.json");
  } catch (const bdda::InputError& e) {
    EXPECT_EQ(e.file(), "p.json");
    return "line " + std::to_string(e.line()) + ": " + e.cause();
  }
  return "no error";
}

TEST(TimingProfile, AFileChangesOnlyWhatItLists) {
  const auto f = iss::parse_timing_profile(
      R"({"name": "slow branches", "parameters": {
            "BRANCH_ABORT_CYCLES": {"value": 3},
            "CACHE_MISS_CYCLES": {"value": 0, "range": [0, 1]}}})",
      "p.json");
  EXPECT_EQ(f.name, "slow branches");
  EXPECT_EQ(f.profile.branch_abort_cycles, 3u);
  EXPECT_EQ(f.profile.cache_miss_cycles, 0u);
  EXPECT_EQ(f.profile.dag_load_use_stall, 1u);
  int k = 0;
  while (std::string(iss::kTimingParameters[k].name) != "CACHE_MISS_CYCLES") ++k;
  EXPECT_EQ(f.low[k], 0u);
  EXPECT_EQ(f.high[k], 1u);
}

TEST(TimingProfile, BadFilesAreNamedErrors) {
  EXPECT_EQ(error_of("{\"parameters\": {\n\"BRANCH_ABORT\": {\"value\": 2}}}").substr(0, 50),
            "line 2: unknown timing parameter 'BRANCH_ABORT' (d");
  EXPECT_EQ(error_of("{\"parameters\": {\n\n\"DAG_LOAD_USE_STALL\": {\"value\": 3}}}"),
            "line 3: parameter DAG_LOAD_USE_STALL = 3 is outside its range [0, 2]");
  EXPECT_EQ(
      error_of("{\"parameters\": {\"DAG_LOAD_USE_STALL\": {\"value\": 1, \"range\": [0, 5]}}}"),
      "line 1: parameter DAG_LOAD_USE_STALL: range [0, 5] is not inside its plausible range "
      "[0, 2]");
  EXPECT_EQ(
      error_of("{\"parameters\": {\"DAG_LOAD_USE_STALL\": {\"value\": 2, \"range\": [0, 1]}}}"),
      "line 1: parameter DAG_LOAD_USE_STALL = 2 is outside its range [0, 1]");
  EXPECT_EQ(error_of("{\"parameters\": {\"DELAY_SLOTS\": {\"value\": 1}}}"),
            "line 1: parameter DELAY_SLOTS = 1 is outside its range [2, 2]");
  EXPECT_EQ(error_of("{\"parameters\": {\"DAG_LOAD_USE_STALL\": {\"value\": -1}}}"),
            "line 1: DAG_LOAD_USE_STALL must be a whole number >= 0, got -1");
  EXPECT_EQ(error_of("{\"parameters\": {\"DAG_LOAD_USE_STALL\": {\"value\": 1, \"rule\": 14}}}"),
            "line 1: parameter DAG_LOAD_USE_STALL is rule 15 of docs/sharc-timing.md §1, the file "
            "says 14");
  EXPECT_EQ(error_of("{\"parameters\": {\"DAG_LOAD_USE_STALL\": {\"valeu\": 1}}}"),
            "line 1: parameter DAG_LOAD_USE_STALL: an object with a \"value\"");
  EXPECT_EQ(error_of("{\"parameter\": {}}").substr(0, 31), "line 1: unknown key 'parameter'");
  EXPECT_EQ(error_of("{\n\"parameters\": {\n\"X\": }").substr(0, 27),
            "line 3: not valid JSON: [js");
  try {
    iss::load_timing_profile("/nonexistent/p.json");
    ADD_FAILURE() << "no error";
  } catch (const bdda::InputError& e) {
    EXPECT_EQ(e.cause(), "cannot read the timing profile");
  }
}

}  // namespace
