// The ADSP-21062 model on the board's bus (decoder + IDT7024) with the 2 ms timer on IRQ2, running
// one of two test firmwares (tests/sc/firmware/, chosen at build time by BDDA_BENCH_FIRMWARE):
//   test_idle_tick: MAIN sleeps in IDLE between ticks (issue #5 target: >= 50 x real time)
//   test_compute:   MAIN computes all the time (target: >= 2 x real time)
// One iteration = one tick (2 ms simulated). Counters: simulated seconds per host second
// (real time = 1), host seconds per simulated second, and DSP cycles per host second (a 40 MHz
// 21062 in real time: 40e6).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>

#include "adsp21062/adsp21062.h"
#include "board/external_bus.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace {

using namespace sc_core;
using namespace bdda::sc;

struct DspOnBus : sc_module {
  Adsp21062 dsp;
  ExternalBus bus;
  Idt7024 dpram;
  IntervalTimer timer;
  tlm_utils::simple_initiator_socket<DspOnBus> host{"host"};  // the left port, idle here
  sc_signal<bool> low{"low", false};

  explicit DspOnBus(sc_module_name name)
      : sc_module(name),
        dsp("dsp"),
        bus("bus"),
        dpram("dpram", sc_time(25, SC_NS)),
        timer("timer") {
    dsp.ext.bind(bus.dsp);
    bus.dpram.bind(dpram.right);
    host.bind(dpram.left);
    dsp.irq[0](low);
    dsp.irq[1](dpram.int_r);
    dsp.irq[2](timer.irq);
    dsp.load(
        bdda::sharc::load_image(std::string(BDDA_FIRMWARE_DIR) + "/" BDDA_BENCH_FIRMWARE ".img"));
  }
};

void BM_BoardTicks(benchmark::State& state) {
  static auto board = std::make_unique<DspOnBus>("board");
  const uint64_t cycles0 = board->dsp.cycles();
  const sc_time tick(2, SC_MS);
  for (auto _ : state) sc_start(tick);
  if (board->dsp.halted()) state.SkipWithError(board->dsp.error().c_str());
  const double simulated = tick.to_seconds() * static_cast<double>(state.iterations());
  state.counters["sim_s_per_host_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["host_s_per_sim_s"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["dsp_cycles_per_s"] = benchmark::Counter(
      static_cast<double>(board->dsp.cycles() - cycles0), benchmark::Counter::kIsRate);
  state.counters["ticks"] = static_cast<double>(board->timer.expiries());
}
BENCHMARK(BM_BoardTicks)->Unit(benchmark::kMillisecond);

}  // namespace
