// IDT7024 model alone. Expected values come from the datasheet rules in
// the IDT7024 data sheet's rules as restated in docs/dpram-protocol.md (Semaphores, Mailboxes and
// interrupts, Timing notes) and hand timing.
#include <gtest/gtest.h>

#include "bdda/error.h"
#include "idt7024_bench.h"

namespace bdda::sc::test {
namespace {

constexpr auto L = Idt7024::kLeft;
constexpr auto R = Idt7024::kRight;
using tlm::TLM_READ_COMMAND;
using tlm::TLM_WRITE_COMMAND;

AccessSpec at(double offset_ns, double hold_ns = 0, double clock_ns = 0) {
  AccessSpec s;
  s.offset = ns(offset_ns);
  s.hold = ns(hold_ns);
  s.clock = ns(clock_ns);
  return s;
}

TEST(Idt7024Ram, WordWrittenOnOnePortIsReadOnTheOther) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    EXPECT_EQ(b.write(L, 5, 0x1234).status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.read(R, 5, at(100)).data, 0x1234);
    EXPECT_EQ(b.write(R, 0xFFD, 0xBEEF, at(200)).status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.read(L, 0xFFD, at(300)).data, 0xBEEF);
  };
  sc_start();
  EXPECT_EQ(b.dpram.peek(5), 0x1234);
}

TEST(Idt7024Ram, AccessCostsTheSpeedGrade) {
  Idt7024Bench b("b", ns(35));
  b.script = [](Idt7024Bench& b) {
    EXPECT_EQ(b.write(L, 1, 7).delay, ns(35));
    EXPECT_EQ(b.read(R, 1, at(40)).delay, ns(40 + 35));
    // An initiator that holds its cycle longer (a DSP with wait states) is charged its hold.
    EXPECT_EQ(b.read(R, 1, at(100, 75)).delay, ns(175));
  };
  sc_start();
}

// A 40 MHz SHARC access with w wait states holds the bus (1 + w) cycles of 25 ns; the chip
// charges exactly that, and a BUSY stall adds whole cycles on top (ACK sampled per cycle).
TEST(Idt7024Ram, DspAccessCostsOnePlusWaitStatesCycles) {
  Idt7024Bench b("b", ns(35));
  b.script = [](Idt7024Bench& b) {
    for (unsigned w = 0; w <= 7; ++w) {
      const double start = 1000.0 * w;
      const AccessResult r = b.read(R, 100 + w, at(start, 25.0 * (1 + w), 25));
      EXPECT_EQ(r.delay, ns(start + 25.0 * (1 + w))) << w << " wait states";
      EXPECT_EQ(r.busy_wait, SC_ZERO_TIME);
    }
    // The host holds word 200 from 10,000 to 10,130 ns; the DSP (2 wait states) starts at
    // 10,040 ns: BUSY for 90 ns = 4 cycles (100 ns), then its 3 cycles.
    b.write(L, 200, 1, at(10000, 130));
    const AccessResult r = b.read(R, 200, at(10040, 75, 25));
    EXPECT_EQ(r.busy_wait, ns(100));
    EXPECT_EQ(r.delay, ns(10040 + 100 + 75));
  };
  sc_start();
  EXPECT_EQ(b.dpram.stats(R).short_holds, 1u);  // only 0 wait states: 25 ns < tAA = 35 ns
}

TEST(Idt7024Ram, ShortHoldIsCounted) {
  Idt7024Bench b("b", ns(25));
  b.script = [](Idt7024Bench& b) {
    b.read(R, 1, at(0, 20));  // 20 ns < tAA = 25 ns: data not yet valid on a real chip
    b.read(R, 1, at(100, 25));
  };
  sc_start();
  EXPECT_EQ(b.dpram.stats(R).short_holds, 1u);
  EXPECT_EQ(b.dpram.stats(R).accesses, 2u);
}

TEST(Idt7024Ram, ByteEnablesSelectUpperAndLowerByte) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    b.write(L, 9, 0xAABB);
    AccessSpec ub_only = at(100);
    ub_only.byte_enables = {0x00, 0xFF};  // lane 0 = LB off, lane 1 = UB on
    b.write(L, 9, 0xCC11, ub_only);
    EXPECT_EQ(b.dpram.peek(9), 0xCCBB);
    AccessSpec lb_only = at(200);
    lb_only.byte_enables = {0xFF, 0x00};
    b.write(R, 9, 0x22DD, lb_only);
    EXPECT_EQ(b.dpram.peek(9), 0xCCDD);
    // A byte access (length 1): the odd byte address is the upper byte.
    AccessSpec byte = at(300);
    byte.length = 1;
    b.access(R, TLM_WRITE_COMMAND, 2 * 9 + 1, 0x0077, byte);
    EXPECT_EQ(b.dpram.peek(9), 0x77DD);
    byte.offset = ns(400);
    EXPECT_EQ(b.access(L, TLM_READ_COMMAND, 2 * 9, 0, byte).data, 0xDD);
    byte.offset = ns(500);
    EXPECT_EQ(b.access(L, TLM_READ_COMMAND, 2 * 9 + 1, 0, byte).data, 0x77);
    // A word read with only UB enabled leaves the lower byte of the buffer alone.
    AccessSpec ub_read = at(600);
    ub_read.byte_enables = {0x00, 0xFF};
    EXPECT_EQ(b.access(L, TLM_READ_COMMAND, 2 * 9, 0x0055, ub_read).data, 0x7755);
  };
  sc_start();
}

TEST(Idt7024Ram, RejectsBadAccesses) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    AccessSpec four;
    four.length = 4;
    EXPECT_EQ(b.access(L, TLM_READ_COMMAND, 0, 0, four).status, tlm::TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(b.access(L, TLM_READ_COMMAND, 3).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(b.read(R, 0x1008).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(b.read(R, 0x1007).status, tlm::TLM_OK_RESPONSE);  // last semaphore
  };
  sc_start();
}

TEST(Idt7024Ram, RejectsANonPositiveAccessTime) {
  EXPECT_THROW(Idt7024("bad", SC_ZERO_TIME), bdda::ValidationError);
}

TEST(Idt7024Ram, DebugTransportHasNoSideEffects) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    unsigned char data[2] = {0x34, 0x12};
    tlm::tlm_generic_payload tx;
    set_access(tx, TLM_WRITE_COMMAND, 2 * Idt7024::kMailboxLeft, data, 2);
    EXPECT_EQ(b.dsp->transport_dbg(tx), 2u);
    wait(ns(100));
  };
  sc_start();
  EXPECT_EQ(b.dpram.peek(Idt7024::kMailboxLeft), 0x1234);
  EXPECT_TRUE(b.int_l_edges.empty());
}

TEST(Idt7024Mailbox, RightWriteOf0xFFESetsIntLAndOnlyALeftReadClearsIt) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    b.write(L, 0xFFE, 1, at(0));    // the left port writing its own incoming box: no INT
    b.write(R, 0xFFE, 2, at(100));  // asserts INT_L at the end of the write: 125 ns
    b.read(R, 0xFFE, at(200));      // the writer reading back: no clear
    b.write(R, 0xFFE, 3, at(300));  // already set: stays set (no queueing)
    EXPECT_EQ(b.read(L, 0xFFE, at(400)).data, 3);  // clears at 425 ns
    wait(ns(1000));
  };
  sc_start();
  const Edges expected{{ns(125), true}, {ns(425), false}};
  EXPECT_EQ(b.int_l_edges, expected);
  EXPECT_TRUE(b.int_r_edges.empty());
}

TEST(Idt7024Mailbox, LeftWriteOf0xFFFSetsIntRAndOnlyARightReadClearsIt) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    b.write(R, 0xFFF, 1, at(0));
    b.write(L, 0xFFF, 0x0101, at(100, 500));  // ISA-speed write, ends at 600 ns
    b.read(L, 0xFFF, at(700));
    EXPECT_EQ(b.read(R, 0xFFF, at(800, 50)).data, 0x0101);  // clears at 850 ns
    wait(ns(1000));
  };
  sc_start();
  const Edges expected{{ns(600), true}, {ns(850), false}};
  EXPECT_EQ(b.int_r_edges, expected);
  EXPECT_TRUE(b.int_l_edges.empty());
}

// The sequence table of board.md §A.4, value seen by Left / Right after each step.
TEST(Idt7024Semaphore, DatasheetRequestReleaseTakeoverSequence) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    const unsigned sem = Idt7024::kSemaphoreWord + 3;
    double t = 0;
    auto seen = [&](uint16_t left, uint16_t right) {
      EXPECT_EQ(b.read(L, sem, at(t += 50)).data, left) << "at " << t;
      EXPECT_EQ(b.read(R, sem, at(t += 50)).data, right) << "at " << t;
    };
    seen(0xFFFF, 0xFFFF);  // free
    b.write(L, sem, 0, at(t += 50));
    seen(0x0000, 0xFFFF);  // L owns it
    b.write(R, sem, 0, at(t += 50));
    seen(0x0000, 0xFFFF);  // no change, R pending
    b.write(L, sem, 1, at(t += 50));
    seen(0xFFFF, 0x0000);  // R took over
    b.write(L, sem, 0, at(t += 50));
    seen(0xFFFF, 0x0000);  // L pending
    b.write(R, sem, 1, at(t += 50));
    seen(0x0000, 0xFFFF);  // L owns it
    b.write(L, sem, 1, at(t += 50));
    seen(0xFFFF, 0xFFFF);  // free
  };
  sc_start();
}

TEST(Idt7024Semaphore, NonOwnerWritingOneWithdrawsItsRequest) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    const unsigned sem = Idt7024::kSemaphoreWord + 0;
    b.write(L, sem, 0, at(0));
    b.write(R, sem, 0, at(50));   // pending
    b.write(R, sem, 1, at(100));  // withdrawn
    b.write(L, sem, 1, at(150));  // release: nobody waits
    EXPECT_EQ(b.read(L, sem, at(200)).data, 0xFFFF);
    EXPECT_EQ(b.read(R, sem, at(250)).data, 0xFFFF);
  };
  sc_start();
}

TEST(Idt7024Semaphore, OnlyD0IsWrittenAndLatchesAreIndependent) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    const unsigned base = Idt7024::kSemaphoreWord;
    b.write(R, base + 7, 0xFFFE, at(0));   // D0 = 0: request
    b.write(L, base + 6, 0x0001, at(50));  // D0 = 1 from a non-owner: nothing to withdraw
    AccessSpec ub_only = at(100);
    ub_only.byte_enables = {0x00, 0xFF};
    b.write(L, base + 5, 0x0000, ub_only);  // D0 lane disabled: ignored
    EXPECT_EQ(b.read(R, base + 7, at(150)).data, 0x0000);
    EXPECT_EQ(b.read(L, base + 7, at(200)).data, 0xFFFF);
    EXPECT_EQ(b.read(L, base + 6, at(250)).data, 0xFFFF);
    EXPECT_EQ(b.read(L, base + 5, at(300)).data, 0xFFFF);
    for (unsigned n = 0; n < 5; ++n) {
      EXPECT_EQ(b.read(L, base + n, at(350 + 50 * n)).data, 0xFFFF) << n;
    }
  };
  sc_start();
  EXPECT_EQ(b.dpram.semaphore_seen_by(R, 7), 0x0000);
}

// Both sides request in the same instant: exactly one wins (here the request written first);
// the other is pending and takes over on release.
TEST(Idt7024Semaphore, RaceOfTwoRequestsHasOneWinnerAndThePendingOneTakesOver) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    const unsigned sem = Idt7024::kSemaphoreWord + 1;
    b.write(R, sem, 0, at(0));
    b.write(L, sem, 0, at(0));
    EXPECT_EQ(b.read(R, sem, at(50)).data, 0x0000);
    EXPECT_EQ(b.read(L, sem, at(50)).data, 0xFFFF);
    b.write(R, sem, 1, at(100));
    EXPECT_EQ(b.read(L, sem, at(150)).data, 0x0000);
    EXPECT_EQ(b.read(R, sem, at(150)).data, 0xFFFF);
  };
  sc_start();
}

TEST(Idt7024Busy, SameWordInOverlappingWindowsMakesTheLaterPortWait) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    // Host holds word 7 from 0 to 500 ns; the DSP reads it at 100 ns with 50 ns cycles.
    const AccessResult host = b.write(L, 7, 0x5555, at(0, 500));
    EXPECT_EQ(host.busy_wait, SC_ZERO_TIME);
    const AccessResult dsp = b.read(R, 7, at(100, 50));
    EXPECT_EQ(dsp.busy_wait, ns(400));
    EXPECT_EQ(dsp.delay, ns(100 + 400 + 50));
    EXPECT_EQ(dsp.data, 0x5555);  // the loser's read sees the winner's write
    wait(ns(1000));
  };
  sc_start();
  const Edges busy{{ns(100), true}, {ns(500), false}};
  EXPECT_EQ(b.busy_r_edges, busy);
  EXPECT_TRUE(b.busy_l_edges.empty());
  EXPECT_EQ(b.dpram.stats(R).busy_waits, 1u);
  EXPECT_EQ(b.dpram.stats(R).busy_time, ns(400));
  EXPECT_EQ(b.dpram.stats(L).busy_waits, 0u);
}

TEST(Idt7024Busy, WaitIsRoundedUpToTheLosersClock) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    b.read(L, 7, at(0, 110));
    // The DSP (25 ns clock) starts at 50 ns; BUSY ends at 110 ns = 60 ns later, so ACK is seen
    // high after 3 whole cycles (75 ns).
    const AccessResult dsp = b.read(R, 7, at(50, 50, 25));
    EXPECT_EQ(dsp.busy_wait, ns(75));
    EXPECT_EQ(dsp.delay, ns(50 + 75 + 50));
  };
  sc_start();
}

TEST(Idt7024Busy, ReadsCollideTooAndTheLosingWriteLandsLast) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    EXPECT_EQ(b.read(R, 3, at(0, 50)).busy_wait, SC_ZERO_TIME);
    EXPECT_EQ(b.read(L, 3, at(25, 100)).busy_wait, ns(25));  // read/read: arbitration ignores R/W
    b.write(R, 4, 0x1111, at(1000, 100));
    EXPECT_EQ(b.write(L, 4, 0x2222, at(1050, 100)).busy_wait, ns(50));
  };
  sc_start();
  EXPECT_EQ(b.dpram.peek(4), 0x2222);
}

TEST(Idt7024Busy, NoWaitForOtherWordsOrDisjointWindows) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    b.write(L, 10, 1, at(0, 500));
    EXPECT_EQ(b.read(R, 11, at(100, 50)).busy_wait, SC_ZERO_TIME);  // other word
    EXPECT_EQ(b.read(R, 10, at(500, 50)).busy_wait, SC_ZERO_TIME);  // starts as the host ends
    b.write(R, 12, 1, at(1000, 50));
    EXPECT_EQ(b.read(L, 12, at(1050, 50)).busy_wait, SC_ZERO_TIME);
    // Semaphore accesses are outside the array: no BUSY.
    b.write(L, Idt7024::kSemaphoreWord, 0, at(2000, 500));
    EXPECT_EQ(b.read(R, Idt7024::kSemaphoreWord, at(2100, 50)).busy_wait, SC_ZERO_TIME);
  };
  sc_start();
  EXPECT_EQ(b.dpram.stats(L).busy_waits + b.dpram.stats(R).busy_waits, 0u);
  EXPECT_TRUE(b.busy_l_edges.empty());
  EXPECT_TRUE(b.busy_r_edges.empty());
}

// Tie (equal start times): the access presented first wins, in either order.
TEST(Idt7024Busy, TieGoesToTheAccessPresentedFirst) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    EXPECT_EQ(b.read(R, 20, at(0, 50)).busy_wait, SC_ZERO_TIME);
    EXPECT_EQ(b.read(L, 20, at(0, 50)).busy_wait, ns(50));
    EXPECT_EQ(b.read(L, 21, at(1000, 50)).busy_wait, SC_ZERO_TIME);
    EXPECT_EQ(b.read(R, 21, at(1000, 50)).busy_wait, ns(50));
  };
  sc_start();
  EXPECT_EQ(b.dpram.ordering_violations(), 0u);
}

// The DSP runs ahead in its quantum: an access at sc_time_stamp() + offset is arbitrated on
// that true time. The host's later access at an earlier true time overlaps an access that has
// already returned; it waits and is counted as an ordering violation.
TEST(Idt7024Busy, ArbitratesOnAnnotatedTimeAndCountsOutOfOrderPresentation) {
  Idt7024Bench b("b");
  b.script = [](Idt7024Bench& b) {
    // Decoupled DSP at local time 300 ns (simulation time still 0).
    EXPECT_EQ(b.read(R, 30, at(300, 50)).delay, ns(350));
    // The host at true time 200 ns, 500 ns long: it ends after the DSP's window began.
    wait(ns(200));
    const AccessResult host = b.read(L, 30, at(0, 500));
    EXPECT_EQ(host.busy_wait, ns(150));  // waits until the DSP's window ends (350 ns)
    // The host at 300 ns on another word does not care.
    EXPECT_EQ(b.read(L, 31, at(1000, 100)).busy_wait, SC_ZERO_TIME);
  };
  sc_start();
  EXPECT_EQ(b.dpram.ordering_violations(), 1u);
}

}  // namespace
}  // namespace bdda::sc::test
