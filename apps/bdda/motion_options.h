// The motion options shared by `bdda golden`, `bdda board` and `bdda rtl`:
//   (--case paper | FILE) [--du 4e-4] [--feed-mm-min 12000] [--dt-ms 2] [--taps 16]
//   --trace OUT.csv [--summary OUT.json]
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "bdda/golden/analysis.h"
#include "bdda/golden/program.h"

namespace bdda::cli {

struct MotionOptions {
  std::string case_name;  // "paper" or empty
  std::string file;       // G-code file, or empty
  double du = 4e-4;
  std::optional<double> feed_mm_min;  // overrides the program's F; 12000 when neither is given
  double dt_ms = 2;
  int taps = 16;
  std::string trace;    // required
  std::string summary;  // optional
};

inline constexpr double kDefaultFeedMmMin = 12000;

// `with_trace`: add the required --trace (every command but `budget`, which writes no trace).
void add_motion_options(CLI::App* sub, MotionOptions& options, bool with_trace = true);

// A loaded, segmented job with the feed resolved to BLU per tick.
struct Job {
  Program program;
  double feed_mm_min = kDefaultFeedMmMin;
  std::int32_t feed = 0;  // F, BLU/tick
  int taps = 16;
  double dt_ms = 2;
};
Job load_job(const MotionOptions& options);

nlohmann::json summary_to_json(const Summary& summary);
void write_json(const std::string& path, const nlohmann::json& json);

}  // namespace bdda::cli
