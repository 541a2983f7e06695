// The trace (contract §4): one sample (t, R, v) per tick, and its CSV form.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "bdda/golden/types.h"

namespace bdda {

struct Sample {
  std::int64_t t;  // tick, from 1
  Point r;         // position command, BLU
  std::int32_t v;  // commanded arc speed, BLU/tick
  bool operator==(const Sample& o) const { return t == o.t && r == o.r && v == o.v; }
};

struct Trace {
  std::vector<Sample> samples;
  // Where each sample lies along the program, in segments: m-1+f is the fraction f of segment m
  // (filled by the golden generators; empty for a trace read from a file).
  std::vector<double> position;
  std::int64_t underruns = 0;
};

// CSV: header "t,x,y,z,v", one line per tick, '\n' endings, no spaces.
void write_trace_csv(std::ostream& out, const Trace& trace);
void write_trace_csv(const std::string& path, const Trace& trace);
// Throws InputError naming file, line and cause for anything that is not such a file.
Trace read_trace_csv(std::istream& in, const std::string& name);
Trace read_trace_csv(const std::string& path);

// The first sample where two traces differ, as a sentence naming tick, field and both values;
// empty when they are equal.
std::string first_divergence(const Trace& expected, const Trace& actual);

}  // namespace bdda
