// `bdda board --flags-csv FILE`: the DSP's FLAG0-3 outputs of a board run (from its VCD, where
// the wrapper publishes them at their cycle) as a sigrok-cli CSV export (`-O
// csv:label=channel:time=true:dedup=true` at one sample per DSP cycle), the format
// `bdda budget --compare` reads (docs/timing-budget.md, "Calibration against a board").
#pragma once

#include <string>

namespace bdda::cli {

// Reads the flag0..flag3 signals of `vcd_path` and writes `csv_path`. Throws InputError when
// the VCD has no flag signals or a malformed line.
void vcd_flags_to_sigrok_csv(const std::string& vcd_path, const std::string& csv_path,
                             double clock_hz);

}  // namespace bdda::cli
