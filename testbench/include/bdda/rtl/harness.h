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
  // Clocks per sampling period. The model takes its ticks from the harness (CLOCKS_PER_TICK = 0,
  // tick_in), so that a simulation can use far fewer clocks per tick than the hardware (100,000
  // at 50 MHz and 2 ms) and still keep MAIN ahead of the ISR. 0: auto_clocks_per_tick(), doubled
  // (up to 3 times) while the run has underruns, since an underrun caused by a short simulated
  // period says nothing about the hardware.
  std::uint32_t clocks_per_tick = 0;
  std::string fst_path;  // FST waves of the whole run when not empty
  // The consumer takes an offered sample with this probability per clock (100: always); less
  // exercises the output handshake, which must not change the samples.
  int out_ready_percent = 100;
  std::uint32_t seed = 1;  // for out_ready and for the random initial state of the model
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

// MAIN's cost in clocks: one per DDA step, and about kBlockClocks per block for the segment
// processor (deltas, squares, square root), which overlaps the previous block's steps.
inline constexpr std::uint32_t kBlockClocks = 40;
// A period that keeps MAIN ahead of the ISR on average: 128 + max(2 F, 1.25 F C / L), where C is
// MAIN's total cost and L the entries (the ring's B/2 head start absorbs local bursts).
std::uint32_t auto_clocks_per_tick(const Point& start, const std::vector<Point>& blocks,
                                   std::int32_t feed);

}  // namespace bdda::rtl
