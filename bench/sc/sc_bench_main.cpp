// Google Benchmark runner for SystemC benches: libsystemc owns main() and calls sc_main().
// SystemC elaborates once per process, so every bench executable builds its model once (on the
// first call of its benchmark) and each iteration continues the same simulation.
#include <benchmark/benchmark.h>
#include <systemc>

int sc_main(int argc, char* argv[]) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
