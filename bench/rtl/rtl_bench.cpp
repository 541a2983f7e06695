// The verilated FPGA variant on the paper case (du = 4e-4, F = 400, N = 16): Verilator clock
// cycles per second of bdda_top driven by the C++ harness, next to the golden model's time for
// the same trace.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>

#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/rtl/harness.h"

namespace {

const bdda::Program& paper_program() {
  static const bdda::Program program = bdda::segment_part(bdda::paper_part(), 4e-4);
  return program;
}

// One paper-case run per iteration; cycles/s counts simulated clocks (skipped idle clocks
// included, as the FPGA board model counts them), evaluated/s the clocks the model evaluated.
void run_paper(benchmark::State& state, const bdda::rtl::Options& options) {
  const bdda::BlockPlan plan = bdda::plan_blocks(paper_program());
  std::uint64_t cycles = 0, evaluated = 0;
  for (auto _ : state) {
    const auto result = bdda::rtl::run_blocks(plan.start, plan.blocks, options);
    if (result.trace.samples.size() != 3176)
      state.SkipWithError("not the paper case's 3176 samples");
    cycles = result.clock_cycles;
    evaluated = result.evaluated_cycles;
    benchmark::DoNotOptimize(result.trace.samples.data());
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycles),
                                                  benchmark::Counter::kIsIterationInvariantRate);
  state.counters["evaluated/s"] = benchmark::Counter(static_cast<double>(evaluated),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(plan.total),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

// 928 clocks per tick: the period the harness of commit 9717334 chose for the paper case
// (128 + 1.25 F C / L), so that its bench_rtl and this one simulate the same 2 951 058 clocks
// (bench/rtl/compare_previous.sh runs both); the period chosen today is in BM_RtlPaperCaseAuto.
constexpr std::uint32_t kPreviousPeriod = 928;

// The default: the checked model (assertions, random initial state), idle clocks skipped.
void BM_RtlPaperCase(benchmark::State& state) {
  bdda::rtl::Options options;  // F = 400, N = 16
  options.clocks_per_tick = kPreviousPeriod;
  run_paper(state, options);
}
BENCHMARK(BM_RtlPaperCase)->Unit(benchmark::kMillisecond);

// The fast model (no assertions, no tracing compiled in, --x-assign/--x-initial fast).
void BM_RtlPaperCaseFast(benchmark::State& state) {
  bdda::rtl::Options options;
  options.clocks_per_tick = kPreviousPeriod;
  options.model = bdda::rtl::Model::fast;
  run_paper(state, options);
}
BENCHMARK(BM_RtlPaperCaseFast)->Unit(benchmark::kMillisecond);

// The previous harness on the same models (two evals per clock, idle tested every clock:
// Options::one_eval_per_clock = false), measured in the same run for the ratio
// (bench/rtl/compare_previous.sh prints it).
void BM_RtlPaperCasePrevious(benchmark::State& state) {
  bdda::rtl::Options options;
  options.clocks_per_tick = kPreviousPeriod;
  options.one_eval_per_clock = false;
  run_paper(state, options);
}
BENCHMARK(BM_RtlPaperCasePrevious)->Unit(benchmark::kMillisecond);

void BM_RtlPaperCaseFastPrevious(benchmark::State& state) {
  bdda::rtl::Options options;
  options.clocks_per_tick = kPreviousPeriod;
  options.model = bdda::rtl::Model::fast;
  options.one_eval_per_clock = false;
  run_paper(state, options);
}
BENCHMARK(BM_RtlPaperCaseFastPrevious)->Unit(benchmark::kMillisecond);

// Every clock evaluated (the previous harness's way), to see what skipping gains.
void BM_RtlPaperCaseEveryClock(benchmark::State& state) {
  bdda::rtl::Options options;
  options.clocks_per_tick = kPreviousPeriod;
  options.model = bdda::rtl::Model::fast;
  options.skip_idle = false;
  run_paper(state, options);
}
BENCHMARK(BM_RtlPaperCaseEveryClock)->Unit(benchmark::kMillisecond);

// The harness's own period (auto_clocks_per_tick), checked model.
void BM_RtlPaperCaseAuto(benchmark::State& state) {
  run_paper(state, bdda::rtl::Options{});
}
BENCHMARK(BM_RtlPaperCaseAuto)->Unit(benchmark::kMillisecond);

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
