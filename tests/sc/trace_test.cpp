// `--vcd FILE` support: the VCD holds the board's pins and the host's view, and nothing is
// written when tracing is off.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "board/vcd_trace.h"
#include "host_bench.h"

namespace bdda::sc::test {
namespace {

MotionProgram short_program() {
  MotionProgram p;
  for (int i = 1; i <= 5; ++i) p.blocks.push_back(Point3{-100 * i, 10 * i, 0});
  return p;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VcdTrace, WritesPinsRingFillsAndSamplesToTheGivenFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("bdda_trace_test_" + std::to_string(::getpid()) + ".vcd");
  {
    VcdTrace vcd(path.string());
    ASSERT_TRUE(vcd);
    HostBench b("b", HostConfig{}, short_program(), FakeDspConfig{});
    b.trace(vcd.file());
    sc_start(sc_time(1, SC_SEC));
    EXPECT_EQ(b.host.report().stop, HostStop::done);
  }
  const std::string text = slurp(path);
  std::filesystem::remove(path);
  for (const char* name : {"irq", "int_l", "int_r", "busy_l", "busy_r", "block_fill", "sample_fill",
                           "sample_x", "sample_y", "sample_z", "sample_v"}) {
    EXPECT_NE(text.find(std::string(" ") + name + " "), std::string::npos) << name;
  }
  // The timer fired at 2 ms (2,000,000 ns, the file's unit is 1 ns).
  EXPECT_NE(text.find("#2000000\n"), std::string::npos);
  // The last sample's X = -500 went into the file as a 32-bit two's complement vector.
  EXPECT_NE(text.find("b11111111111111111111111000001100 "), std::string::npos);
}

TEST(VcdTrace, WritesNothingWhenOff) {
  VcdTrace vcd("");
  EXPECT_FALSE(vcd);
  EXPECT_EQ(vcd.file(), nullptr);
  HostBench b("b", HostConfig{}, short_program(), FakeDspConfig{});
  sc_start(sc_time(1, SC_SEC));
  EXPECT_EQ(b.host.report().stop, HostStop::done);
}

TEST(VcdTrace, KeepsAFileNameWithoutTheVcdSuffix) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("bdda_trace_test_" + std::to_string(::getpid()) + ".trace");
  {
    VcdTrace vcd(path.string());
    IntervalTimer timer("timer", sc_time(1, SC_MS));
    timer.trace(vcd.file());
    sc_start(sc_time(3, SC_MS));
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".vcd"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bdda::sc::test
