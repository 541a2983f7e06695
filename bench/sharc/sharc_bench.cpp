// Speed of the shared table (decode, as the ISS uses it) and of the assembler.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "bdda/sharc/assembler.h"
#include "bdda/sharc/disassembler.h"
#include "bdda/sharc/isa.h"

namespace sh = bdda::sharc;

static void BM_DecodeTypicalWords(benchmark::State& state) {
  const std::uint64_t words[] = {0x013E00001012, 0x507E80801004, 0x0D0900000002, 0x063E0400000A,
                                 0x0F0312345678, 0x140B00001000, 0x023E7800FD45, 0x0B3E00000000};
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sh::decode(words[k++ & 7]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeTypicalWords);

static void BM_DecodeCompute(benchmark::State& state) {
  std::uint32_t f = 0x001012;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sh::decode_compute(f));
    f ^= 0x000110;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeCompute);

static void BM_AssembleProgram(benchmark::State& state) {
  std::string src = ".SEGMENT/PM seg_pmco;\n";
  const char* body[] = {"R0 = R1 + R2, R3 = DM(I0, M1), R4 = PM(I8, M8);",
                        "IF GE R0 = R0 - R8;",
                        "R4 = LSHIFT R5 BY -3;",
                        "MRF = MRF + R2 * R3 (SSI);",
                        "JUMP top (DB);",
                        "LCNTR = 10, DO top UNTIL LCE;",
                        "BIT SET MODE1 0x1000;",
                        "R3 = 0x12345678;"};
  src += "top: NOP;\n";
  for (int k = 0; k < 1000; ++k) src += std::string(body[k % 8]) + "\n";
  src += ".ENDSEG;\n";
  for (auto _ : state) benchmark::DoNotOptimize(sh::assemble(src));
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_AssembleProgram)->Unit(benchmark::kMillisecond);

static void BM_Disassemble(benchmark::State& state) {
  size_t k = 0;
  const std::uint64_t words[] = {0x204602001012, 0x0C000A000003, 0x08A00A029000, 0x023E08100834};
  for (auto _ : state) benchmark::DoNotOptimize(sh::disassemble(words[k++ & 3]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Disassemble);

BENCHMARK_MAIN();
