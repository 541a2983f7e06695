#include "timer/interval_timer.h"

#include <string>

#include "bdda/error.h"

namespace bdda::sc {

using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

IntervalTimer::IntervalTimer(sc_core::sc_module_name name, sc_time period, sc_time pulse_width)
    : sc_module(name), irq("irq", false), period_(period), pulse_width_(pulse_width) {
  check(period_, pulse_width_);
  next_ = period_;
  SC_HAS_PROCESS(IntervalTimer);
  // One process drives irq (a signal has one driver).
  SC_METHOD(update);
  sensitive << expire_due_ << release_due_;
  dont_initialize();
}

void IntervalTimer::check(sc_time period, sc_time pulse_width) const {
  if (pulse_width <= SC_ZERO_TIME || period <= pulse_width) {
    throw ValidationError(std::string(name()) + ": need 0 < pulse width (" +
                          pulse_width.to_string() + ") < period (" + period.to_string() + ")");
  }
}

void IntervalTimer::start_of_simulation() {
  running_ = true;
  if (enabled_) expire_due_.notify(next_ - sc_core::sc_time_stamp());
}

void IntervalTimer::set_period(sc_time period) {
  check(period, pulse_width_);
  period_ = period;
}

void IntervalTimer::schedule_from_now() {
  next_ = sc_core::sc_time_stamp() + period_;
  if (running_) {
    expire_due_.cancel();
    expire_due_.notify(period_);
  }
}

void IntervalTimer::restart() {
  if (enabled_) schedule_from_now();
}

void IntervalTimer::set_enabled(bool enabled) {
  if (enabled == enabled_) return;
  enabled_ = enabled;
  if (enabled_) {
    schedule_from_now();
  } else if (running_) {
    expire_due_.cancel();
  }
}

void IntervalTimer::expire() {
  if (!enabled_) return;
  ++expiries_;
  irq.write(true);
  expired_.notify();
  release_due_.notify(pulse_width_);
  next_ = sc_core::sc_time_stamp() + period_;
  expire_due_.notify(period_);
}

void IntervalTimer::update() {
  // A restart can land an expiry on the end of the previous pulse: release first, then expire.
  if (release_due_.triggered()) irq.write(false);
  if (expire_due_.triggered()) expire();
}

void IntervalTimer::trace(sc_core::sc_trace_file* tf) const {
  sc_core::sc_trace(tf, irq, irq.name());
}

}  // namespace bdda::sc
