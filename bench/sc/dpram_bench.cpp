// IDT7024 transactions per host second: the DSP port runs temporally decoupled (quantum
// keeper, 1 us quantum) doing 50 ns reads and writes over the sample ring, while the host port
// does one 1 us ISA cycle at a time on the block ring, as on the board.
#include <benchmark/benchmark.h>

#include <memory>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include <systemc>
#include <tlm>

#include "idt7024/dpram_access.h"
#include "idt7024/idt7024.h"

namespace {

using namespace sc_core;
using bdda::sc::DpramAccess;
using bdda::sc::Idt7024;

class DpramLoad : public sc_module {
 public:
  Idt7024 dpram{"dpram", sc_time(25, SC_NS)};
  tlm_utils::simple_initiator_socket<DpramLoad> host{"host"};
  tlm_utils::simple_initiator_socket<DpramLoad> dsp{"dsp"};
  uint64_t transactions = 0;

  explicit DpramLoad(sc_module_name name) : sc_module(name) {
    host.bind(dpram.left);
    dsp.bind(dpram.right);
    SC_HAS_PROCESS(DpramLoad);
    SC_THREAD(dsp_side);
    SC_THREAD(host_side);
  }

 private:
  void transfer(tlm_utils::simple_initiator_socket<DpramLoad>& s, tlm::tlm_command cmd,
                unsigned word, sc_time hold, sc_time& delay) {
    tlm::tlm_generic_payload tx;
    DpramAccess timing;
    timing.hold = hold;
    timing.clock = hold;
    dpram_word_access(s, tx, cmd, 2ull * word, static_cast<uint16_t>(word & 0xFF), timing, delay);
    ++transactions;
  }
  void dsp_side() {
    tlm_utils::tlm_quantumkeeper qk;
    qk.set_global_quantum(sc_time(1, SC_US));
    qk.reset();
    for (unsigned i = 0;; ++i) {
      sc_time delay = qk.get_local_time();
      transfer(dsp, (i & 1) ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND, 0x400 + (i & 0x7FF),
               sc_time(50, SC_NS), delay);
      qk.set(delay);
      if (qk.need_sync()) qk.sync();
    }
  }
  void host_side() {
    for (unsigned i = 0;; ++i) {
      sc_time delay = SC_ZERO_TIME;
      transfer(host, (i & 1) ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND, 0x40 + (i & 0x2FF),
               sc_time(1, SC_US), delay);
      wait(delay);
    }
  }
};

void BM_Idt7024Transactions(benchmark::State& state) {
  static auto load = std::make_unique<DpramLoad>("load");
  const uint64_t before = load->transactions;
  const sc_time step(100, SC_US);
  for (auto _ : state) sc_start(step);
  const double transactions = static_cast<double>(load->transactions - before);
  state.SetItemsProcessed(static_cast<int64_t>(transactions));
  state.counters["transactions_per_s"] =
      benchmark::Counter(transactions, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_host_s"] =
      benchmark::Counter(step.to_seconds() * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Idt7024Transactions);

}  // namespace
