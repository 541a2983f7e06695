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
#include "bdda/limits.h"

namespace bdda::rtl {

// Parameters the harness's model is verilated with (testbench/CMakeLists.txt), both from
// firmware/bdda_limits.h.
inline constexpr int kRingLog2 = limits::kRingLog2;  // ring buffer B = 2^kRingLog2 entries
inline constexpr int kMaxTapsLog2 = limits::kTapsLog2Max;

// Two verilations of bdda_top (testbench/CMakeLists.txt). checked: the assertions of the RTL
// (--assert), a random initial state (--x-initial unique) and FST tracing compiled in; for the
// tests and the CLI. fast: no assertions, no tracing, X as zero (--x-assign fast --x-initial
// fast); for the benchmark. Both give the same samples (tests/rtl).
enum class Model { checked, fast };

struct Options {
  Model model = Model::checked;
  std::int32_t feed = 400;  // F, BLU per tick
  int taps = 16;            // N, a power of two <= 2^kMaxTapsLog2
  // Clocks per sampling period. The model takes its ticks from the harness (CLOCKS_PER_TICK = 0,
  // tick_in), so that a simulation can use far fewer clocks per tick than the hardware (100,000
  // at 50 MHz and 2 ms) and still keep MAIN ahead of the ISR. 0: auto_clocks_per_tick(). The run
  // is made once at that period: an underrun is reported as one (Result::underruns), never
  // hidden by a rerun at a slower clock. At least min_clocks_per_tick(F) (refused below).
  std::uint32_t clocks_per_tick = 0;
  // Skip the clocks in which the model reports `idle` (nothing changes until the next tick) up
  // to the next tick, as the FPGA board model does; false evaluates every clock. Only when no
  // FST is written and the consumer is always ready (out_ready_percent = 100).
  bool skip_idle = true;
  // One model eval per clock instead of two (clk = 0, clk = 1) when no FST is written
  // (harness.cpp, HasClockHistory). false: the previous harness (two evals per clock), kept for
  // bench_rtl's side-by-side numbers.
  bool one_eval_per_clock = true;
  // Refuse (ValidationError) a feed the ring cannot hold: F (N + 1) / 2 > B - 1 entries
  // (docs/contract.md §5), as the DSP refuses it. false: run it anyway, to see the underruns.
  bool check_ring_budget = true;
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
  std::uint64_t clock_cycles = 0;      // clocks from reset release to the end of motion
  std::uint64_t evaluated_cycles = 0;  // of them evaluated (the others skipped while idle)
  std::uint64_t model_evals = 0;       // calls of the model's eval() for them
  std::uint32_t clocks_per_tick = 0;
  std::uint32_t status = 0;  // rtl status word (bdda_top.v)
  // The clock (counted as clock_cycles, 0 = the cycle_start clock) of each handshake: beat i of
  // the block stream (P0 first, then each block) taken, sample i taken. Skipping idle clocks
  // must leave both unchanged (tests/rtl/skip_idle_test.cpp).
  std::vector<std::uint64_t> block_clocks;
  std::vector<std::uint64_t> sample_clocks;
};

// Sends P0 = start, then the blocks (absolute end points, as the host sends them, no splitting),
// runs until the motion has ended. Throws ValidationError for feed, taps or a period the RTL
// cannot take (the message states the bound) and std::runtime_error when the RTL stops making
// progress.
Result run_blocks(const Point& start, const std::vector<Point>& blocks, const Options& options);

// The host's side for a program: plan_blocks (contract §2 splitting), then run_blocks.
Result run_program(const Program& program, const Options& options);

// MAIN's cost in clocks: one per DDA step, and about kBlockClocks per block for the segment
// processor (deltas, squares, square root), which overlaps the previous block's steps.
inline constexpr std::uint32_t kBlockClocks = 40;
// A period that keeps MAIN ahead of the ISR: 128 + max(2 F, 1.25 F C / L), where C / L is MAIN's
// cost per entry (C = sum of max(l, kBlockClocks)), the largest of the whole program's and of
// every stretch of consecutive blocks with at least kAutoWindow entries (shorter bursts are
// absorbed by the ring's head start).
inline constexpr std::uint64_t kAutoWindow = 2048;
std::uint32_t auto_clocks_per_tick(const Point& start, const std::vector<Point>& blocks,
                                   std::int32_t feed);
// The ISR's work in one tick is at most F + 12 clocks (docs/fpga.md, ISR: one clock per state,
// v <= F clocks of walking); a shorter period queues ticks (tick overruns). Periods below
// F + kIsrClocks are refused.
inline constexpr std::uint32_t kIsrClocks = 16;
inline std::uint32_t min_clocks_per_tick(std::int32_t feed) {
  return static_cast<std::uint32_t>(feed) + kIsrClocks;
}

}  // namespace bdda::rtl
