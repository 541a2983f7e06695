// The board top (issue #5): ADSP-21062, its external-port decoder, the IDT7024 dual-port RAM,
// the 2 ms interval timer and the host PC, wired from a BoardConfig.
//
//   host.socket -> dpram.left            dpram.int_l -> host.int_l
//   dsp.ext -> bus.dsp, bus.dpram -> dpram.right
//   timer.irq -> dsp.irq[timer_irq] (edge)    dpram.int_r -> dsp.irq[mailbox_irq] (level)
//   the third IRQ pin is tied inactive.
// The simulation stops when the host has finished (HostConfig::stop_simulation) or when the
// DSP stops on an error.
#pragma once

#include <systemc>

#include "adsp21062/adsp21062.h"
#include "bdda/sharc/image.h"
#include "board/board_config.h"
#include "board/external_bus.h"
#include "host/host.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace bdda::sc {

class Board : public sc_core::sc_module {
 public:
  IntervalTimer timer;
  Idt7024 dpram;
  ExternalBus bus;
  Adsp21062 dsp;
  Host host;

  Board(sc_core::sc_module_name name, const BoardConfig& config, const MotionProgram& program,
        const sharc::Image& firmware);

  // VCD: IRQ pins, INT_L/INT_R, BUSY, the DSP state and PC, ring occupancies, sample words.
  void trace(sc_core::sc_trace_file* tf);

 private:
  void dsp_stopped();

  sc_core::sc_signal<bool> tied_inactive_{"tied_inactive", false};
};

}  // namespace bdda::sc
