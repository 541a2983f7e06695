// What each path must do with a case (docs/regress.md "Comparison"): the expected error class
// and the golden reference its samples are checked against.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/regress/case.h"

namespace bdda::regress {

// The paths of a campaign, in report order.
inline const std::vector<std::string> kPaths = {"golden", "board", "rtl", "fpga"};

enum class Check {
  kEqual,   // the path's samples equal the reference
  kPrefix,  // they are a prefix of it (a fault stopped the path)
  kHead,    // the reference is a prefix of them (the trace up to a non-fatal fault)
  kNone,    // no trace check (the class says it all)
};
const char* to_string(Check c);

struct Expected {
  std::string cls;  // "ok", "feed_budget", "block_oversize@J", ...
  Check check = Check::kEqual;
  Trace reference;
};

// A case made ready: its program (unless the G-code is bad), the blocks the host sends and the
// golden trace.
struct Prepared {
  Case c;
  std::optional<Program> program;  // empty: the G-code was refused
  std::string parse_error;         // the parser's message
  Point start{};
  std::vector<Point> blocks;     // as sent: host-split, or the raw blocks
  Trace golden;                  // of the whole program (raw cases: empty)
  std::size_t golden_ticks = 0;  // for the simulation's time limit
};

Prepared prepare(const Case& c);
Expected expected(const Prepared& p, const std::string& path);

// The host's commands of a case that do not fit the controller's state (docs/dpram-protocol.md
// "When the DSP acts"): 0 none, 1 the cycle-start word, 2 the command sent during motion.
int bad_command_at(const Case& c);

// Index of the first block whose axis delta from its predecessor exceeds 32767, or -1.
int first_oversize_block(const Point& start, const std::vector<Point>& blocks);
// The RTL's rule for an oversize block (docs/fpga.md "MAIN"): dropped, the position stays.
std::vector<Point> blocks_after_rejection(const Point& start, const std::vector<Point>& blocks);

}  // namespace bdda::regress
