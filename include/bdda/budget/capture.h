// A logic-analyser capture as sigrok-cli exports it (`sigrok-cli ... -O csv`, libsigrok's CSV
// output module): comment lines starting with ';' (among them "; Samplerate: 40 MHz"), a label
// line, then one row per sample (or per change with `-O csv:time=true:dedup=true`): an
// optional time column in the unit its label names ("Time (sample_rate)" or nanoseconds,
// microseconds, ...), then one column per channel, 0 or 1. docs/timing-budget.md,
// "Calibration against a board".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bdda::budget {

struct Capture {
  std::vector<std::string> channels;
  double samplerate = 0;                // Hz (0: not given)
  std::vector<double> time;             // seconds, one per row
  std::vector<std::vector<bool>> rows;  // row x channel
};

// Parses the text of `path`; `samplerate` (> 0) overrides the header's. Throws
// bdda::InputError naming the file, the line and the cause.
Capture parse_sigrok_csv(const std::string& text, const std::string& path, double samplerate = 0);
Capture read_sigrok_csv(const std::string& path, double samplerate = 0);

// The high pulses of one channel: widths (fall - rise) of complete pulses and periods
// (rise to rise), in seconds.
struct Pulses {
  std::vector<double> widths, periods;
};
Pulses pulses(const Capture& c, std::size_t channel);

}  // namespace bdda::budget
