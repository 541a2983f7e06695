// `--timing FILE` of sharc-run, board and budget: a timing profile (docs/sharc-timing.md §1b),
// and the cycles by cause as JSON and text.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "adsp21062/core/timing_profile.h"

namespace bdda::cli {

void add_timing_option(CLI::App* sub, std::string& path);
// The profile of `path`, or the built-in default when it is empty (throws InputError).
sharc::iss::TimingProfileFile timing_profile(const std::string& path);
// {"base": N, "branch_abort": N, ...} with every cause, and "total" (their sum).
nlohmann::json causes_json(const sharc::iss::CauseCycles& c);
// One line per non-zero cause: name, rule, cycles, share of the total.
std::string causes_text(const sharc::iss::CauseCycles& c);

}  // namespace bdda::cli
