// All 32 condition codes (sharc.md §2) evaluated by IF cond R0 = R0 + 1 against ASTAT patterns;
// the truth table is written out by hand from the reference.
#include <gtest/gtest.h>

#include "words.h"

namespace {

using namespace iss_test;
namespace iss = bdda::sharc::iss;
using namespace bdda::sharc::iss::astat;

// Whether `IF <code> R0 = R0 + 1` executes with the given ASTAT, FLAG pins and CURLCNTR.
bool taken(unsigned code, uint32_t astat_value, uint8_t pins = 0, bool in_loop_count1 = false) {
  std::vector<u64> p;
  if (in_loop_count1) p.push_back(do_count(1, 3));  // CURLCNTR = 1 inside the loop
  p.push_back(compute(alu(0x29, 0, 0, 0), code));
  p.push_back(NOP);
  p.push_back(NOP);
  p.push_back(IDLE);
  Machine m(p);
  for (int f = 0; f < 4; ++f) m.core.set_flag_input(f, (pins >> f) & 1);
  m.s().astat = (m.s().astat & (0xFu << 19)) | (astat_value & ~(0xFu << 19));
  m.run();
  return m.r(0) == 1;
}

TEST(Conditions, ArithmeticCodesAndTheirNegations) {
  struct Row {
    unsigned code;
    uint32_t astat;
    bool expect;
  };
  const Row rows[] = {
      {0, AZ, true},    {0, 0, false},        // EQ
      {1, AN, true},    {1, AN | AZ, false},  // LT: !AZ && AN
      {1, 0, false},    {2, AN, true},        // LE: AZ || AN
      {2, AZ, true},    {2, 0, false},        //
      {3, AC, true},    {3, 0, false},        // AC
      {4, AV, true},    {4, 0, false},        // AV
      {5, MV, true},    {5, 0, false},        // MV
      {6, MN, true},    {6, 0, false},        // MS
      {7, SV, true},    {7, 0, false},        // SV
      {8, SZ, true},    {8, 0, false},        // SZ
      {13, BTF, true},  {13, 0, false},       // TF
      {14, 0, false},   {30, 0, true},        // BM (never), NBM
      {16, AZ, false},  {16, 0, true},        // NE
      {17, AN, false},  {17, AN | AZ, true},  // GE: AZ || !AN
      {17, 0, true},    {18, 0, true},        // GT: !AZ && !AN
      {18, AZ, false},  {18, AN, false},      //
      {19, AC, false},  {19, 0, true},        // NOT AC
      {20, AV, false},  {20, 0, true},        // NOT AV
      {21, MV, false},  {21, 0, true},        // NOT MV
      {22, MN, false},  {22, 0, true},        // NOT MS
      {23, SV, false},  {23, 0, true},        // NOT SV
      {24, SZ, false},  {24, 0, true},        // NOT SZ
      {29, BTF, false}, {29, 0, true},        // NOT TF
      {31, 0, true},                          // TRUE
  };
  for (const Row& r : rows) EXPECT_EQ(taken(r.code, r.astat), r.expect) << "code " << r.code;
}

TEST(Conditions, FlagInputs) {
  for (unsigned f = 0; f < 4; ++f) {
    EXPECT_TRUE(taken(9 + f, 0, uint8_t(1u << f))) << "FLAG" << f << "_IN";
    EXPECT_FALSE(taken(9 + f, 0, 0)) << "FLAG" << f << "_IN";
    EXPECT_FALSE(taken(25 + f, 0, uint8_t(1u << f))) << "NOT FLAG" << f << "_IN";
    EXPECT_TRUE(taken(25 + f, 0, 0)) << "NOT FLAG" << f << "_IN";
  }
}

TEST(Conditions, NotLce) {
  EXPECT_TRUE(taken(15, 0));            // no loop: CURLCNTR reads 0xFFFFFFFF != 1
  EXPECT_FALSE(taken(15, 0, 0, true));  // inside a loop with CURLCNTR = 1
}

// Nesting (sharc.md §7.3): with NESTM = 1 a higher-priority interrupt interrupts the ISR of a
// lower one; with NESTM = 0 it waits.
void nest_program(Machine& m) {
  // SFT1I (29, low priority) runs first; its ISR raises SFT0I (28, higher) and then records
  // whether the higher one already ran (R2 copied from R1).
  m.load(0x20074, {bit(0, S_IRPTL, 1u << 28), NOP, move(2, 1), ret(true)});
  m.load(0x20070, {load_imm(1, 1), ret(true)});
}

TEST(Interrupts, NestingFollowsNestm) {
  for (bool nestm : {true, false}) {
    Machine m({bit(0, S_IMASK, 3u << 28), bit(0, S_MODE1, (1u << 12) | (nestm ? 1u << 11 : 0)),
               bit(0, S_IRPTL, 1u << 29), NOP, NOP, NOP, IDLE});
    nest_program(m);
    m.run();
    EXPECT_EQ(m.r(1), 1u);  // the high-priority ISR ran in both cases
    EXPECT_EQ(m.r(2), nestm ? 1u : 0u) << "NESTM " << nestm;
  }
}

}  // namespace
