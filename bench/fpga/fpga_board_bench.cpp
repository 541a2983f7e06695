// The whole FPGA board (host, IDT7024, timer, verilated rtl/fpga/bdda_board_top.v) on the paper
// case: 3176 ticks, 6.35 s simulated. One iteration (SystemC elaborates once per process).
// Counters: simulated seconds per host second (real time = 1), FPGA clocks simulated and
// evaluated per host second (a 50 MHz FPGA in real time: 50e6 clocks).
#include <benchmark/benchmark.h>

#include <systemc>

#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "fpga/fpga_board.h"

namespace {

using namespace sc_core;

void BM_FpgaBoardPaperCase(benchmark::State& state) {
  const bdda::Program program = bdda::segment_part(bdda::paper_part(), 4e-4);
  const bdda::BlockPlan plan = bdda::plan_blocks(program);
  bdda::sc::MotionProgram motion;
  motion.start = {plan.start[0], plan.start[1], plan.start[2]};
  for (const auto& b : plan.blocks) motion.blocks.push_back({b[0], b[1], b[2]});
  motion.feed = static_cast<uint16_t>(bdda::feed_blu_per_tick(12000, 2));
  motion.taps_log2 = 4;
  bdda::sc::FpgaBoardRun r;
  for (auto _ : state) r = bdda::sc::run_fpga_board({}, motion, sc_time(8, SC_SEC));
  if (r.host.stop != bdda::sc::HostStop::done || r.samples.size() != 3176)
    state.SkipWithError("the paper case did not finish with 3176 samples");
  state.counters["sim_s_per_host_s"] = r.simulated_seconds / r.host_seconds;
  state.counters["clocks_per_host_s"] = static_cast<double>(r.cycles) / r.host_seconds;
  state.counters["evaluated_clocks_per_host_s"] =
      static_cast<double>(r.evaluated_cycles) / r.host_seconds;
  state.counters["evaluated_share"] =
      static_cast<double>(r.evaluated_cycles) / static_cast<double>(r.cycles);
}
BENCHMARK(BM_FpgaBoardPaperCase)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
