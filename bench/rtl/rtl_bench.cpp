// The verilated FPGA variant on the paper case (du = 4e-4, F = 400, N = 16): Verilator clock
// cycles per second of bdda_top driven by the C++ harness, next to the golden model's time for
// the same trace.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/rtl/harness.h"

namespace {

const bdda::Program& paper_program() {
  static const bdda::Program program = bdda::segment_part(bdda::paper_part(), 4e-4);
  return program;
}

void BM_RtlPaperCase(benchmark::State& state) {
  const bdda::BlockPlan plan = bdda::plan_blocks(paper_program());
  bdda::rtl::Options options;  // F = 400, N = 16
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    const auto result = bdda::rtl::run_blocks(plan.start, plan.blocks, options);
    cycles = result.clock_cycles;
    benchmark::DoNotOptimize(result.trace.samples.data());
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycles),
                                                  benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(plan.total),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RtlPaperCase)->Unit(benchmark::kMillisecond);

void BM_RtlPaperCaseWithFst(benchmark::State& state) {
  // The same run writing FST waves of every signal.
  const bdda::BlockPlan plan = bdda::plan_blocks(paper_program());
  bdda::rtl::Options options;
  options.fst_path = (std::filesystem::temp_directory_path() / "bdda_bench_rtl.fst").string();
  std::uint64_t cycles = 0;
  for (auto _ : state)
    cycles = bdda::rtl::run_blocks(plan.start, plan.blocks, options).clock_cycles;
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycles),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RtlPaperCaseWithFst)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_GoldenPaperCase(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(bdda::run_buffered_dda(paper_program(), 400, 16));
}
BENCHMARK(BM_GoldenPaperCase)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
