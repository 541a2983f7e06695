// The FPGA variant in the DSP's place: rtl/fpga/bdda_board_top.v (bdda_top + DPRAM protocol
// engine + asynchronous-SRAM port controller), verilated as C++ and wrapped in this SC_MODULE.
//
// The SRAM port's pins become TLM transactions on the IDT7024's right port: when CE or SEM goes
// low, one b_transport of the word (R/W decides read or write) starts at that clock edge and is
// held for the controller's strobe (DpramAccess::hold = kStrobeClocks clocks, DpramAccess::clock =
// the FPGA clock). The BUSY wait the chip reports is played back on the BUSY pin, clock by clock,
// so the controller stretches its cycle exactly as long as the chip held the access; read data
// is on the data pins when the controller latches them.
//
// Speed (temporal decoupling, cosim.md): one SC_THREAD evaluates the model clock by clock ahead
// of SystemC time, up to the next pending board event (the timer pin and INT_R can only change
// at events, so the inputs it samples are exact), and synchronises only at DPRAM accesses and
// those events. While the design reports `idle` (nothing to do until a tick or INT_R) the
// thread sleeps on the two pins and skips the clocks in between.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

namespace bdda::sc {

class FpgaBdda : public sc_core::sc_module {
 public:
  // bdda_board_top's STROBE parameter as verilated (testbench/CMakeLists.txt: the default, 2).
  static constexpr unsigned kStrobeClocks = 2;

  tlm_utils::simple_initiator_socket<FpgaBdda> socket;  // to the IDT7024's right port
  sc_core::sc_in<bool> timer_irq;                       // the board timer, asserted = true
  sc_core::sc_in<bool> int_r;                           // the DPRAM's INT_R, asserted = true

  // clock: the FPGA clock period (50 MHz: 20 ns); clock * kStrobeClocks must cover the DPRAM's
  // access time (checked against the chip's short-hold count by the tests).
  // skip_idle = false evaluates every clock (for checking that skipping changes nothing).
  // fst_path: FST waves of every signal of the design (empty: none); the clocks skipped while
  // idle hold their values. Open with `gtkwave FILE waves/fpga_board.gtkw`.
  FpgaBdda(sc_core::sc_module_name name, sc_core::sc_time clock, bool skip_idle = true,
           const std::string& fst_path = "");
  ~FpgaBdda() override;

  sc_core::sc_time clock() const { return clock_; }
  uint64_t cycles() const { return cycles_; }               // FPGA clocks, skipped ones included
  uint64_t evaluated_cycles() const { return evaluated_; }  // clocks the model was evaluated
  uint64_t accesses() const { return accesses_; }           // DPRAM bus cycles
  uint64_t busy_stalls() const { return busy_stalls_; }     // of them stretched by BUSY
  // Pulses on timer_irq during which no evaluated clock edge saw the pin asserted: the design's
  // synchroniser never saw them, so their ticks are lost.
  uint64_t lost_timer_pulses() const { return lost_timer_pulses_; }
  // A digest of every bus cycle (start clock, address, direction, data): equal digests, equal
  // pin activity on the DPRAM port.
  uint64_t bus_digest() const { return bus_digest_; }
  uint16_t dp_status() const;   // the engine's DP_STATUS
  uint16_t dp_error() const;    // the engine's DP_ERROR
  uint8_t core_status() const;  // bdda_top's status word

 private:
  struct Model;

  void run();
  void edge();
  void bus_cycle();
  void sleep_while_idle();
  void sample_inputs();
  void watch_timer();
  sc_core::sc_time edge_time(uint64_t n) const;  // time of rising edge n

  sc_core::sc_time clock_;
  bool skip_idle_;
  std::unique_ptr<Model> model_;
  uint64_t cycles_ = 0;
  uint64_t evaluated_ = 0;
  uint64_t accesses_ = 0;
  uint64_t busy_stalls_ = 0;
  uint64_t bus_digest_ = 14695981039346656037ull;
  unsigned busy_left_ = 0;  // clocks the BUSY pin stays asserted
  bool timer_in_ = false;   // pin values the model was last given
  bool int_r_in_ = false;
  // Last rise of timer_irq, and last time the model was given it asserted (lost_timer_pulses).
  sc_core::sc_time timer_rose_at_;
  sc_core::sc_time timer_seen_at_;
  uint64_t lost_timer_pulses_ = 0;
};

}  // namespace bdda::sc
