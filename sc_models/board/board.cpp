#include "board/board.h"

#include <string>

#include "bdda/error.h"

namespace bdda::sc {

namespace {
std::string text(const sc_core::sc_time& t) {
  return t.to_string();
}

const BoardConfig& checked(const BoardConfig& c) {
  if (c.timer_irq > 2 || c.mailbox_irq > 2 || c.timer_irq == c.mailbox_irq) {
    throw ValidationError(
        "board: the timer and the mailbox need two different IRQ pins 0..2, got " +
        std::to_string(c.timer_irq) + " and " + std::to_string(c.mailbox_irq));
  }
  return c;
}
}  // namespace

sc_core::sc_time timer_pulse(const BoardConfig& c) {
  const sc_core::sc_time pulse =
      c.timer_pulse == sc_core::SC_ZERO_TIME ? c.dsp_clock * kTimerPulseClocks : c.timer_pulse;
  if (pulse < c.dsp_clock * kTimerPulseMinClocks)
    throw ValidationError("board: the timer pulse (" + text(pulse) + ") is shorter than " +
                          std::to_string(kTimerPulseMinClocks) + " DSP clock periods (" +
                          text(c.dsp_clock * kTimerPulseMinClocks) +
                          "): the IRQ2 pin synchroniser could miss it (docs/sharc-timing.md)");
  if (pulse >= c.timer_period)
    throw ValidationError("board: the timer pulse (" + text(pulse) +
                          ") is not shorter than the timer period (" + text(c.timer_period) + ")" +
                          (c.timer_pulse == sc_core::SC_ZERO_TIME
                               ? ": at " + std::to_string(kTimerPulseClocks) +
                                     " DSP clock periods the DSP clock is too slow for the timer"
                               : std::string()));
  return pulse;
}

Board::Board(sc_core::sc_module_name name, const BoardConfig& config, const MotionProgram& program,
             const sharc::Image& firmware)
    : sc_module(name),
      timer("timer", checked(config).timer_period, timer_pulse(config)),
      dpram("dpram", config.dpram_access),
      bus("bus"),
      dsp("dsp", config.dsp_clock, config.quantum_cycles),
      host("host", config.host, program) {
  dsp.core().set_timing(config.timing);
  host.socket.bind(dpram.left);
  host.int_l(dpram.int_l);
  dsp.ext.bind(bus.dsp);
  bus.dpram.bind(dpram.right);
  for (unsigned pin = 0; pin < 3; ++pin) {
    if (pin == config.timer_irq) {
      dsp.irq[pin](timer.irq);
    } else if (pin == config.mailbox_irq) {
      dsp.irq[pin](dpram.int_r);
    } else {
      dsp.irq[pin](tied_inactive_);
    }
  }
  dsp.load(firmware);
  SC_HAS_PROCESS(Board);
  SC_METHOD(dsp_stopped);
  sensitive << dsp.stopped_event();
  dont_initialize();
}

void Board::dsp_stopped() {
  sc_core::sc_stop();
}

void Board::trace(sc_core::sc_trace_file* tf) {
  timer.trace(tf);
  dpram.trace(tf);
  dsp.trace(tf);
  host.trace(tf);
}

}  // namespace bdda::sc
