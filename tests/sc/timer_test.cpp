// The board's interval timer, measured in cycles of a 40 MHz ADSP-21062 (25 ns, board.md §B.1:
// a 2 ms tick is 80,000 core cycles).
#include <gtest/gtest.h>

#include <functional>
#include <utility>
#include <vector>

#include <systemc>

#include "bdda/error.h"
#include "timer/interval_timer.h"

namespace bdda::sc::test {
namespace {

using namespace sc_core;
const sc_time kDspCycle(25, SC_NS);  // 40 MHz

// Records the irq edges in whole DSP cycles; the script runs in a thread next to the timer.
class TimerBench : public sc_module {
 public:
  IntervalTimer timer;
  std::vector<std::pair<uint64_t, bool>> edges;  // (cycle, level)
  std::function<void(TimerBench&)> script;

  TimerBench(sc_module_name name, sc_time period, sc_time pulse)
      : sc_module(name), timer("timer", period, pulse) {
    SC_HAS_PROCESS(TimerBench);
    SC_METHOD(monitor);
    sensitive << timer.irq;
    dont_initialize();
    SC_THREAD(run);
  }
  std::vector<uint64_t> rising() const {
    std::vector<uint64_t> r;
    for (const auto& [cycle, level] : edges) {
      if (level) r.push_back(cycle);
    }
    return r;
  }

 private:
  void monitor() {
    const sc_time now = sc_time_stamp();
    // Every edge must fall on a DSP clock boundary for these periods.
    EXPECT_EQ(now.value() % kDspCycle.value(), 0u) << now;
    edges.emplace_back(now.value() / kDspCycle.value(), timer.irq.read());
  }
  void run() {
    if (script) script(*this);
  }
};

TEST(IntervalTimer, DefaultPeriodIs80000DspCyclesWithA4CyclePulse) {
  TimerBench b("b", sc_time(2, SC_MS), sc_time(100, SC_NS));
  sc_start(sc_time(10, SC_MS) + sc_time(1, SC_US));
  const std::vector<std::pair<uint64_t, bool>> expected{
      {80000, true},   {80004, false}, {160000, true},  {160004, false}, {240000, true},
      {240004, false}, {320000, true}, {320004, false}, {400000, true},  {400004, false}};
  EXPECT_EQ(b.edges, expected);
  EXPECT_EQ(b.timer.expiries(), 5u);
  EXPECT_EQ(b.timer.next_expiry(), sc_time(12, SC_MS));
}

TEST(IntervalTimer, DefaultsAreTwoMillisecondsAndAHundredNanoseconds) {
  IntervalTimer t("t");
  EXPECT_EQ(t.period(), sc_time(2, SC_MS));
  EXPECT_EQ(t.pulse_width(), sc_time(100, SC_NS));
}

TEST(IntervalTimer, NewPeriodTakesEffectAtTheNextReload) {
  TimerBench b("b", sc_time(2, SC_MS), sc_time(100, SC_NS));
  b.script = [](TimerBench& b) {
    wait(sc_time(3, SC_MS));
    b.timer.set_period(sc_time(1, SC_MS));  // the expiry at 4 ms stays, then every 1 ms
  };
  sc_start(sc_time(6500, SC_US));
  const std::vector<uint64_t> expected{80000, 160000, 200000, 240000};
  EXPECT_EQ(b.rising(), expected);
}

TEST(IntervalTimer, RestartReloadsNowAndDisableStops) {
  TimerBench b("b", sc_time(2, SC_MS), sc_time(100, SC_NS));
  b.script = [](TimerBench& b) {
    wait(sc_time(2500, SC_US));
    b.timer.restart();  // next expiry 4.5 ms
    wait(sc_time(3, SC_MS));
    b.timer.set_enabled(false);  // at 5.5 ms: nothing more
    wait(sc_time(5, SC_MS));
    b.timer.set_enabled(true);  // at 10.5 ms: next at 12.5 ms
  };
  sc_start(sc_time(13, SC_MS));
  const std::vector<uint64_t> expected{80000, 180000, 500000};
  EXPECT_EQ(b.rising(), expected);
}

TEST(IntervalTimer, ExpiryEventCoincidesWithTheRisingEdge) {
  TimerBench b("b", sc_time(1, SC_MS), sc_time(50, SC_NS));
  std::vector<sc_time> events;
  b.script = [&](TimerBench& b) {
    for (int i = 0; i < 3; ++i) {
      wait(b.timer.expiry_event());
      events.push_back(sc_time_stamp());
    }
  };
  sc_start(sc_time(4, SC_MS));
  const std::vector<sc_time> expected{sc_time(1, SC_MS), sc_time(2, SC_MS), sc_time(3, SC_MS)};
  EXPECT_EQ(events, expected);
}

TEST(IntervalTimer, RejectsAPulseNotShorterThanThePeriod) {
  EXPECT_THROW(IntervalTimer("t", sc_time(100, SC_NS), sc_time(100, SC_NS)), bdda::ValidationError);
  EXPECT_THROW(IntervalTimer("u", sc_time(1, SC_MS), SC_ZERO_TIME), bdda::ValidationError);
}

}  // namespace
}  // namespace bdda::sc::test
