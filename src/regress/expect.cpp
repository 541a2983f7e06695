#include "bdda/regress/expect.h"

#include <cstdlib>
#include <sstream>

#include "bdda/error.h"
#include "bdda/golden/blocks.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/gcode.h"
#include "bdda/golden/methods.h"
#include "bdda/limits.h"
#include "bdda/regress/generator.h"

namespace bdda::regress {

const char* to_string(Check c) {
  switch (c) {
    case Check::kEqual:
      return "equal";
    case Check::kPrefix:
      return "prefix";
    case Check::kHead:
      return "head";
    case Check::kNone:
      return "none";
  }
  return "?";
}

namespace {
bool oversize(const Point& a, const Point& b) {
  for (int i = 0; i < 3; ++i)
    if (std::llabs(static_cast<long long>(b[i]) - a[i]) > kMaxBlockDelta) return true;
  return false;
}
}  // namespace

int bad_command_at(const Case& c) {
  // DP_CMD_START 1, DP_CMD_FEED 2, DP_CMD_ABORT 3 (docs/dpram-protocol.md "Mailboxes"): before
  // cycle start only START and ABORT fit, during motion only FEED and ABORT.
  if (c.start_command != 0 && c.start_command != 1 && c.start_command != 3) return 1;
  if (c.extra_command != 0 && c.extra_command != 2 && c.extra_command != 3) return 2;
  return 0;
}

namespace {
// The first tick at which a host that withholds every block after the first `held` ones makes
// the ring run dry (kind `starve`, docs/regress.md): the ring then holds E = the entries of those
// blocks; while E - r_raw >= F every tick takes F (contract §4 step 1), so the first underrun is
// the first t with E - (t - 1) F < F, t = floor(E / F) + 1.
std::size_t first_underrun_tick(const Point& start, const std::vector<Point>& blocks,
                                std::size_t held, std::int32_t feed) {
  std::int64_t entries = 0;
  Point a = start;
  for (std::size_t i = 0; i < held && i < blocks.size(); ++i) {
    entries += block_geometry(a, blocks[i]).length;
    a = blocks[i];
  }
  return static_cast<std::size_t>(entries / feed) + 1;
}
}  // namespace

int first_oversize_block(const Point& start, const std::vector<Point>& blocks) {
  Point a = start;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (oversize(a, blocks[i])) return static_cast<int>(i);
    a = blocks[i];
  }
  return -1;
}

std::vector<Point> blocks_after_rejection(const Point& start, const std::vector<Point>& blocks) {
  std::vector<Point> kept;
  Point a = start;
  for (const auto& b : blocks) {
    if (oversize(a, b)) continue;
    kept.push_back(b);
    a = b;
  }
  return kept;
}

Prepared prepare(const Case& c) {
  Prepared p;
  p.c = c;
  try {
    std::istringstream text(c.gcode);
    p.program = segment_part(parse_gcode(text, c.name() + ".nc"), c.du);
  } catch (const std::exception& e) {
    p.parse_error = e.what();
    return p;
  }
  if (c.has_raw_blocks) {
    p.start = c.raw.start;
    p.blocks = c.raw.blocks;
    const int bad = first_oversize_block(p.start, p.blocks);
    const std::vector<Point> before(p.blocks.begin(),
                                    bad < 0 ? p.blocks.end() : p.blocks.begin() + bad);
    p.golden = golden_of_blocks(p.start, before, c.feed, c.taps);
    p.golden_ticks =
        golden_of_blocks(p.start, blocks_after_rejection(p.start, p.blocks), c.feed, c.taps)
            .samples.size();
  } else {
    const auto plan = plan_blocks(*p.program);
    p.start = plan.start;
    p.blocks = plan.blocks;
    if (c.taps >= 1 && c.taps <= kMaxTaps) {
      p.golden = run_buffered_dda(*p.program, c.feed, c.taps);
      p.golden_ticks = p.golden.samples.size();
    }
  }
  return p;
}

Expected expected(const Prepared& p, const std::string& path) {
  const Case& c = p.c;
  const bool board = path == "board" || path == "fpga";
  Expected e;
  e.cls = "ok";
  e.check = Check::kEqual;
  e.reference = p.golden;
  if (!p.program) {
    e.cls = "bad_gcode";
    e.check = Check::kNone;
    return e;
  }
  if (c.taps > kMaxTaps) {
    // Above every path's filter (2^BDDA_TAPS_LOG2_MAX taps on every path).
    e.cls = "param";
    e.check = board ? Check::kEqual : Check::kNone;
    return e;
  }
  if (!limits::within_ring(c.feed, c.taps) || c.feed > limits::kMaxFeed) {
    // Contract §5: refused at cycle start by the DSP and the FPGA (DP_E_FEED_BUDGET) and by the
    // golden path's check of the same bound; `bdda rtl` refuses it up front as a parameter
    // error, with the bound stated (testbench/harness.cpp), before any clock runs.
    e.cls = path == "rtl" ? "param" : "feed_budget";
    e.check = path == "rtl" ? Check::kNone : Check::kEqual;
    e.reference = Trace{};
    return e;
  }
  if (c.has_raw_blocks) {
    const int bad = first_oversize_block(p.start, p.blocks);
    if (bad >= 0) {
      if (path == "rtl") {
        e.cls = "block_rejected";
        e.reference =
            golden_of_blocks(p.start, blocks_after_rejection(p.start, p.blocks), c.feed, c.taps);
      } else {
        e.cls = "block_oversize@" + std::to_string(bad);
        e.check = path == "golden" ? Check::kNone : Check::kPrefix;
      }
    }
    return e;
  }
  if (const int bad = bad_command_at(c)) {
    // Both boards refuse it with DP_E_COMMAND; the golden path applies the same rule of the
    // protocol. A bad cycle-start word comes before any sample; one during motion stops the
    // motion at a time that depends on the timing (a prefix).
    if (board || path == "golden") {
      e.cls = "bad_command";
      if (bad == 1)
        e.reference = Trace{};
      else
        e.check = board ? Check::kPrefix : Check::kNone;
    }
    return e;
  }
  if (!board) return e;
  if (!c.firmware_fault.empty() && path == "board" && p.golden.samples.size() > 3) {
    // The ISS refuses the illegal word; the firmware's SOVFI handler reports a stack overflow
    // (DP_E_STACK_OVERFLOW). Both stop the motion: the samples before are a prefix. The fault
    // comes at the tick that finds 3 samples made (FAULT_AFTER_TICKS) during motion: a motion
    // of at most 3 ticks ends before it.
    e.cls = c.firmware_fault == "FAULT_ILLEGAL_OPCODE" ? "illegal_opcode" : "stack_overflow";
    e.check = Check::kPrefix;
    return e;
  }
  if (c.hold_blocks_after >= 0) {
    // The ring runs dry at tick t_u: counted, reported (DP_ERROR = DP_E_UNDERRUN), not fatal;
    // the samples before t_u are the golden ones, what follows depends on when the blocks come.
    const auto tu = first_underrun_tick(p.start, p.blocks,
                                        static_cast<std::size_t>(c.hold_blocks_after), c.feed);
    e.cls = "underrun";
    e.check = Check::kHead;
    e.reference.samples.resize(std::min(e.reference.samples.size(), tu - 1));
    return e;
  }
  if (c.abort_after_us > 0) {
    e.cls = "aborted";
    e.check = Check::kPrefix;
  } else if (c.corrupt_after_blocks >= 0) {
    e.cls = "block_stream";
    e.check = Check::kPrefix;
  } else if (c.feed_override_after_us > 0) {
    // Both boards take DP_CMD_FEED (docs/dpram-protocol.md; the FPGA engine applies it between
    // blocks as the firmware does): the trace after it is not the golden one, so no check here
    // (tests/fpga FpgaFeedOverride compares the two boards sample by sample).
    e.cls = "ok";
    e.check = Check::kNone;
  } else if (c.stop_draining_after >= 0) {
    e.cls = "sample_overflow";
    e.check = Check::kPrefix;
  }
  return e;
}

}  // namespace bdda::regress
