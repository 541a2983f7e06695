// The verilated model first: verilated.h switches to SystemC time when it sees SystemC's
// headers, and this model keeps its own (the wrapper counts clocks).
// Compiled twice: against the RTL's model (bdda_sc_fpga) and, with BDDA_FPGA_GATE_LEVEL,
// against the synthesized netlist's model (tests/fpga/fpga_gate_tests), which has no tracing.
#include "Vbdda_board_top.h"
#include "verilated.h"
#ifndef BDDA_FPGA_GATE_LEVEL
#include "verilated_fst_c.h"
#endif
// (the order above matters)
#include "fpga/fpga_bdda.h"

#include <cstdlib>
#include <cstring>

#include <string>

#include "idt7024/dpram_access.h"
#include "idt7024/idt7024.h"

namespace bdda::sc {

using namespace sc_core;

#ifdef BDDA_FPGA_GATE_LEVEL
namespace {
struct VerilatedFstC {  // the gate-level model has no tracing: FpgaBdda refuses an FST path
  void dump(uint64_t) {}
  void close() {}
  void open(const char*) {}
  bool isOpen() const { return false; }
};
void trace_into(Vbdda_board_top&, VerilatedFstC&) {}
}  // namespace
#else
namespace {
void trace_into(Vbdda_board_top& top, VerilatedFstC& fst) {
  top.trace(&fst, 99);
}
}  // namespace
#endif

struct FpgaBdda::Model {
  explicit Model(bool tracing) {
    context.traceEverOn(tracing);
    // The mutation switches of rtl/fpga are plusargs (docs/regress.md "Mutation score"):
    // BDDA_MUTATION=MUT_FPGA_... turns one on; without it the model has none. (Verilator needs
    // the arguments before the model's first $test$plusargs, even when there are none.)
    const char* m = std::getenv("BDDA_MUTATION");
    const std::string arg =
        m && std::strncmp(m, "MUT_FPGA_", 9) == 0 ? std::string("+") + m : std::string();
    const char* argv[] = {"bdda", arg.c_str()};
    context.commandArgs(arg.empty() ? 1 : 2, argv);
  }
  VerilatedContext context;
  Vbdda_board_top top{&context};
  std::unique_ptr<VerilatedFstC> fst;
  uint64_t half_period_ns = 0;  // FST time unit: 1 ns (--timescale 1ns/1ns)
};

namespace {
// The run-ahead never goes further than this past SystemC time, so that sc_start(limit) and
// sc_stop() are seen even when no other process has an event pending.
const sc_time kMaxRunAhead(1, SC_MS);
constexpr unsigned kResetClocks = 4;
}  // namespace

sc_time FpgaBdda::edge_time(uint64_t n) const {
  return sc_time::from_value(clock_.value() * n);
}

FpgaBdda::FpgaBdda(sc_module_name name, sc_time clock, bool skip_idle, const std::string& fst_path)
    : sc_module(name),
      socket("socket"),
      timer_irq("timer_irq"),
      int_r("int_r"),
      clock_(clock),
      skip_idle_(skip_idle),
      model_(std::make_unique<Model>(!fst_path.empty())) {
  if (clock_ <= SC_ZERO_TIME) SC_REPORT_FATAL("bdda/fpga", "the FPGA clock period must be > 0");
  if (!fst_path.empty()) {
    model_->fst = std::make_unique<VerilatedFstC>();
    trace_into(model_->top, *model_->fst);
    model_->fst->open(fst_path.c_str());
    if (!model_->fst->isOpen())
      SC_REPORT_FATAL("bdda/fpga", ("cannot open " + fst_path + " for writing").c_str());
    model_->half_period_ns = static_cast<uint64_t>(clock_.to_seconds() * 0.5e9 + 0.5);
  }
  SC_HAS_PROCESS(FpgaBdda);
  SC_THREAD(run);
  SC_METHOD(watch_timer);
  sensitive << timer_irq;
  dont_initialize();
}

FpgaBdda::~FpgaBdda() {
  model_->top.final();
  if (model_->fst) model_->fst->close();
}

uint16_t FpgaBdda::dp_status() const {
  return static_cast<uint16_t>(model_->top.dp_status);
}
uint16_t FpgaBdda::dp_error() const {
  return static_cast<uint16_t>(model_->top.dp_error);
}
uint8_t FpgaBdda::core_status() const {
  return static_cast<uint8_t>(model_->top.core_status);
}

// One rising and one falling clock edge; the pins sampled at the rising edge are set before.
void FpgaBdda::edge() {
  auto& top = model_->top;
  top.sram_busy_n = busy_left_ == 0;
  top.clk = 1;
  top.eval();
  if (model_->fst) model_->fst->dump((2 * cycles_ + 2) * model_->half_period_ns);
  if (busy_left_ > 0) --busy_left_;
  top.clk = 0;
  top.eval();
  if (model_->fst) model_->fst->dump((2 * cycles_ + 3) * model_->half_period_ns);
  ++cycles_;
  ++evaluated_;
}

void FpgaBdda::sample_inputs() {
  timer_in_ = timer_irq.read();
  // The value sampled here is the one the next evaluated edges see (run(): the pins cannot
  // change before them).
  if (timer_in_) timer_seen_at_ = sc_core::sc_time_stamp();
  int_r_in_ = int_r.read();
  model_->top.timer_n = !timer_in_;
  model_->top.int_r_n = !int_r_in_;
}

// Times, not flags: the sampling thread and this method may run in either order within one
// delta cycle of the same instant.
void FpgaBdda::watch_timer() {
  if (timer_irq.read()) {
    timer_rose_at_ = sc_core::sc_time_stamp();
  } else if (!(timer_seen_at_ >= timer_rose_at_)) {
    ++lost_timer_pulses_;
  }
}

// CE or SEM has just gone low at the edge cycles_: the access starts at that edge's time.
void FpgaBdda::bus_cycle() {
  auto& top = model_->top;
  const sc_time start = edge_time(cycles_);
  if (start > sc_core::sc_time_stamp()) wait(start - sc_core::sc_time_stamp());

  const bool sem = !top.sram_sem_n;
  const bool write = !top.sram_rw_n;
  const unsigned addr = top.sram_addr;
  // The chip's byte address of word w is 2w; the semaphore latches sit at 0x2000 + 2n.
  const uint64_t byte_address = sem ? 2ull * (Idt7024::kSemaphoreWord + (addr & 7u)) : 2ull * addr;
  const uint16_t out = top.sram_dq_out;
  tlm::tlm_generic_payload tx;
  DpramAccess timing;
  timing.hold = clock_ * static_cast<double>(kStrobeClocks);
  timing.clock = clock_;
  sc_time delay = SC_ZERO_TIME;
  const uint16_t value =
      dpram_word_access(socket, tx, write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND,
                        byte_address, out, timing, delay);
  if (!tx.is_response_ok())
    SC_REPORT_ERROR("bdda/fpga", ("DPRAM access failed: " + tx.get_response_string()).c_str());
  ++accesses_;
  // FNV-1a over (start clock, address, direction, data) of every bus cycle.
  for (const uint64_t v : {cycles_, byte_address, uint64_t{write}, uint64_t{value}}) {
    bus_digest_ ^= v;
    bus_digest_ *= 1099511628211ull;
  }
  // BUSY held the access this long: the pin is asserted for as many clock edges.
  const double busy_clocks = timing.busy_wait / clock_;
  busy_left_ = static_cast<unsigned>(busy_clocks);
  if (static_cast<double>(busy_left_) < busy_clocks) ++busy_left_;
  if (busy_left_ > 0) ++busy_stalls_;
  if (!write) top.sram_dq_in = value;
}

// The design has nothing to do until the timer pin or INT_R changes: sleep on them and skip the
// clocks in between (its state does not change while the pins do not).
void FpgaBdda::sleep_while_idle() {
  const sc_time at = edge_time(cycles_);
  if (at > sc_core::sc_time_stamp()) wait(at - sc_core::sc_time_stamp());
  if (timer_irq.read() == timer_in_ && int_r.read() == int_r_in_)
    wait(timer_irq.value_changed_event() | int_r.value_changed_event());
  const auto now_clocks = static_cast<uint64_t>(sc_core::sc_time_stamp() / clock_);
  if (now_clocks > cycles_) cycles_ = now_clocks;
}

void FpgaBdda::run() {
  auto& top = model_->top;
  top.rst = 1;
  top.sram_dq_in = 0;
  sample_inputs();
  for (unsigned i = 0; i < kResetClocks; ++i) edge();
  top.rst = 0;
  bool ce_n = true, sem_n = true;
  for (;;) {
    // Catch SystemC up when the next edge lies beyond the next board event.
    const sc_time next_edge = edge_time(cycles_ + 1);
    const sc_time now = sc_core::sc_time_stamp();
    if (next_edge > now + sc_time_to_pending_activity()) wait(next_edge - now);
    sample_inputs();
    sc_time horizon = sc_core::sc_time_stamp() + sc_time_to_pending_activity();
    if (horizon > sc_core::sc_time_stamp() + kMaxRunAhead)
      horizon = sc_core::sc_time_stamp() + kMaxRunAhead;
    // The pins cannot change before the horizon: run the clocks up to it.
    do {
      edge();
      const bool cycle_start = (ce_n && !top.sram_ce_n) || (sem_n && !top.sram_sem_n);
      ce_n = top.sram_ce_n;
      sem_n = top.sram_sem_n;
      if (cycle_start) {
        bus_cycle();
        break;
      }
      if (skip_idle_ && top.idle) {
        sleep_while_idle();
        break;
      }
    } while (edge_time(cycles_ + 1) <= horizon);
  }
}

}  // namespace bdda::sc
