// The ADSP-21062 module with small test firmware (tests/sc/firmware/, assembled at build time):
// interrupts taken at their cycle, IDLE left on each tick, FLAG output, a DPRAM echo through the
// real decoder and IDT7024, and errors. Expected cycles are derived by hand from the timing
// rules in sc_models/adsp21062/core/timing.h (pin synchroniser 1, interrupt entry 2, RTI 3).
#include <gtest/gtest.h>

#include "bdda/sharc/assembler.h"
#include "dpram_protocol.h"
#include "dsp_bench.h"

namespace bdda::sc::test {
namespace {

const sc_time kCycle(25, SC_NS);
const sc_time kPeriod(100, SC_US);  // 4000 cycles

TEST(Adsp21062, TimerInterruptsAreTakenAtTheirCycleWhileMainComputes) {
  TimerBench b("b", test_firmware("test_irq_count"), kPeriod);
  sc_start(sc_time(1050, SC_US));
  const auto writes = b.memory.writes_to(0x400100);
  ASSERT_EQ(writes.size(), 10u);
  for (size_t k = 0; k < writes.size(); ++k) {
    EXPECT_EQ(writes[k].value, k + 1);
    // Pin at P; latched 1 cycle later at an instruction boundary (MAIN: 1-cycle instructions);
    // entry 2 cycles; ISR: R8 = R8 + 1 (1 cycle), then the store: P + 4 cycles.
    EXPECT_EQ(writes[k].at, kPeriod * double(k + 1) + kCycle * 4.0) << "tick " << k + 1;
  }
  // The core ran every cycle, and ahead of the kernel up to the next board event: the tick at
  // 1.1 ms (44000 cycles), never past it.
  EXPECT_EQ(b.dsp.cycles(), 44000u);
  EXPECT_GT(b.dsp.instructions(), 40000u);
  EXPECT_FALSE(b.dsp.halted());
}

TEST(Adsp21062, IdleIsLeftOnEachTickWithoutSteppingCycles) {
  TimerBench b("b", test_firmware("test_idle_tick"), kPeriod);
  sc_start(sc_time(550, SC_US));
  const auto writes = b.memory.writes_to(0x400100);
  ASSERT_EQ(writes.size(), 5u);
  for (size_t k = 0; k < writes.size(); ++k) {
    EXPECT_EQ(writes[k].value, k + 1);
    // Pin at P, latched at P + 1, entry 2, RTI 3 (1 + branch abort 2), R0 = R0 + 1 (1): the
    // store after IDLE starts at P + 7 cycles.
    EXPECT_EQ(writes[k].at, kPeriod * double(k + 1) + kCycle * 7.0) << "tick " << k + 1;
  }
  EXPECT_EQ(b.dsp.dsp_state(), DspState::idle);
  // IDLE costs nothing: a few instructions per tick, a few slices per tick.
  EXPECT_LT(b.dsp.instructions(), 10u + 5 * 8);
  EXPECT_LT(b.dsp.slices(), 5u * 6);
  // Simulated time still counts: 550 us = 22000 cycles (the last sleep included).
  EXPECT_GE(b.dsp.cycles(), 5 * 4000u);
  // FLAG0 is an output, toggled once per tick: 5 toggles leave it high.
  EXPECT_TRUE(b.dsp.flag_out[0].read());
  EXPECT_FALSE(b.dsp.flag_out[1].read());
}

TEST(Adsp21062, DpramEchoThroughTheDecoderAndTheIdt7024) {
  DpramBench b("b", test_firmware("test_dpram_echo"));
  bool done = false;
  std::vector<uint16_t> out, count;
  b.script = [&](DpramBench& h) {
    wait(sc_time(10, SC_US));  // the DSP boots and sleeps
    for (uint16_t n = 1; n <= 5; ++n) {
      h.access(true, 0x100, static_cast<uint16_t>(1000 * n));
      h.access(true, DP_MBOX_TO_DSP, n);  // INT_R -> IRQ1 (level)
      if (!h.dpram.int_l.read()) wait(h.dpram.int_l.posedge_event());
      EXPECT_EQ(h.access(false, DP_MBOX_TO_HOST, 0), n);  // clears INT_L
      out.push_back(h.access(false, 0x101, 0));
      count.push_back(h.access(false, 0x102, 0));
      EXPECT_FALSE(h.dpram.int_r.read());  // the DSP's read of its mailbox cleared INT_R
      wait(sc_time(20, SC_US));
    }
    done = true;
    sc_stop();
  };
  sc_start(sc_time(10, SC_MS));
  ASSERT_TRUE(done);
  for (uint16_t n = 1; n <= 5; ++n) {
    EXPECT_EQ(out[n - 1], 1000 * n + n);
    // Level-sensitive IRQ1: INT_R was cleared before RTI, so each command ran the ISR once.
    EXPECT_EQ(count[n - 1], n);
  }
  EXPECT_EQ(b.dpram.ordering_violations(), 0u);
  EXPECT_FALSE(b.dsp.halted());
}

TEST(Adsp21062, BusyIgnoredByTheWaitModeIsCounted) {
  // WAIT bank 0 = mode 01 (internal wait states only), 1 wait state: 2-cycle reads that do not
  // wait for ACK. Every read inside the host's 1 us window collides and ends early.
  const auto image = sharc::assemble(R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;
        NOP; JUMP start; NOP; NOP;
.ENDSEG;
.SEGMENT/PM seg_pmco;
start:  R1 = 0x21AD6B45;
        DM(0x02) = R1;
        LCNTR = 60, DO reads UNTIL LCE;
reads:      R0 = DM(0x400200);
        IDLE;
.ENDSEG;
)")
                         .image;
  DpramBench b("b", image);
  b.script = [](DpramBench& h) {
    wait(sc_time(1, SC_US));
    h.access(false, 0x200, 0);
  };
  sc_start(sc_time(1, SC_MS));
  EXPECT_FALSE(b.dsp.halted());
  EXPECT_GE(b.dsp.busy_stalls(), 15u);  // reads every 2 cycles over a 40-cycle window
  EXPECT_EQ(b.dsp.busy_unheld(), b.dsp.busy_stalls());
}

TEST(Adsp21062, FlagInputIsSeenByTheFirmware) {
  // MAIN spins on FLAG0_IN (an input after reset: MODE2.FLG0O = 0), then stores 1 to word 0x100.
  const auto image = sharc::assemble(R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;
        NOP; JUMP start; NOP; NOP;
.ENDSEG;
.SEGMENT/PM seg_pmco;
start:  IF NOT FLAG0_IN JUMP start;
        R0 = 1;
        DM(0x400100) = R0;
        IDLE;
.ENDSEG;
)")
                         .image;
  DpramBench b("b", image);
  uint16_t before = 0xFFFF, after = 0xFFFF;
  b.script = [&](DpramBench& h) {
    wait(sc_time(9, SC_US));
    before = h.access(false, 0x100, 0);  // 9..10 us
    h.dsp.flag_in[0].write(true);        // at 10 us
    wait(sc_time(1, SC_US));             // 40 cycles: the loop (3 cycles) sees it, R0, store
    after = h.access(false, 0x100, 0);
  };
  sc_start(sc_time(100, SC_US));
  EXPECT_EQ(before, 0u);
  EXPECT_EQ(after, 1u);
  EXPECT_EQ(b.dsp.dsp_state(), DspState::idle);
}

TEST(Adsp21062, AccessWithoutADeviceStopsTheDsp) {
  const auto image = sharc::assemble(R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;
        NOP; JUMP start; NOP; NOP;
.ENDSEG;
.SEGMENT/PM seg_pmco;
start:  R0 = DM(0x500000);
        IDLE;
.ENDSEG;
)")
                         .image;
  DpramBench b("b", image);
  sc_start(sc_time(1, SC_MS));
  EXPECT_TRUE(b.dsp.halted());
  EXPECT_NE(b.dsp.error().find("no device"), std::string::npos) << b.dsp.error();
  EXPECT_EQ(b.dsp.dsp_state(), DspState::halted);
}

TEST(Adsp21062, BusyWaitOfALostArbitrationCostsItsCycles) {
  // The host reads word 0x200 for 1 us from t = 1 us; the DSP reads the same word in a tight
  // sequence from its boot. With the reset WAIT (bank 0: mode 10 = both, 6 wait states) an access
  // holds 7 cycles; a read that collides waits for the host's window and takes that much longer.
  const auto image = sharc::assemble(R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;
        NOP; JUMP start; NOP; NOP;
.ENDSEG;
.SEGMENT/PM seg_pmco;
start:  LCNTR = 20, DO reads UNTIL LCE;
reads:      R0 = DM(0x400200);
        IDLE;
.ENDSEG;
)")
                         .image;
  DpramBench b("b", image);
  b.script = [](DpramBench& h) {
    wait(sc_time(1, SC_US));
    h.access(false, 0x200, 0);
  };
  sc_start(sc_time(1, SC_MS));
  EXPECT_FALSE(b.dsp.halted());
  EXPECT_EQ(b.dsp.busy_stalls(), 1u);
  EXPECT_EQ(b.dpram.stats(Idt7024::kRight).busy_waits, 1u);
  EXPECT_EQ(b.dpram.ordering_violations(), 0u);
  // Reads start at cycles 5 + 7i (NOP, JUMP 3 cycles, LCNTR = 20, DO ... as one instruction):
  // read 5 starts at cycle 40 = 1 us, together with the host's. The slice ended at the host's
  // event, so the host's access was presented first and holds the word 40..80; the DSP's waits
  // for that window: 40 cycles, and the host never waits.
  EXPECT_EQ(b.dpram.stats(Idt7024::kRight).busy_time, kCycle * 40.0);
  EXPECT_EQ(b.dpram.stats(Idt7024::kLeft).busy_waits, 0u);
  EXPECT_EQ(b.dsp.busy_unheld(), 0u);  // mode 10 waits for ACK
}

}  // namespace
}  // namespace bdda::sc::test
