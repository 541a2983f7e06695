// Test bench for the IDT7024 alone: two initiators (host on the left port, DSP on the right)
// driven by a script in one SC_THREAD, and a monitor that records every pin edge.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "idt7024/dpram_access.h"
#include "idt7024/idt7024.h"

namespace bdda::sc::test {

using namespace sc_core;
using Edges = std::vector<std::pair<sc_time, bool>>;

struct AccessResult {
  uint16_t data = 0;
  sc_time delay;  // annotated delay after the transport (start offset + wait + hold)
  sc_time busy_wait;
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
};

struct AccessSpec {
  sc_time offset = SC_ZERO_TIME;  // start = now + offset (the initiator's local time)
  sc_time hold = SC_ZERO_TIME;    // zero: the chip's access time
  sc_time clock = SC_ZERO_TIME;
  unsigned length = 2;
  std::vector<unsigned char> byte_enables;  // empty: all lanes
};

class Idt7024Bench : public sc_module {
 public:
  Idt7024 dpram;
  tlm_utils::simple_initiator_socket<Idt7024Bench> host;
  tlm_utils::simple_initiator_socket<Idt7024Bench> dsp;
  std::function<void(Idt7024Bench&)> script;
  Edges int_l_edges, int_r_edges, busy_l_edges, busy_r_edges;

  explicit Idt7024Bench(sc_module_name name, sc_time access_time = sc_time(25, SC_NS))
      : sc_module(name), dpram("dpram", access_time), host("host"), dsp("dsp") {
    host.bind(dpram.left);
    dsp.bind(dpram.right);
    SC_HAS_PROCESS(Idt7024Bench);
    SC_THREAD(run);
    SC_METHOD(monitor);
    sensitive << dpram.int_l << dpram.int_r << dpram.busy_l << dpram.busy_r;
    dont_initialize();
  }

  AccessResult access(Idt7024::Port port, tlm::tlm_command cmd, uint64_t address,
                      uint16_t value = 0, const AccessSpec& spec = AccessSpec()) {
    unsigned char data[2] = {static_cast<unsigned char>(value),
                             static_cast<unsigned char>(value >> 8)};
    tlm::tlm_generic_payload tx;
    DpramAccess ext;
    ext.hold = spec.hold;
    ext.clock = spec.clock;
    set_access(tx, cmd, address, data, spec.length);
    std::vector<unsigned char> be = spec.byte_enables;
    if (!be.empty()) {
      tx.set_byte_enable_ptr(be.data());
      tx.set_byte_enable_length(static_cast<unsigned>(be.size()));
    }
    tx.set_extension(&ext);
    sc_time delay = spec.offset;
    (port == Idt7024::kLeft ? host : dsp)->b_transport(tx, delay);
    tx.clear_extension(&ext);
    AccessResult r;
    r.data = static_cast<uint16_t>(data[0] | (spec.length == 2 ? data[1] << 8 : 0));
    r.delay = delay;
    r.busy_wait = ext.busy_wait;
    r.status = tx.get_response_status();
    return r;
  }
  // Word helpers (word index, not byte address).
  AccessResult write(Idt7024::Port p, unsigned word, uint16_t v, const AccessSpec& s = {}) {
    return access(p, tlm::TLM_WRITE_COMMAND, 2ull * word, v, s);
  }
  AccessResult read(Idt7024::Port p, unsigned word, const AccessSpec& s = {}) {
    return access(p, tlm::TLM_READ_COMMAND, 2ull * word, 0, s);
  }

 private:
  void run() {
    if (script) script(*this);
  }
  void monitor() {
    const sc_time now = sc_time_stamp();
    auto note = [&](Edges& e, const sc_signal<bool>& s) {
      if (s.event()) e.emplace_back(now, s.read());
    };
    note(int_l_edges, dpram.int_l);
    note(int_r_edges, dpram.int_r);
    note(busy_l_edges, dpram.busy_l);
    note(busy_r_edges, dpram.busy_r);
  }
};

inline sc_time ns(double v) {
  return sc_time(v, SC_NS);
}

}  // namespace bdda::sc::test
