// The host, the IDT7024, the timer and the C++ fake DSP wired like the board (without the ISS).
#pragma once

#include <systemc>

#include "fake_dsp.h"
#include "host/host.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace bdda::sc::test {

class HostBench : public sc_module {
 public:
  Idt7024 dpram;
  IntervalTimer timer;
  Host host;
  FakeDsp dsp;

  HostBench(sc_module_name name, const HostConfig& hc, const MotionProgram& program,
            const FakeDspConfig& dc, sc_time period = sc_time(2, SC_MS))
      : sc_module(name),
        dpram("dpram", sc_time(25, SC_NS)),
        timer("timer", period),
        host("host", hc, program),
        dsp("dsp", dc) {
    host.socket.bind(dpram.left);
    host.int_l(dpram.int_l);
    dsp.socket.bind(dpram.right);
    dsp.tick(timer.irq);
    dsp.int_r(dpram.int_r);
  }

  void trace(sc_trace_file* tf) {
    timer.trace(tf);
    dpram.trace(tf);
    host.trace(tf);
  }
};

}  // namespace bdda::sc::test
