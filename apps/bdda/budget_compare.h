// `bdda budget --compare CAPTURE.csv` (docs/timing-budget.md, "Calibration against a board"):
// the timer ISR's FLAG pulses of a logic-analyser capture (sigrok-cli CSV) against the
// budget's prediction, and the guessed timing parameter whose value explains them best.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "adsp21062/core/timing_profile.h"
#include "bdda/budget/capture.h"

namespace bdda::cli {

// `budget`: the budget JSON with its `sensitivity` (budget_sensitivity.h); `channel`: the
// capture's ISR flag column (empty: the first). Returns the comparison and the fit; `calibrated`
// receives the fitted profile.
nlohmann::json compare_capture(const budget::Capture& capture, const std::string& channel,
                               const nlohmann::json& budget, double clock_hz, double dt_ms,
                               const sharc::iss::TimingProfileFile& base,
                               sharc::iss::TimingProfileFile& calibrated);

void write_comparison(const nlohmann::json& c, std::ostream& md);

}  // namespace bdda::cli
