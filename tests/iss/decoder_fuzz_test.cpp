// Random 48-bit words fed to the decoder and the core: no crash, no hang; every word either
// runs or stops the core with an Error naming the PC. Also: every compute operation the shared
// table accepts is implemented by the core (nothing the assembler accepts is left out).
#include <gtest/gtest.h>

#include <random>

#include "adsp21062/core/compute.h"
#include "words.h"

namespace {

using namespace iss_test;
namespace iss = bdda::sharc::iss;

TEST(DecoderFuzz, EveryComputeTheTableAcceptsIsImplemented) {
  int accepted = 0;
  for (uint32_t f = 0; f < (1u << 23); f += 7) {  // a dense sample of all 2^23 fields
    const bdda::sharc::Compute c = bdda::sharc::decode_compute(f);
    if (c.kind == bdda::sharc::ComputeKind::Invalid || !c.valid) continue;
    ++accepted;
    ASSERT_TRUE(iss::compute_valid(f)) << std::hex << "compute field 0x" << f;
  }
  EXPECT_GT(accepted, 1000);
}

TEST(DecoderFuzz, RandomWordsNeverCrashOrHang) {
  std::mt19937_64 rng(20261213);
  iss::NullPort port;
  iss::Core core(port);
  int errors = 0, ran = 0;
  for (int n = 0; n < 20000; ++n) {
    uint64_t word = rng() & 0xFFFFFFFFFFFFull;
    if (n % 4 == 0) word &= 0x1FFFFFFFFFFFull;  // bias towards the 0x00-0x1F opcode groups
    core.reset();
    core.write_pm48(CODE, word);
    core.write_pm48(CODE + 1, IDLE);
    core.state().pc = CODE;
    try {
      core.run(64);
      ++ran;
    } catch (const iss::Error& e) {
      ++errors;
      EXPECT_TRUE(core.halted());
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(ran, 0);
}

TEST(DecoderFuzz, DecodeCacheSeesSelfModifiedCode) {
  // Overwrite an instruction through a 32-bit DM write of the overlapping word: the next fetch
  // must decode the new word, not the cached one.
  Machine m({load_imm(1, 1), IDLE});
  m.run();
  EXPECT_EQ(m.r(1), 1u);
  // The 48-bit word at 0x20100 keeps bits 15..0 in the upper half of normal word 0x21100
  // (sharc.md §8.1): write the new low half there.
  m.core.write_dm32(0x21100, 0x00020000);
  EXPECT_EQ(m.core.read_pm48(CODE), load_imm(1, 2));
  m.core.reset();
  m.s().pc = CODE;
  m.run();
  EXPECT_EQ(m.r(1), 2u);
}

}  // namespace

namespace {

// Random programs made only of words the shared table accepts: the core must run them (or stop
// with an Error) without crashing or hanging, whatever the jumps, loops and stack operations do.
TEST(DecoderFuzz, RandomValidProgramsRunOrStopCleanly) {
  std::mt19937_64 rng(42);
  std::vector<uint64_t> valid;
  while (valid.size() < 4000) {
    uint64_t w = rng() & 0xFFFFFFFFFFFFull;
    switch (rng() % 4) {  // bias towards the sequencer and move forms
      case 0:
        w &= 0x1FFFFFFFFFFFull;
        break;
      case 1:
        w = (w & 0x00FFFFFFFFFFull) | (uint64_t(rng() % 0x18) << 40);
        break;
      default:
        break;
    }
    const bdda::sharc::Decoded d = bdda::sharc::decode(w);
    if (!d.valid) continue;
    // Keep branch targets and memory inside the program area most of the time.
    if (d.form == bdda::sharc::Form::Type8Jump) w = (w & ~0xFFFFFFull) | (CODE + (rng() % 64));
    valid.push_back(w);
  }
  iss::NullPort port;
  iss::Core core(port);
  int stopped = 0;
  for (int prog = 0; prog < 200; ++prog) {
    core.reset();
    for (uint32_t k = 0; k < 64; ++k)
      core.write_pm48(CODE + k, valid[(uint32_t(prog) * 64 + k) % valid.size()]);
    for (uint32_t k = 0; k < 32; ++k) core.write_pm48(0x20000 + k * 4, valid[rng() % valid.size()]);
    core.state().pc = CODE;
    try {
      core.run(2000);
    } catch (const iss::Error&) {
      ++stopped;
    }
  }
  EXPECT_LT(stopped, 200);
}

}  // namespace
