// The commit log (the record co-simulation scoreboards compare): one record per executed
// instruction and per interrupt entry, with every register the instruction wrote.
#include <gtest/gtest.h>

#include "words.h"

namespace {

using namespace iss_test;
namespace iss = bdda::sharc::iss;

struct Log : iss::CommitHook {
  std::vector<iss::Commit> commits;
  void commit(const iss::Commit& c) override { commits.push_back(c); }
};

bool wrote(const iss::Commit& c, uint16_t code, uint64_t value) {
  for (const auto& w : c.regs)
    if (w.code == code && w.value == value) return true;
  return false;
}

TEST(Trace, RecordsEveryWriteIncludingUnchangedValues) {
  Machine m({load_imm(0, 0), compute(alu(0x01, 1, 0, 0)), load_imm(I0, 0x28000),
             mem_ureg(2, false, 0, 0, true), compute(alu(0x29, 3, 3, 0), 0 /* EQ */), IDLE});
  Log log;
  m.core.set_commit_hook(&log);
  m.run();
  ASSERT_EQ(log.commits.size(), 6u);
  EXPECT_EQ(log.commits[0].pc, CODE);
  EXPECT_EQ(log.commits[0].word, load_imm(0, 0));
  EXPECT_TRUE(wrote(log.commits[0], 0, 0));  // R0 = 0 with R0 already 0 is still a write
  EXPECT_TRUE(wrote(log.commits[1], 1, 0));  // R1 = R0 + R0 = 0 (unchanged)
  EXPECT_TRUE(wrote(log.commits[1], 0x7C, iss::astat::AZ));  // ASTAT changed: AZ
  ASSERT_EQ(log.commits[3].mem.size(), 1u);                  // DM(I0, M0) = R2
  EXPECT_EQ(log.commits[3].mem[0].address, 0x28000u);
  EXPECT_TRUE(wrote(log.commits[4], 3, uint64_t(1) << 8));  // IF EQ R3 = R3 + 1 ran (AZ set)
  EXPECT_EQ(log.commits[2].cycle, 2u);
  EXPECT_EQ(log.commits[3].cycles, 2u);  // I0 loaded by the previous instruction: DAG stall
}

TEST(Trace, InterruptEntriesAreRecords) {
  Machine m(
      {bit(0, S_IMASK, 1u << 28), bit(0, S_MODE1, 1u << 12), bit(0, S_IRPTL, 1u << 28), NOP, IDLE});
  m.load(0x20070, {ret(true)});
  Log log;
  m.core.set_commit_hook(&log);
  m.run();
  int entries = 0;
  for (const auto& c : log.commits) entries += c.interrupt == 28;
  EXPECT_EQ(entries, 1);
}

}  // namespace
