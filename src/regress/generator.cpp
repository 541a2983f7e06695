// Case generator (docs/regress.md "Cases"). Every number is drawn from the case's own stream in
// a fixed order, so a case depends only on (seed, k).
#include "bdda/regress/generator.h"

#include "bdda/limits.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace bdda::regress {

std::uint64_t Random::next() {
  // splitmix64 (Steele, Lea, Flood 2014): a full-period 64-bit generator with a strong mix.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::int64_t Random::uniform(std::int64_t lo, std::int64_t hi) {
  if (hi <= lo) return lo;
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<std::int64_t>(next() % span);
}

double Random::real(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

bool Random::chance(double p) {
  return real(0, 1) < p;
}

Random case_stream(std::uint64_t seed, std::uint64_t k) {
  Random mix(seed ^ 0x6264646172656772ull);  // "bddaregr"
  const std::uint64_t base = mix.next();
  Random per_case(base ^ (k * 0xD1B54A32D192ED03ull));
  per_case.next();
  return per_case;
}

bool in_shard(std::uint64_t k, std::uint64_t shard, std::uint64_t shards) {
  return shards == 0 || k % shards == shard;
}

namespace {

constexpr std::int64_t kOversizeMin = kMaxBlockDelta + 1;  // one more than contract §2 allows

// BLU as mm with exactly three decimals, so the parser's rounding gives the same BLU back.
std::string mm(std::int64_t blu) {
  const std::int64_t a = blu < 0 ? -blu : blu;
  return fmt::format("{}{}.{:03d}", blu < 0 ? "-" : "", a / 1000, a % 1000);
}

std::string g01(const Point& p) {
  return fmt::format("G01 X{} Y{} Z{}\n", mm(p[0]), mm(p[1]), mm(p[2]));
}

// The DSP's MAIN takes 5-7 cycles per DDA step (firmware/bdda.asm) plus its block and ISR work:
// 12 cycles per step and 6000 per tick keep it ahead of the ISR at every clock of the range.
std::int32_t dsp_speed_feed_max(double clock_mhz, double dt_ms) {
  const double cycles = clock_mhz * 1000 * dt_ms;
  return static_cast<std::int32_t>(std::max(1.0, (cycles - 6000) / 12));
}

// The campaign's feeds stay at most 2048 BLU/tick: the host model delivers each block word over
// a slow ISA bus (isa_access_ns up to about 2 us, draw_timing), so a program of short segments
// at a higher F can need more block words per tick than the host can write in a tick, and the
// board underruns (counted, a property of the program and the host, not a limit the boards can
// refuse up front: docs/contract.md §5). Seed 2026 case 102 (F = 5460, N = 2) showed it.
constexpr std::int32_t kCampaignFeedTop = 2048;

// F log-uniform in 1..max, and exactly max in one case of eight (the ring-lag bound itself).
std::int32_t draw_feed(Random& r, std::int32_t max) {
  if (r.chance(0.125)) return max;
  const double f = std::exp(r.real(0, std::log(static_cast<double>(max) + 1)));
  return std::clamp(static_cast<std::int32_t>(f), 1, max);
}

void draw_timing(Random& r, Case& c) {
  static const int kDt[] = {1, 2, 4};
  static const double kAccess[] = {15, 20, 25, 35, 45, 55};  // IDT7024 speed grades
  c.dt_ms = kDt[r.uniform(0, 2)];
  c.board.dsp_clock_mhz = static_cast<double>(r.uniform(40, 160)) / 2;  // 20-80 MHz
  c.board.quantum_cycles = 1ull << r.uniform(6, 20);
  c.board.wait_states = static_cast<int>(r.uniform(0, 7));
  c.board.dpram_access_ns = kAccess[r.uniform(0, 5)];
  c.board.isa_access_ns = static_cast<double>(r.uniform(10, 60)) * 50;  // 0.5-3 us
  c.board.use_interrupt = r.chance(0.7);
  c.board.poll_us = static_cast<double>(r.uniform(1, 9)) * 100;
  // The FPGA's SRAM strobe of 2 clocks must cover the access time (docs/fpga.md).
  const double fpga_max = std::min(80.0, 2000.0 / c.board.dpram_access_ns);
  c.fpga_clock_mhz =
      static_cast<double>(r.uniform(40, static_cast<std::int64_t>(fpga_max * 2))) / 2;
}

void draw_taps_and_feed(Random& r, Case& c, int max_log2 = 8) {
  c.taps = 1 << r.uniform(0, max_log2);
  c.feed = draw_feed(r, std::min({limits::ring_feed_limit(c.taps), kCampaignFeedTop,
                                  dsp_speed_feed_max(c.board.dsp_clock_mhz, c.dt_ms)}));
}

Point random_start(Random& r) {
  return {static_cast<std::int32_t>(r.uniform(-50000, 50000)),
          static_cast<std::int32_t>(r.uniform(-50000, 50000)),
          static_cast<std::int32_t>(r.uniform(-5000, 5000))};
}

std::string header(const Point& start) {
  return fmt::format("G21 G90 G94\nG00 X{} Y{} Z{}\n", mm(start[0]), mm(start[1]), mm(start[2]));
}

// One G01 move from p: 1, 2 or 3 moving axes (the others stand still), sometimes none
// (zero-length), sometimes one axis oversize (the host splits it, contract §2).
Point line_move(Random& r, const Point& p, std::int64_t share, bool oversize_ok) {
  Point q = p;
  const auto pick = r.uniform(0, 9);
  if (pick == 0) return q;  // zero-length
  const int moving = pick <= 4 ? 1 : pick <= 7 ? 2 : 3;
  const int first = static_cast<int>(r.uniform(0, 2));
  for (int i = 0; i < moving; ++i) {
    const int a = (first + i) % 3;
    q[a] += static_cast<std::int32_t>(r.uniform(-share, share));
  }
  if (oversize_ok && r.chance(0.25)) {
    // A block exactly at the limit of contract §2 (sent as one block, never split).
    const int a = static_cast<int>(r.uniform(0, 2));
    q[a] = p[a] + (r.chance(0.5) ? kMaxBlockDelta : -kMaxBlockDelta);
  } else if (oversize_ok && r.chance(0.15)) {
    const int a = static_cast<int>(r.uniform(0, 2));
    const auto d = r.uniform(kOversizeMin, 70000);
    q[a] = static_cast<std::int32_t>(p[a] + (r.chance(0.5) ? d : -d));
  }
  return q;
}

// A G06.2 NURBS from p: degree 1-5, 0-3 more control points than the order needs, weights
// 0.25-4, clamped knots with random interior knots (docs/contract.md §1 validity rules).
std::string nurbs_move(Random& r, Point& p, std::int64_t reach) {
  const int degree = static_cast<int>(r.uniform(1, 5));
  const int order = degree + 1;
  const int points = order + static_cast<int>(r.uniform(0, 3));
  std::vector<int> interior;
  for (int i = 0; i < points - order; ++i) interior.push_back(static_cast<int>(r.uniform(1, 999)));
  std::sort(interior.begin(), interior.end());
  std::vector<std::string> knots(static_cast<std::size_t>(order), "0");
  for (int k : interior) knots.push_back(fmt::format("0.{:03d}", k));
  auto weight = [&] { return fmt::format("{:.3f}", r.real(0.25, 4.0)); };
  std::string g;
  for (int i = 0; i < points; ++i) {
    if (i > 0)
      for (int a = 0; a < 3; ++a)
        p[a] += static_cast<std::int32_t>(r.uniform(-reach, reach) / (a == 2 ? 4 : 1));
    g += fmt::format("{}K{} X{} Y{} Z{} R{}\n", i == 0 ? fmt::format("G06.2 P{} ", order) : "",
                     knots[static_cast<std::size_t>(i)], mm(p[0]), mm(p[1]), mm(p[2]), weight());
  }
  for (int i = 0; i < order; ++i) g += "K1\n";
  return g;
}

// A program of `lines` G01 moves and `curves` NURBS, sized to about `ticks` ticks at F.
std::string program(Random& r, Case& c, int lines, int curves, std::int64_t ticks) {
  Point p = random_start(r);
  std::string g = header(p);
  const std::int64_t budget = std::max<std::int64_t>(8, c.feed * ticks);
  const int moves = std::max(1, lines + curves);
  const std::int64_t share = std::clamp<std::int64_t>(budget / moves, 2, 30000);
  int curves_left = curves;
  for (int i = 0; i < moves; ++i) {
    const bool curve = curves_left > 0 && (i >= lines || r.chance(0.5));
    if (curve) {
      --curves_left;
      g += nurbs_move(r, p, std::max<std::int64_t>(20, share / 3));
    } else {
      p = line_move(r, p, share, c.feed >= 400);
      g += g01(p);
    }
  }
  if (curves > 0) {
    // Segments: few enough that the host and MAIN keep up (about 10 blocks per tick at most).
    const auto segments = r.uniform(4, std::clamp<std::int64_t>(10 * ticks, 8, 300));
    c.du = 1.0 / static_cast<double>(segments);
  }
  return g + "M30\n";
}

// A valid program with one corrupted line: each corruption is an InputError of the parser.
std::string bad_gcode(Random& r, Case& c) {
  Point p = random_start(r);
  std::string g = header(p);
  const auto how = r.uniform(0, 5);
  const Point q = line_move(r, p, 500, false);
  switch (how) {
    case 0:
      return g + "G07 X1.000\n" + g01(q);  // unsupported G code
    case 1:
      return g + g01(q).substr(0, g01(q).size() - 1) + " Q3\n";  // unknown word
    case 2:
      return g + g01(q) + "G00 X0 Y0\n";  // rapid after a feed move
    case 3:
      return g + "G01 X1e3\n";  // an exponent: not G-code (a second F is overridden by --feed)
    case 4:
      return g + "G06.2 P3 K0 X1.000 Y1.000 R1\nK0 X2.000 Y0 R1\n";  // EOF inside a curve
    default:
      (void)c;
      return g + "G01 X1..5\n";  // malformed number
  }
}

// One straight G01 move along `axis` long enough for at least 20..60 ticks of motion (the
// number drawn is returned): the program of the cases that act during motion (feed override,
// abort, a command that does not fit). Draws taps and feed (at most 16 taps) first.
std::int64_t straight_move_case(Random& r, Case& c, int axis) {
  draw_taps_and_feed(r, c, 4);
  const auto ticks = r.uniform(20, 60);
  Point p = random_start(r);
  c.gcode = header(p);
  p[static_cast<std::size_t>(axis)] += static_cast<std::int32_t>(c.feed * ticks);
  c.gcode += g01(p) + "M30\n";
  return ticks;
}

// A host that sends a command word that does not fit (docs/dpram-protocol.md "When the DSP
// acts"): before cycle start only DP_CMD_START (1) and DP_CMD_ABORT (3) fit, during motion only
// DP_CMD_FEED (2) and DP_CMD_ABORT; anything else, or an unknown word, is DP_E_COMMAND.
void bad_command_case(Random& r, Case& c) {
  c.kind = "bad_command";
  const auto ticks = straight_move_case(r, c, 1);
  const std::int32_t unknown = static_cast<std::int32_t>(r.uniform(4, 0xFFFF));
  if (r.chance(0.3)) {
    c.start_command = r.chance(0.5) ? 2 : unknown;  // instead of DP_CMD_START: no motion
  } else {
    c.extra_command = r.chance(0.5) ? 1 : unknown;  // DP_CMD_START again, during motion
    c.extra_command_after_samples = r.uniform(0, ticks / 2);
  }
}

// A host that stalls feeding: it sends the first block (4 200-8 000 entries: at least B/2, so
// the motion starts) and withholds the second until the ring has run dry. The ring holds E1
// entries and MAIN is ahead of the ISR, so the first underrun is at tick t_u = floor(E1 / F) + 1
// (contract §4 step 1: r_raw = (t - 1) F before it); the host sends the rest at the earliest
// after tick t_u + 1 (docs/regress.md, kind `starve`).
void starve_case(Random& r, Case& c) {
  c.kind = "starve";
  c.taps = 1 << r.uniform(0, 4);
  const std::int32_t max = std::min({limits::ring_feed_limit(c.taps), kCampaignFeedTop,
                                     dsp_speed_feed_max(c.board.dsp_clock_mhz, c.dt_ms)});
  c.feed = static_cast<std::int32_t>(r.uniform(std::min<std::int32_t>(200, max), max));
  Point p = random_start(r);
  c.gcode = header(p);
  const auto e1 = r.uniform(4200, 8000);
  const int a = static_cast<int>(r.uniform(0, 2));
  p[a] += static_cast<std::int32_t>(r.chance(0.5) ? e1 : -e1);  // one axis: l = |delta|
  c.gcode += g01(p);
  const int b = static_cast<int>(r.uniform(0, 2));
  p[b] += static_cast<std::int32_t>(r.uniform(500, 3000));
  c.gcode += g01(p) + "M30\n";
  c.hold_blocks_after = 1;
  c.hold_blocks_until_samples = e1 / c.feed + 2 + r.uniform(0, 5);
}

}  // namespace

Case generate_case(std::uint64_t seed, std::uint64_t k) {
  Random r = case_stream(seed, k);
  Case c;
  c.seed = seed;
  c.index = k;
  draw_timing(r, c);
  const auto pick = r.uniform(0, 99);
  if (pick < 3) {
    // Longer than the ring at a feed below N: the filter's first ticks output v = 0 while MAIN
    // fills all B - 1 free entries (contract §5), so an off-by-one in the ring's room shows.
    c.kind = "long";
    c.taps = 1 << r.uniform(4, 6);
    c.feed = static_cast<std::int32_t>(r.uniform(c.taps / 4, c.taps - 1));
    Point p = random_start(r);
    c.gcode = header(p);
    p[0] += static_cast<std::int32_t>(
        r.uniform(limits::kRingEntries + 100, limits::kRingEntries + 4000));
    c.gcode += g01(p) + "M30\n";
  } else if (pick < 20) {
    c.kind = "g01";
    draw_taps_and_feed(r, c);
    c.gcode = program(r, c, static_cast<int>(r.uniform(1, 6)), 0, r.uniform(3, 40));
  } else if (pick < 23) {
    bad_command_case(r, c);
  } else if (pick < 26) {
    starve_case(r, c);
  } else if (pick < 30) {
    c.kind = "feed_override";
    const auto ticks = straight_move_case(r, c, 1);
    c.feed_override_after_us = c.dt_ms * 1000 * static_cast<double>(r.uniform(3, ticks / 2));
    c.feed_override = std::max(1, c.feed / 2);
  } else if (pick < 32) {
    c.kind = "param";
    draw_taps_and_feed(r, c);
    c.taps = 2 * limits::kMaxTaps;  // n = DP_TAPS_LOG2_MAX + 1: above every path's filter
    c.gcode = program(r, c, 1, 0, 3);
  } else if (pick < 48) {
    c.kind = "nurbs";
    draw_taps_and_feed(r, c);
    c.gcode = program(r, c, 0, 1, r.uniform(3, 40));
  } else if (pick < 60) {
    c.kind = "mixed";
    draw_taps_and_feed(r, c);
    c.gcode = program(r, c, static_cast<int>(r.uniform(1, 3)), static_cast<int>(r.uniform(1, 2)),
                      r.uniform(5, 40));
  } else if (pick < 62) {
    // The DSP's firmware assembled with a fault switch (docs/faults.md): from the fourth tick
    // on, the ISR runs into an illegal word, or overflows the PC or the loop stack.
    c.kind = "dsp_fault";
    static const char* const kFaults[] = {"FAULT_ILLEGAL_OPCODE", "FAULT_PC_STACK_OVERFLOW",
                                          "FAULT_LOOP_STACK_OVERFLOW"};
    c.firmware_fault = kFaults[r.uniform(0, 2)];
    draw_taps_and_feed(r, c, 4);
    c.gcode = program(r, c, static_cast<int>(r.uniform(1, 3)), 0, r.uniform(10, 30));
  } else if (pick < 69) {
    c.kind = "feed_budget";
    c.taps = 1 << r.uniform(3, 5);  // N = 8-32: the bound lies below DP_FEED_MAX
    c.feed =
        static_cast<std::int32_t>(r.uniform(limits::ring_feed_limit(c.taps) + 1, kCampaignFeedTop));
    // Long enough that the RTL core, which has no feed check, reaches full speed with blocks
    // left and underruns (docs/contract.md §5: more than B entries plus the filter's ramps).
    Point p = random_start(r);
    c.gcode = header(p);
    p[0] += static_cast<std::int32_t>(limits::kRingEntries + 4 * c.feed * c.taps);
    c.gcode += g01(p) + "M30\n";
  } else if (pick < 77) {
    c.kind = "oversize_dsp";
    draw_taps_and_feed(r, c, 5);
    c.has_raw_blocks = true;
    c.raw.start = random_start(r);
    const int n = static_cast<int>(r.uniform(2, 8));
    const int bad = static_cast<int>(r.uniform(0, n - 1));
    const std::int64_t share = std::clamp<std::int64_t>(c.feed * r.uniform(3, 20) / n, 2, 30000);
    Point p = c.raw.start;
    c.gcode = header(p);
    for (int i = 0; i < n; ++i) {
      Point q = line_move(r, p, share, false);
      if (i == bad) {
        const int a = static_cast<int>(r.uniform(0, 2));
        const auto d = r.uniform(kOversizeMin, 60000);
        q[a] = static_cast<std::int32_t>(p[a] + (r.chance(0.5) ? d : -d));
      }
      c.raw.blocks.push_back(q);
      c.gcode += g01(q);
      p = q;
    }
    c.gcode += "M30\n";
  } else if (pick < 84) {
    c.kind = "bad_gcode";
    draw_taps_and_feed(r, c);
    c.gcode = bad_gcode(r, c);
  } else if (pick < 90) {
    c.kind = "abort";
    const auto ticks = straight_move_case(r, c, 0);
    c.abort_after_us = c.dt_ms * 1000 * static_cast<double>(r.uniform(3, ticks / 2));
  } else if (pick < 95) {
    c.kind = "stream";
    draw_taps_and_feed(r, c);
    const int lines = static_cast<int>(r.uniform(1, 6));
    c.gcode = program(r, c, lines, 0, r.uniform(3, 20));
    // At most one ring's worth: the fault is then sent with the first blocks, before any is
    // consumed, so every timing sees the same bad counter (docs/faults.md).
    c.corrupt_after_blocks = r.uniform(0, lines);
  } else {
    c.kind = "overflow";
    c.dt_ms = 1;
    c.taps = 1 << r.uniform(0, 4);
    c.feed = static_cast<std::int32_t>(r.uniform(1, 8));
    c.stop_draining_after = r.uniform(0, 30);
    Point p = random_start(r);
    c.gcode = header(p);
    // More ticks than the host takes plus the sample ring's 256 slots.
    p[0] += static_cast<std::int32_t>(c.feed * (c.stop_draining_after + 300));
    c.gcode += g01(p) + "M30\n";
  }
  return c;
}

}  // namespace bdda::regress
