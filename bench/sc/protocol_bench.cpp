// The DPRAM protocol end to end without the ISS: host PC + IDT7024 + 2 ms timer + the C++ fake
// DSP (tests/sc/fake_dsp.h), one block and one sample per tick. Reports simulated seconds per
// host second (real time = 1) and DPRAM transactions per host second.
#include <benchmark/benchmark.h>

#include <memory>

#include <systemc>

#include "host_bench.h"

namespace {

using namespace sc_core;
using namespace bdda::sc;
using bdda::sc::test::FakeDspConfig;
using bdda::sc::test::HostBench;

std::unique_ptr<HostBench> make_board() {
  MotionProgram program;
  for (int32_t i = 1; i <= 1000000; ++i) program.blocks.push_back(Point3{i * 10, -i * 5, i % 7});
  HostConfig hc;
  hc.stop_simulation = false;
  return std::make_unique<HostBench>("board", hc, program, FakeDspConfig{});
}

uint64_t dpram_accesses(const HostBench& b) {
  return b.dpram.stats(Idt7024::kLeft).accesses + b.dpram.stats(Idt7024::kRight).accesses;
}

void BM_ProtocolTicks(benchmark::State& state) {
  static std::unique_ptr<HostBench> board = make_board();
  const uint64_t before = dpram_accesses(*board);
  const sc_time tick(2, SC_MS);
  for (auto _ : state) {
    sc_start(tick);
    if (board->host.finished()) {
      state.SkipWithError("the program ended");
      break;
    }
  }
  const double accesses = static_cast<double>(dpram_accesses(*board) - before);
  state.counters["sim_s_per_host_s"] =
      benchmark::Counter(tick.to_seconds() * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["dpram_transactions_per_s"] =
      benchmark::Counter(accesses, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProtocolTicks);

}  // namespace
