#include "fpga/fpga_board.h"

#include <chrono>
#include <string>

#include "bdda/error.h"
#include "board/asan_main_stack.h"

namespace bdda::sc {

using namespace sc_core;

sc_time timer_pulse(const FpgaBoardConfig& c) {
  const bool by_default = c.timer_pulse == SC_ZERO_TIME;
  const sc_time pulse = by_default ? c.fpga_clock * kFpgaTimerPulseClocks : c.timer_pulse;
  if (pulse < c.fpga_clock * kFpgaTimerPulseMinClocks)
    throw ValidationError("FPGA board: the timer pulse (" + pulse.to_string() +
                          ") is shorter than " + std::to_string(kFpgaTimerPulseMinClocks) +
                          " FPGA clock periods (" +
                          (c.fpga_clock * kFpgaTimerPulseMinClocks).to_string() +
                          "): the timer_n synchroniser could miss it");
  if (pulse >= c.timer_period)
    throw ValidationError(
        "FPGA board: the timer pulse (" + pulse.to_string() +
        ") is not shorter than the timer period (" + c.timer_period.to_string() + ")" +
        (by_default ? ": at " + std::to_string(kFpgaTimerPulseClocks) +
                          " FPGA clock periods the clock is too slow for the timer"
                    : std::string()));
  return pulse;
}

FpgaBoard::FpgaBoard(sc_module_name name, const FpgaBoardConfig& config,
                     const MotionProgram& program)
    : sc_module(name),
      timer("timer", config.timer_period, timer_pulse(config)),
      dpram("dpram", config.dpram_access),
      fpga("fpga", config.fpga_clock, config.skip_idle, config.fst_file),
      host("host", config.host, program) {
  host.socket.bind(dpram.left);
  host.int_l(dpram.int_l);
  fpga.socket.bind(dpram.right);
  fpga.int_r(dpram.int_r);
  fpga.timer_irq(timer.irq);
}

FpgaBoardRun run_fpga_board(const FpgaBoardConfig& config, const MotionProgram& program,
                            sc_time limit) {
  // The kernel's notes ("simulation stopped by user") are not news here.
  sc_report_handler::set_actions(SC_INFO, SC_DO_NOTHING);
  FpgaBoard board("fpga_board", config, program);
  const auto t0 = std::chrono::steady_clock::now();
  sc_start(limit);
  asan_back_on_main_stack();
  const auto t1 = std::chrono::steady_clock::now();

  FpgaBoardRun r;
  r.host = board.host.report();
  r.samples = board.host.trace();
  r.fpga_status = board.fpga.dp_status();
  r.fpga_error = board.fpga.dp_error();
  r.cycles = board.fpga.cycles();
  r.evaluated_cycles = board.fpga.evaluated_cycles();
  r.fpga_accesses = board.fpga.accesses();
  r.fpga_busy_stalls = board.fpga.busy_stalls();
  r.fpga_bus_digest = board.fpga.bus_digest();
  r.short_holds = board.dpram.stats(Idt7024::kRight).short_holds;
  r.ordering_violations = board.dpram.ordering_violations();
  r.timer_ticks = board.timer.expiries();
  r.lost_timer_interrupts = board.fpga.lost_timer_pulses();
  r.simulated_seconds = sc_time_stamp().to_seconds();
  r.host_seconds = std::chrono::duration<double>(t1 - t0).count();
  return r;
}

}  // namespace bdda::sc
