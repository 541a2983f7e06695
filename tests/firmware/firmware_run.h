// What the firmware tests share: one board run of the real firmware (firmware/bdda.asm) with the
// executed addresses recorded for the coverage gate (coverage_gate_test.cpp), and the golden
// expectations (the golden model's own API on the same blocks).
//
// Every test of this folder runs in its own process (one SystemC elaboration each) and writes
// the set of instruction addresses the DSP executed to BDDA_FIRMWARE_COVERAGE_DIR/<test>.pcs
// (one hex address per line). CTest removes that folder before the tests run (fixture
// firmware_coverage_clean) and runs the gate after all of them (fixture firmware_coverage).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "adsp21062/core/core.h"
#include "bdda/golden/dda.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/trace.h"
#include "board/board_run.h"
#include "dpram_protocol.h"
#include "host/host_trace.h"

namespace bdda::sc::fwtest {

// Internal program memory of the 21062 that holds code (PM 0x20000 and up, board.md §B.2).
inline constexpr uint32_t kCodeBegin = 0x20000;
inline constexpr uint32_t kCodeEnd = 0x30000;

// The commit hook that records which instruction addresses ran (interrupt entries excluded).
class ExecutedAddresses : public sharc::iss::CommitHook {
 public:
  void commit(const sharc::iss::Commit& c) override {
    if (c.interrupt < 0 && c.pc >= kCodeBegin && c.pc < kCodeEnd) seen_[c.pc - kCodeBegin] = true;
  }
  void write(const std::string& path) const {
    std::ofstream out(path);
    for (uint32_t a = 0; a < seen_.size(); ++a)
      if (seen_[a]) out << std::hex << kCodeBegin + a << "\n";
    if (!out) throw std::runtime_error("cannot write " + path);
  }

 private:
  std::vector<bool> seen_ = std::vector<bool>(kCodeEnd - kCodeBegin, false);
};

// The firmware run of one test: the board with `config`, the real firmware, the host's program;
// the executed addresses go to the coverage folder under the test's name.
// `firmware`: another image (the firmware with a fault switch, which keeps every other
// instruction's address); by default the firmware built with the project.
inline BoardRun run_firmware(const MotionProgram& program, const BoardConfig& config = {},
                             sc_core::sc_time limit = sc_core::sc_time(20, sc_core::SC_SEC),
                             const sharc::Image* firmware = nullptr) {
  static ExecutedAddresses executed;  // outlives the core (run_board's contract)
  const auto image = firmware ? *firmware : load_firmware(BDDA_FIRMWARE_IMAGE);
  BoardRun r = run_board(config, program, image, limit,
                         [](sharc::iss::Core&) -> sharc::iss::CommitHook* { return &executed; });
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& ch : name)
    if (ch == '/') ch = '_';
  std::filesystem::create_directories(BDDA_FIRMWARE_COVERAGE_DIR);
  executed.write(std::string(BDDA_FIRMWARE_COVERAGE_DIR) + "/" + name + ".pcs");
  return r;
}

// The golden model's input for the host's blocks: P0 and the blocks as program points (each
// block is one G01 point; the blocks already obey the §2 limit, so none is split again).
inline Program to_program(const MotionProgram& p, std::size_t blocks) {
  Program prog;
  prog.points.push_back({p.start.x, p.start.y, p.start.z});
  for (std::size_t i = 0; i < blocks; ++i)
    prog.points.push_back({p.blocks[i].x, p.blocks[i].y, p.blocks[i].z});
  return prog;
}
inline Program to_program(const MotionProgram& p) {
  return to_program(p, p.blocks.size());
}

// The golden trace of the first `blocks` blocks (all by default).
inline Trace golden(const MotionProgram& p, std::size_t blocks) {
  return run_buffered_dda(to_program(p, blocks), p.feed, 1 << p.taps_log2);
}
inline Trace golden(const MotionProgram& p) {
  return golden(p, p.blocks.size());
}

// Equal sample by sample; on failure names the first divergence (bdda::first_divergence).
inline ::testing::AssertionResult same_trace(const Trace& expected,
                                             const std::vector<HostSample>& actual) {
  const std::string d = first_divergence(expected, to_trace(actual));
  if (d.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the board differs from the expectation: " << d;
}

// The first `n` samples of `expected`.
inline Trace prefix(const Trace& expected, std::size_t n) {
  Trace t;
  t.samples.assign(expected.samples.begin(),
                   expected.samples.begin() + std::min(n, expected.samples.size()));
  return t;
}

// What the ISR should output when the world changes at known ticks (contract §4 run tick by
// tick with the golden FeedFilter): before tick `end_from`, MAIN has written `written_before`
// entries and E is not set; from tick `end_from` on, E is set; F becomes `new_feed` from tick
// `feed_from` on (0: never). R = entry r of the golden DDA (dda_entries).
struct Schedule {
  int64_t written_before = 0;  // w while E is not set
  uint32_t end_from = 1;       // first tick with E set (1: E from the start)
  uint32_t feed_from = 0;      // first tick with the new F (0: no change)
  int32_t new_feed = 0;
};
struct Expected {
  Trace trace;
  int64_t underruns = 0;
};
inline Expected expected_run(const MotionProgram& p, const Schedule& s) {
  std::vector<Point> blocks;
  for (const auto& b : p.blocks) blocks.push_back({b.x, b.y, b.z});
  const std::vector<Point> entries = dda_entries({p.start.x, p.start.y, p.start.z}, blocks);
  const auto total = static_cast<int64_t>(entries.size()) - 1;  // L
  Expected e;
  if (total == 0) return e;
  FeedFilter filter(p.feed, 1 << p.taps_log2);
  for (uint32_t t = 1; !filter.finished(total); ++t) {
    if (s.feed_from != 0 && t == s.feed_from) filter.set_feed(s.new_feed);
    const bool end_known = t >= s.end_from;
    const FeedFilter::Tick tick =
        filter.tick(end_known ? total : s.written_before, end_known, total);
    e.trace.samples.push_back({t, entries[static_cast<std::size_t>(tick.r)], tick.v});
    if (t > 1000000) break;  // a schedule that never ends the motion
  }
  e.underruns = filter.underruns();
  return e;
}

// The ring-buffer bound of the firmware (docs/contract.md §5): F (N + 1) / 2 <= B - 1 = 8191.
inline int32_t ring_feed_limit(int taps) {
  return static_cast<int32_t>(2 * 8191 / (taps + 1));
}

}  // namespace bdda::sc::fwtest
