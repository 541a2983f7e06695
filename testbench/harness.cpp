// Verilator C++ harness of bdda_top: one clock per loop, inputs set before the rising edge,
// handshakes decided on the values seen before the edge. Compiled twice: against the RTL's two
// models (bdda_rtl), and with BDDA_RTL_GATE_LEVEL against the synthesized netlist's model
// (tests/rtl/rtl_gate_tests: one model, both Options::model values run it, no FST).
#include "bdda/rtl/harness.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "Vbdda_top.h"
#include "Vbdda_top___024root.h"  // the root's members, for HasClockHistory
// The fast model (Model::fast) is built only beside the checked RTL model; the gate-level and
// coverage builds run their one model for both Options::model values.
#if !defined(BDDA_RTL_GATE_LEVEL) && !defined(BDDA_RTL_COVERAGE)
#define BDDA_RTL_HAS_FAST_MODEL 1
#include "Vbdda_top_fast.h"
#include "Vbdda_top_fast___024root.h"
#endif
#include "bdda/error.h"
#include "bdda/golden/blocks.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "verilated.h"
#ifndef BDDA_RTL_GATE_LEVEL
#include "verilated_fst_c.h"
#endif

namespace bdda::rtl {
namespace {

// Waves in ns of a 50 MHz clock.
constexpr std::uint64_t kHalfPeriodNs = 10;

// Opens FST waves of the model (only the checked RTL model has tracing compiled in).
#ifndef BDDA_RTL_GATE_LEVEL
void open_fst(Vbdda_top& top, VerilatedFstC& fst, const std::string& path) {
  top.trace(&fst, 99);
  fst.open(path.c_str());
  if (!fst.isOpen()) throw InputError(path, 0, 0, "cannot open the file for writing");
}
#ifdef BDDA_RTL_HAS_FAST_MODEL
void open_fst(Vbdda_top_fast&, VerilatedFstC&, const std::string& path) {
  throw ValidationError("FST waves need the checked model (Options::model), not " + path);
}
#endif
using FstWriter = VerilatedFstC;
#else
// The gate-level model has no tracing compiled in (nor the FST writer linked).
struct FstWriter {
  void dump(std::uint64_t) {}
  void close() {}
};
void open_fst(Vbdda_top&, FstWriter&, const std::string& path) {
  throw ValidationError("the gate-level model has no FST tracing: " + path);
}
#endif

// Whether a verilated model keeps the clock's value of its last eval where the harness can
// reach it (Verilator 5's root member __Vtrigrprev__TOP__clk, from which eval() detects the
// posedge). Then a rising edge needs one eval, not two: the eval at clk = 0 in between only
// records clk = 0 there (nothing in bdda_top is clocked on the falling edge) and recomputes the
// outputs that depend on inputs combinationally (only `status`, whose cfg inputs are constant;
// `idle` is a function of the registers). A model without it (another Verilator) takes both
// evals.
template <class Root, class = void>
struct HasClockHistory : std::false_type {};
template <class Root>
struct HasClockHistory<Root, std::void_t<decltype(std::declval<Root&>().__Vtrigrprev__TOP__clk)>>
    : std::true_type {};

template <class Top>
class Bench {
 public:
  Bench(const std::string& fst_path, std::uint32_t seed) : context_(new VerilatedContext) {
    // Every register and RAM word starts random (the checked model is verilated with
    // --x-initial unique): the samples must depend on reset and inputs only.
    context_->randReset(2);
    context_->randSeed(static_cast<int>(seed & 0x7fffffff));
    context_->traceEverOn(!fst_path.empty());
    top_ = std::make_unique<Top>(context_.get(), "TOP");
    if (!fst_path.empty()) {
      fst_ = std::make_unique<FstWriter>();
      open_fst(*top_, *fst_, fst_path);
    }
  }
  ~Bench() {
    if (fst_) fst_->close();
    top_->final();
#ifdef BDDA_RTL_COVERAGE
    // The coverage build (bdda_rtl_cov, docs/regress.md "Coverage"): every run writes its
    // context's counts into $BDDA_RTL_COVERAGE_DIR, merged later by verilator_coverage.
    if (const char* dir = std::getenv("BDDA_RTL_COVERAGE_DIR")) {
      static int serial = 0;
      context_->coveragep()->write(
          fmt::format("{}/rtl-{}-{}.dat", dir, static_cast<long>(::getpid()), serial++).c_str());
    }
#endif
  }
  Top& top() {
    return *top_;
  }

  // Settles the inputs with the clock low (the values the rising edge will see).
  void settle() {
    top_->clk = 0;
    top_->eval();
    ++evals_;
    dump(0);
  }
  void rise() {
    top_->clk = 1;
    top_->eval();
    ++evals_;
    dump(kHalfPeriodNs);
    ++cycles_;
    ++evaluated_;
  }
  // One clock without the eval at clk = 0 (see HasClockHistory): the inputs set since the last
  // eval are applied and the rising edge taken by a single eval. Only without waves.
  void rise_only() {
    if constexpr (HasClockHistory<std::remove_pointer_t<decltype(top_->rootp)>>::value) {
      top_->rootp->__Vtrigrprev__TOP__clk = 0;
      top_->clk = 1;
      top_->eval();
      ++evals_;
      ++cycles_;
      ++evaluated_;
    } else {
      settle();
      rise();
    }
  }
  static constexpr bool kOneEvalPerClock =
      HasClockHistory<std::remove_pointer_t<decltype(std::declval<Top&>().rootp)>>::value;
  // n clocks in which the model is idle: its state does not change, so they are only counted.
  void skip(std::uint64_t n) {
    cycles_ += n;
  }
  std::uint64_t cycles() const {
    return cycles_;
  }
  std::uint64_t evaluated() const {
    return evaluated_;
  }
  std::uint64_t evals() const {
    return evals_;
  }

 private:
  void dump(std::uint64_t offset) {
    if (fst_) fst_->dump(static_cast<std::uint64_t>(cycles_ * 2 * kHalfPeriodNs + offset));
  }
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<FstWriter> fst_;
  std::uint64_t cycles_ = 0;
  std::uint64_t evaluated_ = 0;
  std::uint64_t evals_ = 0;
};

std::int32_t as_int(std::uint32_t bits) {
  return static_cast<std::int32_t>(bits);
}
std::uint32_t as_bits(std::int32_t value) {
  return static_cast<std::uint32_t>(value);
}

// One run at a given period.
template <class Top>
Result simulate(const Point& start, const std::vector<Point>& blocks, const Options& o,
                std::uint32_t period) {
  const int taps_n = taps_log2(o.taps);

  Bench<Top> bench(o.fst_path, o.seed);
  Top& top = bench.top();
  top.cfg_feed = static_cast<std::uint16_t>(o.feed);
  top.cfg_taps_log2 = static_cast<std::uint8_t>(taps_n);
  top.cycle_start = 0;
  top.tick_in = 0;
  top.blk_valid = 0;
  top.out_ready = 0;
  top.rst = 1;
  for (int i = 0; i < 2; ++i) {
    bench.settle();
    bench.rise();
  }
  top.rst = 0;
  // The ISR clears its speed history after reset, one entry per clock (2^MAX_TAPS_LOG2 clocks):
  // let it finish before the first tick, so that a short sampling period does not queue ticks
  // behind the clear (1024 taps need 1024 clocks, more than a period of 128 + 2 F clocks).
  for (int i = 0; i < (1 << kMaxTapsLog2) + 2; ++i) {
    bench.settle();
    bench.rise();
  }
  const std::uint64_t cycle0 = bench.cycles();
  const std::uint64_t evaluated0 = bench.evaluated();
  const std::uint64_t evals0 = bench.evals();
  const bool always_ready = o.out_ready_percent == 100;
  const bool skip_idle = o.skip_idle && o.fst_path.empty() && always_ready;
  // One eval per clock (Bench::rise_only) unless waves are written (they show both edges).
  const bool one_eval = o.one_eval_per_clock && o.fst_path.empty() && Bench<Top>::kOneEvalPerClock;

  std::mt19937 random(o.seed);
  std::uniform_int_distribution<int> percent(1, 100);
  top.out_ready = always_ready;
  Result result;
  result.clocks_per_tick = period;
  result.block_clocks.reserve(blocks.size() + 1);
  std::size_t next = 0;  // beat 0 is P0, beat i is blocks[i - 1]
  const std::size_t beats = blocks.size() + 1;
  std::size_t offered = beats + 1;  // the beat the block inputs hold (none yet)
  // Watchdog: something must move (a block taken, an entry written, a sample out) at least once
  // every few ticks. Tested after every evaluated clock and after every skip, so that it counts
  // skipped clocks too: a skip that never ends (say, one over the tick's clock) throws after
  // about `patience` clocks instead of hanging.
  const std::uint64_t patience = 16ull * period + 100000;
  std::uint64_t last_progress = 0;
  std::uint32_t last_written = 0;
  std::uint64_t phase = 0;  // clocks into the current sampling period
  const auto stalled = [&]() {
    throw std::runtime_error(fmt::format(
        "rtl: no progress for {} clocks at clock {} (status 0x{:02x}, {} entries written, "
        "{} blocks of {} sent, {} samples)",
        patience, bench.cycles() - cycle0, top.status, top.entries_written, next > 0 ? next - 1 : 0,
        blocks.size(), result.trace.samples.size()));
  };

  for (;;) {
    const std::uint64_t now = bench.cycles() - cycle0;
    top.cycle_start = now == 0;
    top.tick_in = ++phase == period;
    if (phase == period) phase = 0;
    // The beat on offer; the model keeps its inputs, so they are written only when it changes.
    if (next != offered) {
      offered = next;
      if (next < beats) {
        const Point& p = next == 0 ? start : blocks[next - 1];
        top.blk_valid = 1;
        top.blk_x = as_bits(p[0]);
        top.blk_y = as_bits(p[1]);
        top.blk_z = as_bits(p[2]);
        top.blk_last = next + 1 == beats;
      } else {
        top.blk_valid = 0;
      }
    }
    // Drawn per clock only for a consumer that is not always ready (set once below otherwise).
    if (!always_ready) top.out_ready = percent(random) <= o.out_ready_percent;
    // The outputs read below depend on the registers only (idle too: bdda_top.v), so the last
    // eval left them as the edge will see them.
    if (!one_eval) bench.settle();
    const bool block_taken = top.blk_valid && top.blk_ready;
    const bool sample_taken = top.out_valid && top.out_ready;
    if (sample_taken) {
      result.trace.samples.push_back({static_cast<std::int64_t>(top.out_t),
                                      {as_int(top.out_x), as_int(top.out_y), as_int(top.out_z)},
                                      static_cast<std::int32_t>(top.out_v)});
      result.sample_clocks.push_back(now);
    }
    const bool done = (top.status & 2u) != 0 && !top.out_valid;
    if (done) break;
    // `idle` holds unless tick_in, cycle_start or a block handshake comes at the edge: none
    // does here (phase != 0, now != 0, !block_taken). now != 0 is implied today (P0 is taken
    // at clock 0, tests/rtl/skip_idle_test.cpp), kept for a harness that offers P0 later.
    if (skip_idle && top.idle && now != 0 && phase != 0 && !block_taken) {
      // Clocks phase .. period - 1 change nothing (the block on offer stays offered, no tick
      // comes): count them and go on with the tick's clock.
      bench.skip(period - phase);
      phase = period - 1;
      if (bench.cycles() - cycle0 - last_progress > patience) stalled();
      continue;
    }
    if (one_eval)
      bench.rise_only();
    else
      bench.rise();
    if (block_taken) {
      ++next;
      result.block_clocks.push_back(now);
    }
    if (block_taken || sample_taken || top.entries_written != last_written) {
      last_written = top.entries_written;
      last_progress = now;
    }
    if (now - last_progress > patience) stalled();
  }
  result.clock_cycles = bench.cycles() - cycle0;
  result.evaluated_cycles = bench.evaluated() - evaluated0;
  result.model_evals = bench.evals() - evals0;
  result.entries = top.entries_written;
  result.underruns = top.underruns;
  result.rejected_blocks = top.rejected_blocks;
  result.tick_overruns = top.tick_overruns;
  result.stream_overflows = top.stream_overflows;
  result.status = top.status;
  result.trace.underruns = result.underruns;
  return result;
}

}  // namespace

std::uint32_t auto_clocks_per_tick(const Point& start, const std::vector<Point>& blocks,
                                   std::int32_t feed) {
  std::vector<std::uint64_t> lengths, costs;  // per block: l and MAIN's clocks
  std::uint64_t cost = 0;
  std::uint64_t entries = 0;
  Point a = start;
  for (const Point& end : blocks) {
    std::uint64_t s = 0;
    bool within = true;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t d = static_cast<std::int64_t>(end[k]) - a[k];
      within = within && d >= -kMaxBlockDelta && d <= kMaxBlockDelta;
      // Squared only within the limit (|d| <= 32767): a rejected block's d may reach 2^32,
      // whose square does not fit 64 bits.
      if (within) s += static_cast<std::uint64_t>(d * d);
    }
    const std::uint32_t l = within ? integer_length(static_cast<std::uint32_t>(s)) : 0;
    if (within) a = end;  // a rejected block leaves the position where it was
    lengths.push_back(l);
    costs.push_back(std::max<std::uint64_t>(l, kBlockClocks));
    entries += l;
    cost += costs.back();
  }
  // MAIN's cost per entry: over the whole program, and over every stretch of consecutive blocks
  // with at least kAutoWindow entries (a run of short blocks, e.g. a tight arc, costs more per
  // entry than the average; the ring's head start absorbs only shorter bursts). The worst ratio
  // counts.
  std::uint64_t worst_cost = cost, worst_entries = entries;
  std::uint64_t window_cost = 0, window_entries = 0;
  for (std::size_t i = 0, j = 0; j < lengths.size(); ++j) {
    window_cost += costs[j];
    window_entries += lengths[j];
    while (i < j && window_entries - lengths[i] >= kAutoWindow) {
      window_cost -= costs[i];
      window_entries -= lengths[i];
      ++i;
    }
    if (window_entries >= kAutoWindow &&
        window_cost * worst_entries > worst_cost * window_entries) {
      worst_cost = window_cost;
      worst_entries = window_entries;
    }
  }
  const auto f = static_cast<std::uint64_t>(feed);
  const std::uint64_t rate =
      worst_entries == 0 ? 0 : (5 * f * worst_cost + 4 * worst_entries - 1) / (4 * worst_entries);
  return static_cast<std::uint32_t>(128 + std::max<std::uint64_t>(2 * f, rate));
}

Result run_blocks(const Point& start, const std::vector<Point>& blocks, const Options& o) {
  // Everything is checked before the model runs, each refusal with its bound.
  limits::check_feed(o.feed);
  limits::check_taps(o.taps);  // the model is verilated with MAX_TAPS_LOG2 = kMaxTapsLog2
  if (o.check_ring_budget) limits::check_ring(o.feed, o.taps);
  if (o.out_ready_percent < 1 || o.out_ready_percent > 100)
    throw ValidationError("out_ready_percent must be 1..100");
  if (o.clocks_per_tick != 0 && o.clocks_per_tick < min_clocks_per_tick(o.feed))
    throw ValidationError(fmt::format(
        "{} clocks per tick is below the ISR's work of a tick at F = {}: at least F + {} = {}",
        o.clocks_per_tick, o.feed, kIsrClocks, min_clocks_per_tick(o.feed)));
  const std::uint32_t period =
      o.clocks_per_tick != 0 ? o.clocks_per_tick : auto_clocks_per_tick(start, blocks, o.feed);
#ifdef BDDA_RTL_HAS_FAST_MODEL
  if (o.model == Model::fast) return simulate<Vbdda_top_fast>(start, blocks, o, period);
#endif
  return simulate<Vbdda_top>(start, blocks, o, period);
}

Result run_program(const Program& program, const Options& options) {
  const BlockPlan plan = plan_blocks(program);
  return run_blocks(plan.start, plan.blocks, options);
}

}  // namespace bdda::rtl
