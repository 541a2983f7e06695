// The interval timer alone: simulated seconds per host second with nothing else in the model
// (the kernel's floor for a board that sleeps between ticks).
#include <benchmark/benchmark.h>

#include <memory>

#include <systemc>

#include "timer/interval_timer.h"

namespace {

using namespace sc_core;

void BM_TimerTicks(benchmark::State& state) {
  static auto timer = std::make_unique<bdda::sc::IntervalTimer>("timer");
  const uint64_t before = timer->expiries();
  const sc_time step(100, SC_MS);  // 50 ticks
  for (auto _ : state) sc_start(step);
  state.counters["ticks_per_s"] = benchmark::Counter(
      static_cast<double>(timer->expiries() - before), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_host_s"] =
      benchmark::Counter(step.to_seconds() * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TimerTicks);

}  // namespace
