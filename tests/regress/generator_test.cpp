// The case generator: deterministic per (seed, k), shards partition the cases, every kind
// appears, and each case lies in its documented ranges (docs/regress.md "Cases").
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "bdda/error.h"
#include "bdda/golden/gcode.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/limits.h"
#include "bdda/regress/expect.h"
#include "bdda/regress/generator.h"

namespace bdda::regress {
namespace {

TEST(RegressGenerator, SameSeedAndIndexGiveTheSameCase) {
  for (std::uint64_t k : {0u, 1u, 17u, 999u})
    EXPECT_EQ(to_json(generate_case(42, k)).dump(), to_json(generate_case(42, k)).dump());
}

TEST(RegressGenerator, CaseDependsOnSeedAndIndex) {
  EXPECT_NE(to_json(generate_case(42, 3)).dump(), to_json(generate_case(43, 3)).dump());
  EXPECT_NE(to_json(generate_case(42, 3)).dump(), to_json(generate_case(42, 4)).dump());
}

TEST(RegressGenerator, ShardsPartitionTheCases) {
  // Shard i/N takes k mod N = i: every k in exactly one shard.
  for (std::uint64_t shards : {1u, 2u, 3u, 7u}) {
    for (std::uint64_t k = 0; k < 100; ++k) {
      int owners = 0;
      for (std::uint64_t i = 0; i < shards; ++i) owners += in_shard(k, i, shards) ? 1 : 0;
      EXPECT_EQ(owners, 1) << "k " << k << " of " << shards << " shards";
    }
  }
}

TEST(RegressGenerator, RingLagBoundIsTheContractsNumber) {
  // docs/contract.md §5: F (N + 1) / 2 <= 8191; N = 16: F <= 963 (963 * 17 = 16371 <= 16382,
  // 964 * 17 = 16388 > 16382). N = 1: 8191 (below DP_FEED_MAX = 32767, which binds nowhere).
  EXPECT_EQ(limits::ring_feed_limit(16), 963);
  EXPECT_EQ(limits::ring_feed_limit(256), 63);  // 63 * 257 = 16191; 64 * 257 = 16448
  EXPECT_EQ(limits::ring_feed_limit(1), 8191);
}

TEST(RegressGenerator, EveryKindAppearsAndStaysInItsRanges) {
  std::set<std::string> kinds;
  for (std::uint64_t k = 0; k < 600; ++k) {
    const Case c = generate_case(7, k);
    kinds.insert(c.kind);
    SCOPED_TRACE(c.name() + " " + c.kind);
    EXPECT_GE(c.board.dsp_clock_mhz, 20);
    EXPECT_LE(c.board.dsp_clock_mhz, 80);
    EXPECT_GE(c.fpga_clock_mhz, 20);
    EXPECT_LE(c.fpga_clock_mhz, 80);
    EXPECT_GE(c.board.wait_states, 0);
    EXPECT_LE(c.board.wait_states, 7);
    EXPECT_GE(c.feed, 1);
    EXPECT_LE(c.feed, 2048);  // the campaign's top (the host's block bandwidth, generator.cpp)
    EXPECT_GE(c.taps, 1);
    if (c.kind != "param") {
      EXPECT_LE(c.taps, 256);
    }
    const Prepared p = prepare(c);
    if (c.kind == "bad_gcode") {
      EXPECT_FALSE(p.program.has_value());
      EXPECT_NE(p.parse_error.find(c.name() + ".nc:"), std::string::npos) << p.parse_error;
      continue;
    }
    ASSERT_TRUE(p.program.has_value()) << p.parse_error << "\n" << c.gcode;
    if (c.kind == "param")
      EXPECT_EQ(c.taps, 2048);
    else if (c.kind == "feed_budget")
      EXPECT_GT(c.feed * (c.taps + 1), 2 * 8191);
    else
      EXPECT_LE(c.feed * (c.taps + 1), 2 * 8191);
    if (c.kind == "oversize_dsp") {
      EXPECT_GE(first_oversize_block(p.start, p.blocks), 0);
    } else {
      EXPECT_EQ(first_oversize_block(p.start, p.blocks), -1);
    }
  }
  for (const char* kind :
       {"g01", "nurbs", "mixed", "feed_budget", "oversize_dsp", "bad_gcode", "abort", "stream",
        "overflow", "feed_override", "param", "long", "bad_command", "starve", "dsp_fault"})
    EXPECT_TRUE(kinds.count(kind)) << kind;
}

TEST(RegressGenerator, ProgramsMoveOneTwoAndThreeAxesAndSomeAreSplit) {
  int axes_seen[4] = {0, 0, 0, 0};
  int split = 0, curves = 0;
  std::set<int> degrees;
  for (std::uint64_t k = 0; k < 400; ++k) {
    const Case c = generate_case(11, k);
    if (c.kind != "g01" && c.kind != "mixed" && c.kind != "nurbs") continue;
    std::istringstream text(c.gcode);
    const Part part = parse_gcode(text, c.name());
    for (const auto& m : part.moves)
      if (const auto* n = std::get_if<NurbsMove>(&m)) {
        ++curves;
        degrees.insert(n->curve.degree());
      }
    const Program program = segment_part(part, c.du);
    const auto plan = plan_blocks(program);
    if (plan.blocks.size() > program.segments()) ++split;
    for (std::size_t i = 1; i < program.points.size(); ++i) {
      int moving = 0;
      for (int a = 0; a < 3; ++a) moving += program.points[i][a] != program.points[i - 1][a];
      ++axes_seen[moving];
    }
  }
  for (int a = 0; a < 4; ++a) EXPECT_GT(axes_seen[a], 0) << a << " moving axes";
  EXPECT_GT(split, 0);
  EXPECT_GT(curves, 0);
  EXPECT_EQ(degrees, (std::set<int>{1, 2, 3, 4, 5}));
}

TEST(RegressCaseFile, RoundTrips) {
  for (std::uint64_t k = 0; k < 50; ++k) {
    const Case c = generate_case(5, k);
    EXPECT_EQ(to_json(case_from_json(to_json(c), "x")).dump(), to_json(c).dump());
  }
}

TEST(RegressCaseFile, RejectsOtherDocuments) {
  EXPECT_THROW(case_from_json(nlohmann::json{{"format", "other"}}, "f.json"), InputError);
  auto j = to_json(generate_case(5, 1));
  j.erase("feed");
  EXPECT_THROW(case_from_json(j, "f.json"), InputError);
}

}  // namespace
}  // namespace bdda::regress
