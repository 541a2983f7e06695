// The board's external interval timer: it fires the DSP's sampling interrupt every period
// (default 2 ms = 80,000 cycles of a 40 MHz ADSP-21062, board.md §B.1).
//
// Output `irq` is active HIGH in the model (asserted = true); the SHARC pin it drives is active
// low, the DSP model takes asserted = true. Each expiry asserts irq for `pulse_width` (default
// 100 ns = 4 DSP cycles at 40 MHz: long enough for an edge-sensitive IRQ input, see board.md
// §B.4, and far shorter than any period). Expiry k (k = 1, 2, ...) is at start + k * period, so
// the first interrupt comes one full period after the start, like a counter loaded at reset.
//
// Programming, like a reloading down-counter: set_period() takes effect at the next reload (the
// expiry already scheduled stays); restart() reloads now; set_enabled(false) stops the count,
// set_enabled(true) restarts it. The timer wakes the kernel twice per period, nothing more.
#pragma once

#include <cstdint>

#include <systemc>

namespace bdda::sc {

class IntervalTimer : public sc_core::sc_module {
 public:
  sc_core::sc_signal<bool> irq;

  explicit IntervalTimer(sc_core::sc_module_name name,
                         sc_core::sc_time period = sc_core::sc_time(2, sc_core::SC_MS),
                         sc_core::sc_time pulse_width = sc_core::sc_time(100, sc_core::SC_NS));

  void set_period(sc_core::sc_time period);
  void restart();
  void set_enabled(bool enabled);

  sc_core::sc_time period() const { return period_; }
  sc_core::sc_time pulse_width() const { return pulse_width_; }
  bool enabled() const { return enabled_; }
  uint64_t expiries() const { return expiries_; }
  // Time of the next expiry (meaningful while enabled).
  sc_core::sc_time next_expiry() const { return next_; }
  // Notified at each expiry, at the same time irq is asserted.
  const sc_core::sc_event& expiry_event() const { return expired_; }

  void trace(sc_core::sc_trace_file* tf) const;

 private:
  void start_of_simulation() override;
  void check(sc_core::sc_time period, sc_core::sc_time pulse_width) const;
  void schedule_from_now();
  void update();
  void expire();

  sc_core::sc_time period_;
  sc_core::sc_time pulse_width_;
  sc_core::sc_time next_;
  bool enabled_ = true;
  bool running_ = false;  // simulation started: events may be notified
  uint64_t expiries_ = 0;
  sc_core::sc_event expire_due_;
  sc_core::sc_event release_due_;
  sc_core::sc_event expired_;
};

}  // namespace bdda::sc
