// `bdda budget --sensitivity` (docs/timing-budget.md, "How sure the budget is"): the budget with
// each guessed timing rule at the low and high end of its range, as a table and a tornado plot
// of the predicted maximum feed.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "adsp21062/core/timing_profile.h"

namespace bdda::cli {

// The budget of one profile: what `profile` returns in cmd_budget.cpp (isr_cycles,
// cycles_per_step, block_cycles, main_cycles_per_entry, predicted.f).
using BudgetOfProfile = std::function<nlohmann::json(const sharc::iss::TimingProfile&)>;

// For each guessed parameter of `base`, the budget at the low and the high end of its range
// (the base budget `at_base` where an end is the base value). A run that fails is recorded
// with its error.
nlohmann::json budget_sensitivity(const sharc::iss::TimingProfileFile& base,
                                  const nlohmann::json& at_base, const BudgetOfProfile& budget);

// The share of cycles of a context that the guessed rules charged (cycles_by_cause JSON).
double guessed_share(const nlohmann::json& causes);

// The table (markdown) and the tornado plot (dir/tornado.png) of a budget_sensitivity result.
void write_sensitivity(const std::string& dir, const nlohmann::json& s, std::ostream& md);

}  // namespace bdda::cli
