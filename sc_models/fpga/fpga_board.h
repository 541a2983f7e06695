// The FPGA board variant (issue #7): the host PC, the IDT7024, the 2 ms interval timer and the
// FPGA (FpgaBdda) in the DSP's place, driven by the same host and DPRAM protocol as the DSP board.
//
//   host.socket -> dpram.left        dpram.int_l -> host.int_l
//   fpga.socket -> dpram.right       dpram.int_r -> fpga.int_r      timer.irq -> fpga.timer_irq
// The FPGA sits on the right port directly: its SRAM controller drives the chip's own address
// lines, so there is no DSP address decoder. The simulation stops when the host has finished.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "fpga/fpga_bdda.h"
#include "host/host.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace bdda::sc {

inline constexpr unsigned kFpgaTimerPulseClocks = 4;     // default pulse, in FPGA clock periods
inline constexpr unsigned kFpgaTimerPulseMinClocks = 2;  // shortest pulse the board accepts

struct FpgaBoardConfig {
  sc_core::sc_time fpga_clock{20, sc_core::SC_NS};   // 50 MHz
  sc_core::sc_time timer_period{2, sc_core::SC_MS};  // the paper's sampling period
  // The timer's pulse on timer_n. Zero (default): 4 FPGA clock periods (80 ns at 50 MHz), as on
  // the DSP board (board_config.h): bdda_board_top samples the pin on the clock through a
  // synchroniser, and a fixed 100 ns pulse falls between two edges of a clock slower than
  // 10 MHz (issue 18: --fpga 2 and 5 MHz stalled). A pulse shorter than 2 clock periods is
  // refused.
  sc_core::sc_time timer_pulse;
  sc_core::sc_time dpram_access{25, sc_core::SC_NS};  // IDT7024S25 / L25
  HostConfig host;
  bool skip_idle = true;  // skip the FPGA's idle clocks (false: evaluate every one)
  std::string fst_file;   // FST waves of the FPGA (empty: none)
};

// The pulse the timer drives: config.timer_pulse, or kFpgaTimerPulseClocks FPGA clock periods.
// Throws ValidationError when it is shorter than kFpgaTimerPulseMinClocks periods or not shorter
// than the timer period.
sc_core::sc_time timer_pulse(const FpgaBoardConfig& config);

class FpgaBoard : public sc_core::sc_module {
 public:
  IntervalTimer timer;
  Idt7024 dpram;
  FpgaBdda fpga;
  Host host;

  FpgaBoard(sc_core::sc_module_name name, const FpgaBoardConfig& config,
            const MotionProgram& program);
};

struct FpgaBoardRun {
  HostReport host;                  // how the host stopped; the FPGA's final status words
  std::vector<HostSample> samples;  // the host's trace
  uint16_t fpga_status = 0;         // DP_STATUS and DP_ERROR as the engine holds them
  uint16_t fpga_error = 0;
  uint64_t cycles = 0;            // FPGA clocks simulated (skipped idle clocks included)
  uint64_t evaluated_cycles = 0;  // of them evaluated
  uint64_t fpga_accesses = 0;     // DPRAM bus cycles of the FPGA
  uint64_t fpga_busy_stalls = 0;  // of them stretched by BUSY
  uint64_t fpga_bus_digest = 0;   // FpgaBdda::bus_digest()
  uint64_t short_holds = 0;       // right-port accesses shorter than the chip's access time (0)
  uint64_t ordering_violations = 0;
  uint64_t timer_ticks = 0;
  uint64_t lost_timer_interrupts = 0;  // timer pulses no FPGA clock edge saw (FpgaBdda)
  double simulated_seconds = 0;
  double host_seconds = 0;  // wall-clock time of the simulation
};

// Elaborates the FPGA board, simulates until the host is done or `limit` (one elaboration per
// process: call once).
FpgaBoardRun run_fpga_board(const FpgaBoardConfig& config, const MotionProgram& program,
                            sc_core::sc_time limit);

}  // namespace bdda::sc
