// Verilator C++ harness of the FPGA variant (rtl/bdda_top.v): feeds a block program into the
// verilated RTL, drives the sampling ticks and collects the output sample stream as a trace of
// the same form as the golden model's (contract §4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/golden/types.h"

namespace bdda::rtl {

// Parameters the harness's model is verilated with (testbench/CMakeLists.txt).
inline constexpr int kRingLog2 = 13;  // ring buffer B = 8192 entries
inline constexpr int kMaxTapsLog2 = 8;

struct Options {
  std::int32_t feed = 400;  // F, BLU per tick
  int taps = 16;            // N, a power of two <= 2^kMaxTapsLog2
  // Clocks per sampling period; 0 picks 2 F + 128, which lets the DDA (one step per clock) stay
  // ahead of the ISR. The model takes ticks from the harness (CLOCKS_PER_TICK = 0, tick_in).
  std::uint32_t clocks_per_tick = 0;
  std::string fst_path;  // FST waves of the whole run when not empty
  // The consumer takes an offered sample with this probability per clock (100: always); less
  // exercises the output handshake, which must not change the samples.
  int out_ready_percent = 100;
  std::uint32_t seed = 1;
};

struct Result {
  Trace trace;
  std::int64_t entries = 0;  // entries written by the DDA (L when the run is complete)
  std::int64_t underruns = 0;
  std::int64_t rejected_blocks = 0;
  std::int64_t tick_overruns = 0;
  std::int64_t stream_overflows = 0;
  std::uint64_t clock_cycles = 0;  // clocks from reset release to the end of motion
  std::uint32_t clocks_per_tick = 0;
  std::uint32_t status = 0;  // rtl status word (bdda_top.v)
};

// Sends P0 = start, then the blocks (absolute end points, as the host sends them, no splitting),
// runs until the motion has ended. Throws ValidationError for feed or taps the RTL cannot take
// and std::runtime_error when the RTL stops making progress.
Result run_blocks(const Point& start, const std::vector<Point>& blocks, const Options& options);

// The host's side for a program: plan_blocks (contract §2 splitting), then run_blocks.
Result run_program(const Program& program, const Options& options);

// Clocks per tick that options resolve to.
std::uint32_t clocks_per_tick(const Options& options);

}  // namespace bdda::rtl
