// Cycles by cause (Core::cycles_by_cause, docs/sharc-timing.md §1b) on tiny assembled programs.
// Every expected count is derived by hand from the rules of docs/sharc-timing.md §1: rule 1
// gives one base cycle per instruction (IDLE included), the other rules their extra cycles.
// The causes always sum to the cycle count.
#include <gtest/gtest.h>

#include <numeric>

#include "adsp21062/core/core.h"
#include "bdda/sharc/assembler.h"

namespace {

namespace iss = bdda::sharc::iss;
using iss::Cause;

// Reset vector: NOP, then JUMP start (rule 2: 1 + 2 cycles); IRQ0 (IRPTL bit 8) at 0x20020.
const char* kVectors = R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;          /* 0x20000 EMUI */
        NOP; JUMP start; NOP; NOP;   /* 0x20004 RSTI */
        NOP; NOP; NOP; NOP;          /* 0x20008 */
        RTI; NOP; NOP; NOP;          /* 0x2000C SOVFI */
        RTI; NOP; NOP; NOP;          /* 0x20010 TMZHI */
        RTI; NOP; NOP; NOP;          /* 0x20014 VIRPTI */
        RTI; NOP; NOP; NOP;          /* 0x20018 IRQ2I */
        RTI; NOP; NOP; NOP;          /* 0x2001C IRQ1I */
        JUMP irq0; NOP; NOP; NOP;    /* 0x20020 IRQ0I */
.ENDSEG;
)";

template <class Port = iss::NullPort>
struct Assembled {
  Port port;
  iss::Core core{port};
  Assembled(const std::string& body, const iss::TimingProfile& t = {}) {
    const auto image = bdda::sharc::assemble(std::string(kVectors) + body).image;
    core.set_timing(t);
    core.load(image);
    core.state().pc = image.entry;
  }
  uint64_t cause(Cause c) const { return core.cycles_by_cause()[int(c)]; }
  uint64_t sum() const {
    const auto c = core.cycles_by_cause();
    return std::accumulate(c.begin(), c.end(), uint64_t(0));
  }
};

// Base, taken and untaken branch, DAG stall, short loop.
const char* kSequencer = R"(
.SEGMENT/PM seg_pmco;
start:  M0 = 0;
        I0 = 0x28000;
        R0 = DM(I0, M0);       /* I0 loaded by the previous instruction: rule 15 */
        IF EQ JUMP skip;       /* AZ = 0 after reset: not taken, rule 4 */
        JUMP over;             /* taken: rule 2 */
skip:   NOP;
over:   LCNTR = 1, DO one UNTIL LCE;
one:    R1 = R1 + 1;           /* 1 instruction, count 1: rule 8 */
        IDLE;
irq0:   RTI;
.ENDSEG;
)";

TEST(CycleCauses, SequencerRulesWithTheDefaultProfile) {
  Assembled<> a(kSequencer);
  a.core.run(1000);
  // NOP, JUMP start, M0, I0, DM read, IF EQ JUMP, JUMP over, DO, R1 + 1, IDLE: 10 instructions.
  EXPECT_EQ(a.cause(Cause::Base), 10u);
  EXPECT_EQ(a.cause(Cause::BranchAbort), 2u + 2u);  // JUMP start, JUMP over (rule 2)
  EXPECT_EQ(a.cause(Cause::UntakenBranch), 0u);     // rule 4: 1 cycle, nothing extra
  EXPECT_EQ(a.cause(Cause::DagStall), 1u);          // rule 15
  EXPECT_EQ(a.cause(Cause::ShortLoop), 2u);         // rule 8: max(1 x 1, 3) = 3 slots
  EXPECT_EQ(a.cause(Cause::DoSetup), 0u);           // rule 6
  EXPECT_EQ(a.core.cycle(), 10u + 4u + 1u + 2u);
  EXPECT_EQ(a.sum(), a.core.cycle());
}

TEST(CycleCauses, SequencerRulesFollowTheProfile) {
  iss::TimingProfile t;
  t.branch_abort_cycles = 3;
  t.untaken_branch_extra = 1;
  t.dag_load_use_stall = 2;
  t.short_loop_min_slots = 4;
  t.do_setup_extra = 1;
  Assembled<> a(kSequencer, t);
  a.core.run(1000);
  EXPECT_EQ(a.cause(Cause::Base), 10u);
  EXPECT_EQ(a.cause(Cause::BranchAbort), 3u + 3u);
  EXPECT_EQ(a.cause(Cause::UntakenBranch), 1u);
  EXPECT_EQ(a.cause(Cause::DagStall), 2u);
  EXPECT_EQ(a.cause(Cause::ShortLoop), 3u);  // max(1 x 1, 4) = 4 slots
  EXPECT_EQ(a.cause(Cause::DoSetup), 1u);
  EXPECT_EQ(a.core.cycle(), 10u + 6u + 1u + 2u + 3u + 1u);
  EXPECT_EQ(a.sum(), a.core.cycle());
}

// IDLE, an IRQ0 edge through the synchroniser, interrupt entry, RTI.
const char* kInterrupt = R"(
.SEGMENT/PM seg_pmco;
start:  BIT SET IMASK 0x100;   /* IRQ0I */
        BIT SET MODE1 0x1000;  /* IRPTEN */
        IDLE;
        R1 = R1 + 1;
        IDLE;
irq0:   R0 = R0 + 1;
        RTI;
.ENDSEG;
)";

void run_interrupt(Assembled<>& a) {
  EXPECT_EQ(a.core.run(1000), 7u);  // NOP 1, JUMP 3, two BIT SET, IDLE: then nothing can wake it
  a.core.idle_until(40);            // 33 idle cycles
  a.core.raise_irq(0);
  a.core.run(1000);
  EXPECT_EQ(a.core.state().rf(0), 1u);
  EXPECT_EQ(a.core.state().rf(1), 1u);
}

TEST(CycleCauses, InterruptFromIdleWithTheDefaultProfile) {
  Assembled<> a(kInterrupt);
  run_interrupt(a);
  // NOP, JUMP start, BIT, BIT, IDLE, JUMP irq0, R0 + 1, RTI, R1 + 1, IDLE: 10 instructions.
  EXPECT_EQ(a.cause(Cause::Base), 10u);
  EXPECT_EQ(a.cause(Cause::BranchAbort), 3u * 2u);  // JUMP start, JUMP irq0, RTI (rule 2)
  EXPECT_EQ(a.cause(Cause::Idle), 33u);             // cycles 7 .. 40
  EXPECT_EQ(a.cause(Cause::PinSync), 1u);           // rule 10
  EXPECT_EQ(a.cause(Cause::InterruptEntry), 2u);    // rule 9
  EXPECT_EQ(a.cause(Cause::IdleWakeup), 0u);        // rule 13
  EXPECT_EQ(a.core.cycle(), 10u + 6u + 33u + 1u + 2u);
  EXPECT_EQ(a.sum(), a.core.cycle());
}

TEST(CycleCauses, InterruptFromIdleFollowsTheProfile) {
  iss::TimingProfile t;
  t.irq_pin_sync_cycles = 3;
  t.interrupt_entry_cycles = 4;
  t.idle_wakeup_extra = 2;
  Assembled<> a(kInterrupt, t);
  run_interrupt(a);
  EXPECT_EQ(a.cause(Cause::Idle), 33u);
  EXPECT_EQ(a.cause(Cause::PinSync), 3u);
  EXPECT_EQ(a.cause(Cause::InterruptEntry), 4u);
  EXPECT_EQ(a.cause(Cause::IdleWakeup), 2u);
  EXPECT_EQ(a.core.cycle(), 10u + 6u + 33u + 3u + 4u + 2u);
  EXPECT_EQ(a.sum(), a.core.cycle());
}

// DM and PM data in one block (rule 16) and PM data colliding with the fetch (rule 17).
const char* kMemory = R"(
.SEGMENT/PM seg_pmco;
start:  M0 = 0;
        M8 = 0;
        I0 = 0x28000;
        I8 = 0x28100;
        NOP;
        R0 = DM(I0, M0), R1 = PM(I8, M8);  /* both in block 1: rule 16; PM data: rule 17 */
        NOP;
        NOP;
        LCNTR = 3, DO l UNTIL LCE;
        R2 = PM(I8, M8);       /* collides with the fetch of l: misses once, then hits */
        NOP;
l:      NOP;
        IDLE;
irq0:   RTI;
.ENDSEG;
)";

TEST(CycleCauses, BlockConflictAndCacheMiss) {
  Assembled<> a(kMemory);
  a.core.run(1000);
  // NOP, JUMP, 4 loads, NOP, dual move, NOP, NOP, DO, 3 x 3 body, IDLE = 12 + 9 = 21.
  EXPECT_EQ(a.cause(Cause::Base), 21u);
  EXPECT_EQ(a.cause(Cause::BranchAbort), 2u);
  EXPECT_EQ(a.cause(Cause::BlockConflict), 1u);
  EXPECT_EQ(a.cause(Cause::CacheMiss), 2u);  // the dual move's fetch, the loop's first pass
  EXPECT_EQ(a.core.cycle(), 21u + 2u + 1u + 2u);
  EXPECT_EQ(a.sum(), a.core.cycle());
  iss::TimingProfile t;
  t.block_conflict_cycles = 2;
  t.cache_miss_cycles = 0;
  Assembled<> b(kMemory, t);
  b.core.run(1000);
  EXPECT_EQ(b.cause(Cause::BlockConflict), 2u);
  EXPECT_EQ(b.cause(Cause::CacheMiss), 0u);
  EXPECT_EQ(b.core.cycle(), 21u + 2u + 2u);
}

// An external read (rule 18) and an IOP register read (rule 19).
const char* kExternal = R"(
.SEGMENT/PM seg_pmco;
start:  R0 = DM(0x400000);     /* bank 0: reset WAIT = mode 10 (both), 6 wait states */
        R1 = DM(0x02);         /* the WAIT register (IOP) */
        IDLE;
irq0:   RTI;
.ENDSEG;
)";

struct SlowRam : iss::ExternalRam {
  SlowRam() : iss::ExternalRam(3) {}  // the device acknowledges after 3 cycles
};

TEST(CycleCauses, ExternalWaitStatesAndIopAccess) {
  Assembled<SlowRam> a(kExternal);
  a.core.run(1000);
  EXPECT_EQ(a.cause(Cause::Base), 5u);
  EXPECT_EQ(a.cause(Cause::ExternalWait), 6u);  // max(1 + 6, 3) = 7 cycles: 6 beyond the first
  EXPECT_EQ(a.cause(Cause::IopAccess), 0u);
  EXPECT_EQ(a.sum(), a.core.cycle());
  iss::TimingProfile t;
  t.external_base_cycles = 2;
  t.iop_access_extra = 1;
  Assembled<SlowRam> b(kExternal, t);
  b.core.run(1000);
  EXPECT_EQ(b.cause(Cause::ExternalWait), 7u);  // max(2 + 6, 3) = 8
  EXPECT_EQ(b.cause(Cause::IopAccess), 1u);
  EXPECT_EQ(b.sum(), b.core.cycle());
}

// A larger program: the timer and interrupt conformance program, timer running, to IDLE.
TEST(CycleCauses, SumToTheCycleCountOnAConformanceProgram) {
  const std::string dir = std::string(BDDA_SOURCE_DIR) + "/tests/iss/conformance";
  bdda::sharc::AssembleOptions o;
  o.include_dirs = {dir};
  const auto image = bdda::sharc::assemble_file(dir + "/interrupts_timer.asm", o).image;
  iss::NullPort port;
  iss::Core core(port);
  core.load(image);
  core.state().pc = image.entry;
  core.run(2000000);
  const auto c = core.cycles_by_cause();
  EXPECT_GT(c[int(Cause::InterruptEntry)], 0u);
  EXPECT_GT(c[int(Cause::BranchAbort)], 0u);
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), uint64_t(0)), core.cycle());
}

}  // namespace
