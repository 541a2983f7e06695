// Simulated instructions per second of the ADSP-21062 ISS (real time for a 40 MHz part is
// 40 M instructions/s; the target is 150 M/s). Two workloads, assembled at start-up:
//   dda:       a DDA-like integer inner loop (accumulate, compare, conditional subtract, step
//              counters, DM stores) inside a zero-overhead counter loop;
//   branchy:   calls, returns, conditional and delayed jumps, plus a timer interrupt every
//              25 cycles whose ISR pushes status and touches memory.
#include <benchmark/benchmark.h>

#include "adsp21062/core/core.h"
#include "bdda/sharc/assembler.h"

namespace {

namespace iss = bdda::sharc::iss;

const char* kVectors = R"(
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;
        NOP; JUMP start; NOP; NOP;
        NOP; NOP; NOP; NOP;
        RTI; NOP; NOP; NOP;
        JUMP timer_isr; NOP; NOP; NOP;
.ENDSEG;
)";

const char* kDda = R"(
.SEGMENT/PM seg_pmco;
start:  I0 = 0x28000; M0 = 1; L0 = 64; B0 = 0x28000;
        R4 = 3; R5 = 5; R8 = 16; R9 = 16; R12 = 1; R0 = 0; R1 = 0; R2 = 0; R3 = 0;
outer:  LCNTR = 1000, DO step UNTIL LCE;
        R0 = R0 + R4;
        COMP(R0, R8);
        IF GE R0 = R0 - R8;
        R2 = R2 + R12;
        R1 = R1 + R5;
        COMP(R1, R9);
        IF GE R1 = R1 - R9;
step:   DM(I0, M0) = R2;
        JUMP outer;
timer_isr: RTI;
.ENDSEG;
)";

const char* kBranchy = R"(
.SEGMENT/PM seg_pmco;
start:  I0 = 0x28000; M0 = 1; L0 = 16; B0 = 0x28000;
        TPERIOD = 24; TCOUNT = 24;
        BIT SET IMASK 0x10; BIT SET MODE2 0x20; BIT SET MODE1 0x1000;
        R1 = 1; R2 = 0; R3 = 7;
main:   CALL sub;
        R2 = R2 + R1;
        COMP(R2, R3);
        IF LT JUMP main;
        R2 = R2 - R2;
        JUMP main (DB);
        R4 = R4 + R1;
        NOP;
sub:    R5 = R5 + R1;
        IF EQ JUMP skip;
        R6 = R6 + R1;
skip:   RTS;
timer_isr: R7 = R7 + R1;
        DM(I0, M0) = R7;
        RTI;
.ENDSEG;
)";

void run_workload(benchmark::State& state, const char* body) {
  const auto image = bdda::sharc::assemble(std::string(kVectors) + body).image;
  iss::NullPort port;
  iss::Core core(port);
  core.load(image);
  core.state().pc = image.entry;
  constexpr uint64_t kChunk = 1'000'000;
  uint64_t instructions = 0, cycles = 0;
  for (auto _ : state) {
    const uint64_t before = core.instructions();
    cycles += core.run(kChunk);
    instructions += core.instructions() - before;
  }
  state.counters["instr/s"] = benchmark::Counter(double(instructions), benchmark::Counter::kIsRate);
  state.counters["cycles/instr"] = double(cycles) / double(instructions ? instructions : 1);
}

void BM_DdaLoop(benchmark::State& state) {
  run_workload(state, kDda);
}
void BM_BranchAndInterrupt(benchmark::State& state) {
  run_workload(state, kBranchy);
}

BENCHMARK(BM_DdaLoop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BranchAndInterrupt)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
