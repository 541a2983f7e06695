// The board top (host -> IDT7024 -> ADSP-21062 and back) with the protocol test firmware
// tests/sc/firmware/relay.asm: one block in, one sample out per tick. Independent of the real
// firmware (firmware/bdda.asm).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bdda/error.h"
#include "board/board.h"
#include "board/board_run.h"
#include "dpram_protocol.h"
#include "dsp_bench.h"

namespace bdda::sc::test {
namespace {

MotionProgram relay_program(int n) {
  MotionProgram p;
  p.start = Point3{5, 6, 7};
  p.feed = 321;
  for (int i = 1; i <= n; ++i) p.blocks.push_back(Point3{100 * i, -30 * i, i % 3});
  return p;
}

TEST(Board, RelaysEveryBlockAsOneSamplePerTick) {
  BoardConfig config;
  const MotionProgram program = relay_program(300);  // > 128 slots: the host tops the ring up
  const BoardRun r = run_board(config, program, test_firmware("test_relay"), sc_time(2, SC_SEC));
  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  EXPECT_TRUE(r.dsp_error.empty()) << r.dsp_error;
  ASSERT_EQ(r.samples.size(), program.blocks.size());
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const HostSample& s = r.samples[k];
    EXPECT_EQ(s.t, k + 1);
    EXPECT_EQ((Point3{s.x, s.y, s.z}), program.blocks[k]) << "sample " << k + 1;
    EXPECT_EQ(s.v, program.feed);
  }
  EXPECT_EQ(r.host.dsp_status, DP_ST_DONE);
  EXPECT_EQ(r.host.dsp_error, DP_E_NONE);
  EXPECT_EQ(r.host.dsp_ticks, program.blocks.size());
  EXPECT_EQ(r.host.blocks_sent, program.blocks.size());
  EXPECT_EQ(r.ordering_violations, 0u);
  EXPECT_EQ(r.block_slots, unsigned{DP_BLK_RING_SLOTS});
  EXPECT_EQ(r.sample_slots, unsigned{DP_SMP_RING_SLOTS});
  EXPECT_TRUE(r.geometry_as_configured);
  // One sample per 2 ms tick: about 300 ticks of 80,000 cycles, most of them asleep in IDLE.
  EXPECT_GE(r.timer_ticks, 300u);
  EXPECT_LT(r.timer_ticks, 320u);
  EXPECT_GE(r.cycles, 300u * 80000u);
  EXPECT_LT(r.instructions, r.cycles / 100);
}

TEST(Board, VcdHoldsTheDspStateAndPcBesideThePinsAndRings) {
  BoardConfig config;
  const auto path = std::filesystem::temp_directory_path() /
                    ("bdda_board_test_" + std::to_string(::getpid()) + ".vcd");
  config.vcd_file = path.string();
  const BoardRun r =
      run_board(config, relay_program(3), test_firmware("test_relay"), sc_time(1, SC_SEC));
  EXPECT_EQ(r.host.stop, HostStop::done) << r.host.detail;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  for (const char* name :
       {"state", "pc", "irq1", "irq2", "int_r", "int_l", "busy_r", "block_fill", "sample_x"}) {
    EXPECT_NE(text.str().find(std::string(" ") + name + " "), std::string::npos) << name;
  }
  // The DSP's state went IDLE (2) and ISR (1): find the VCD id of `state`, then its values
  // (SystemC writes vectors without leading zeros).
  const std::string& vcd = text.str();
  const size_t decl = vcd.find(" state [31:0]");
  ASSERT_NE(decl, std::string::npos);
  const size_t id_begin = vcd.rfind("32  ", decl) + 4;
  std::string id = vcd.substr(id_begin, decl - id_begin);
  id.erase(id.find_last_not_of(' ') + 1);
  EXPECT_NE(vcd.find("\nb10 " + id + "\n"), std::string::npos) << id;
  EXPECT_NE(vcd.find("\nb1 " + id + "\n"), std::string::npos) << id;
}

TEST(Board, RejectsOneIrqPinForBothSources) {
  BoardConfig config;
  config.mailbox_irq = config.timer_irq;
  EXPECT_THROW(Board("board", config, relay_program(1), test_firmware("test_relay")),
               ValidationError);
}

}  // namespace
}  // namespace bdda::sc::test
