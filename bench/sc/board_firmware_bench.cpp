// The whole board (host PC + IDT7024 + timer + ADSP-21062 running firmware/bdda.asm) on a long
// zigzag program that never ends within the benchmark. One iteration = one 2 ms tick. Counters:
// simulated seconds per host second (real time = 1) and DSP cycles per host second.
#include <benchmark/benchmark.h>

#include <memory>

#include <systemc>

#include "board/board.h"

namespace {

using namespace sc_core;
using namespace bdda::sc;

std::unique_ptr<Board> make_board() {
  MotionProgram program;
  for (int32_t i = 1; i <= 400000; ++i)
    program.blocks.push_back(Point3{1000 * i, (i % 2) * 700, 0});
  BoardConfig config;
  config.host.stop_simulation = false;
  return std::make_unique<Board>("board", config, program,
                                 bdda::sharc::load_image(BDDA_FIRMWARE_IMAGE));
}

void BM_BoardFirmwareTicks(benchmark::State& state) {
  static std::unique_ptr<Board> board = make_board();
  const uint64_t cycles0 = board->dsp.cycles();
  const sc_time tick(2, SC_MS);
  for (auto _ : state) {
    sc_start(tick);
    if (board->host.finished() || board->dsp.halted()) {
      state.SkipWithError("the board stopped");
      break;
    }
  }
  const double simulated = tick.to_seconds() * static_cast<double>(state.iterations());
  state.counters["sim_s_per_host_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["dsp_cycles_per_s"] = benchmark::Counter(
      static_cast<double>(board->dsp.cycles() - cycles0), benchmark::Counter::kIsRate);
  state.counters["samples"] = static_cast<double>(board->host.trace().size());
}
BENCHMARK(BM_BoardFirmwareTicks)->Unit(benchmark::kMicrosecond);

}  // namespace
