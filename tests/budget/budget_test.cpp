#include "bdda/budget/budget.h"

#include <gtest/gtest.h>

using namespace bdda::budget;
using bdda::sharc::iss::Commit;

namespace {

FirmwareLayout layout() {
  FirmwareLayout l;
  l.timer_isr = 0x20300;
  l.tick = 0x20310;
  l.mailbox_isr = 0x20400;
  l.code_end = 0x20410;
  l.block_begin = 0x20100;
  l.chunk_begin = 0x20150;
  l.next_block = 0x200F0;
  l.loops = {{"XY (Z still)", 0x20160, 0x20165, 2}};
  l.v_written = 0x2E000;
  l.v_r = 0x2E001;
  return l;
}

Commit rec(std::uint64_t cycle, std::uint32_t cycles, std::uint32_t pc, int irq = -1) {
  Commit c;
  c.cycle = cycle;
  c.cycles = cycles;
  c.pc = pc;
  c.word = 0;
  c.interrupt = irq;
  return c;
}

}  // namespace

TEST(Budget, LargestCleanFeedIsABinarySearch) {
  int calls = 0;
  auto clean = [&](std::int32_t f) {
    ++calls;
    return f <= 963;
  };
  EXPECT_EQ(largest_clean_feed(4096, clean), 963);
  EXPECT_LE(calls, 14);
  EXPECT_EQ(largest_clean_feed(500, clean), 500);
  EXPECT_EQ(largest_clean_feed(100, [](std::int32_t) { return false; }), 0);
}

TEST(Budget, FeedInMetresPerMinute) {
  EXPECT_DOUBLE_EQ(feed_m_min(400, 2), 12.0);  // contract: 12 m/min at 2 ms = 400 BLU/tick
  EXPECT_NEAR(feed_m_min(963, 2), 28.89, 1e-9);
}

// A hand-made commit stream: one tick with a 10-cycle ISR (entry 3 + vector 1 + body 6), a block
// of 20 cycles, 4 DDA steps of 6 cycles, then IDLE until the next tick at 1000.
TEST(Profiler, AttributesEveryCycle) {
  bdda::sharc::iss::NullPort port;
  bdda::sharc::iss::Core core(port);
  core.write_dm32(0x2E000, 5000);  // w
  core.write_dm32(0x2E001, 1200);  // r
  Profiler p(layout(), core, 1, 1000);
  std::uint64_t t = 0;
  p.commit(rec(t, 3, 0x20200, 6));  // timer entry, interrupting MAIN at 0x20200
  t += 3;
  p.commit(rec(t, 1, 0x20018));  // vector: JUMP timer_isr
  t += 1;
  p.commit(rec(t, 1, 0x20300));
  t += 1;
  for (int i = 0; i < 5; ++i, ++t) p.commit(rec(t, 1, i == 0 ? 0x20310 : 0x20311 + i));
  p.commit(rec(t, 10, 0x20100));  // have_block
  t += 10;
  p.commit(rec(t, 10, 0x20101));
  t += 10;
  p.commit(rec(t, 2, 0x20150));  // dda_chunk: the block took 20 cycles
  t += 2;
  for (int s = 0; s < 4; ++s)
    for (std::uint32_t pc = 0x20160; pc <= 0x20165; ++pc, ++t) p.commit(rec(t, 1, pc));
  p.commit(rec(t, 1, 0x20170));  // IDLE instruction
  t += 1;
  p.commit(rec(1000, 3, 0x20171, 6));  // next tick
  p.finish(1003);

  ASSERT_EQ(p.ticks().size(), 2u);
  EXPECT_EQ(p.ticks()[0].isr_cycles, 10u);
  EXPECT_TRUE(p.ticks()[0].motion);
  EXPECT_EQ(p.ticks()[0].buffered, 3800);
  ASSERT_EQ(p.block_cycles().size(), 1u);
  EXPECT_EQ(p.block_cycles()[0], 20u);
  EXPECT_EQ(p.loops()[0].steps, 4u);
  EXPECT_EQ(p.loops()[0].cycles, 24u);
  EXPECT_EQ(p.cycles(Context::kTimerIsr), 13u);
  EXPECT_EQ(p.cycles(Context::kMain), 20u + 2u + 24u + 1u);
  EXPECT_EQ(p.cycles(Context::kIdle), 1000u - t);
  EXPECT_EQ(p.total_cycles(), 1003u);
  // The timeline of tick 1: ISR, MAIN, IDLE, in cycles from the tick.
  ASSERT_EQ(p.timeline().size(), 3u);
  EXPECT_EQ(p.timeline()[0].context, Context::kTimerIsr);
  EXPECT_EQ(p.timeline()[0].end, 10u);
  EXPECT_EQ(p.timeline()[1].context, Context::kMain);
  EXPECT_EQ(p.timeline()[2].context, Context::kIdle);
  EXPECT_EQ(p.timeline()[2].end, 1000u);

  RunFacts f;
  f.clock_hz = 1e6;
  f.dt_ms = 1;  // 1000 cycles per tick
  f.feed = 4;
  f.entries = 4;
  f.blocks = 1;
  const Budget b = summarize(p, f);
  EXPECT_EQ(b.cycles_per_tick, 1000u);
  EXPECT_EQ(b.isr_max, 10u);
  EXPECT_DOUBLE_EQ(b.cycles_per_step, 6.0);
  // MAIN per entry: (20 block + 24 loop + 3 bookkeeping) / 4 = 11.75 -> (1000 - 10) / 11.75 = 84
  EXPECT_DOUBLE_EQ(b.main_cycles_per_blu, 11.75);
  EXPECT_EQ(b.f_cycles, 84);
  EXPECT_EQ(b.f_ring, 963);  // 2 (8192 - 1) / 17
  EXPECT_EQ(b.f_predicted, 84);
  EXPECT_EQ(b.binding, "cycles");
}
