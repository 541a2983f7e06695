// Programs written in assembly and assembled at test time through the assembler's library API;
// expected register values and cycle counts are worked out by hand from the source.
#include <gtest/gtest.h>

#include "adsp21062/core/core.h"
#include "bdda/sharc/assembler.h"

namespace {

namespace iss = bdda::sharc::iss;

const char* kVectors = R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;          /* 0x20000 EMUI */
        NOP; JUMP start; NOP; NOP;   /* 0x20004 RSTI */
        NOP; NOP; NOP; NOP;
        RTI; NOP; NOP; NOP;          /* SOVFI */
        JUMP timer_isr; NOP; NOP; NOP;  /* 0x20010 TMZHI */
.ENDSEG;
)";

struct Assembled {
  iss::NullPort port;
  iss::Core core{port};
  explicit Assembled(const std::string& body) {
    const auto image = bdda::sharc::assemble(std::string(kVectors) + body).image;
    core.load(image);
    core.state().pc = image.entry;
  }
  uint32_t r(int n) const { return core.state().rf(n); }
};

TEST(AsmProgram, DdaAccumulatorSteps) {
  // A 1-axis DDA: add the increment 3 to an accumulator modulo 16 ten times; every overflow is
  // a step. Accumulator 3, 6, 9, 12, 15, 18 -> 2, 5, 8, 11, 14: one overflow, remainder 14.
  Assembled run(R"(
.SEGMENT/PM seg_pmco;
start:  R4 = 3; R8 = 16; R0 = 0; R2 = 0; R12 = 1;
        LCNTR = 10, DO step UNTIL LCE;
        R0 = R0 + R4;
        COMP(R0, R8);
        IF GE R0 = R0 - R8;
step:   IF GE R2 = R2 + R12;
        IDLE;
timer_isr: RTI;
.ENDSEG;
)");
  const uint64_t cycles = run.core.run(10000);
  EXPECT_EQ(run.r(0), 14u);
  EXPECT_EQ(run.r(2), 1u);
  // NOP + JUMP start (3) + 5 loads + DO + 10 x 4 + IDLE.
  EXPECT_EQ(cycles, 1u + 3u + 5u + 1u + 40u + 1u);
}

TEST(AsmProgram, TimerIsrCountsTicks) {
  Assembled run(R"(
.SEGMENT/PM seg_pmco;
start:  TPERIOD = 499; TCOUNT = 499;
        BIT SET IMASK 0x10; BIT SET MODE2 0x20; BIT SET MODE1 0x1000;
wait:   IDLE;
        JUMP wait;
timer_isr: R5 = R5 + 1;
        RTI;
.ENDSEG;
)");
  run.core.run(10000);
  // Period 500 cycles; TIMEN set at cycle 7 (NOP 1, JUMP 3, three 1-cycle instructions): TCOUNT
  // reaches 0 at the end of 7 + 499 = 506, then every 500: 506 + 500 k < 10000 for k = 0..18.
  EXPECT_EQ(run.r(5), 19u);
}

TEST(AsmProgram, SubroutinesAndMemory) {
  Assembled run(R"(
.SEGMENT/DM seg_dmda;
.VAR table[4] = 10, 20, 30, 40;
.VAR sum;
.ENDSEG;
.SEGMENT/PM seg_pmco;
start:  I0 = table; M0 = 1; L0 = 0;
        CALL add4;
        DM(sum) = R1;
        IDLE;
add4:   R1 = 0;
        LCNTR = 4, DO add_end UNTIL LCE;
        R2 = DM(I0, M0);
add_end: R1 = R1 + R2;
        RTS;
timer_isr: RTI;
.ENDSEG;
)");
  run.core.run(10000);
  EXPECT_EQ(run.r(1), 100u);
}

}  // namespace

namespace {

TEST(AsmProgram, DualAndMultifunctionCompute) {
  Assembled run(R"(
.SEGMENT/PM seg_pmco;
start:  R1 = 10; R2 = 3; R5 = 0x40000000; R9 = 100; R13 = 23;
        R0 = R1 + R2, R3 = R1 - R2;
        R6 = R1 * R5 (SSFR), R7 = R9 + R13;
        IDLE;
timer_isr: RTI;
.ENDSEG;
)");
  run.core.run(1000);
  EXPECT_EQ(run.r(0), 13u);
  EXPECT_EQ(run.r(3), 7u);
  EXPECT_EQ(run.r(6), 5u);  // 10 * 0.5 (1.31) with the fractional shift: bits 63..32 of 10 * 2^31
  EXPECT_EQ(run.r(7), 123u);
}

}  // namespace
