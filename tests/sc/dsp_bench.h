// Test benches for the ADSP-21062 model: the DSP with a recording external memory and the
// board timer, or with the real decoder + IDT7024 and a scripted host on the left port.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "adsp21062/adsp21062.h"
#include "bdda/sharc/image.h"
#include "board/external_bus.h"
#include "idt7024/dpram_access.h"
#include "idt7024/idt7024.h"
#include "timer/interval_timer.h"

namespace bdda::sc::test {

using namespace sc_core;

inline sharc::Image test_firmware(const std::string& name) {
  return sharc::load_image(std::string(BDDA_TEST_FIRMWARE_DIR) + "/" + name + ".img");
}

// External memory that answers at once (1 device cycle) and logs every access with its start
// time (kernel time + annotated delay).
class RecordingMemory : public sc_module {
 public:
  struct Access {
    sc_time at;
    uint64_t address;
    uint32_t value;
    bool write;
  };
  tlm_utils::simple_target_socket<RecordingMemory> socket;
  std::vector<Access> log;
  std::map<uint64_t, uint32_t> words;

  explicit RecordingMemory(sc_module_name name) : sc_module(name), socket("socket") {
    socket.register_b_transport(this, &RecordingMemory::b_transport);
  }

  std::vector<Access> writes_to(uint64_t address) const {
    std::vector<Access> out;
    for (const auto& a : log)
      if (a.write && a.address == address) out.push_back(a);
    return out;
  }

 private:
  void b_transport(tlm::tlm_generic_payload& tx, sc_time& delay) {
    uint32_t v = 0;
    if (tx.is_write()) {
      std::memcpy(&v, tx.get_data_ptr(), 4);
      words[tx.get_address()] = v;
    } else {
      v = words[tx.get_address()];
      std::memcpy(tx.get_data_ptr(), &v, 4);
    }
    log.push_back({sc_time_stamp() + delay, tx.get_address(), v, tx.is_write()});
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
  }
};

// DSP + recording memory + timer on IRQ2; IRQ0/IRQ1 tied inactive.
class TimerBench : public sc_module {
 public:
  Adsp21062 dsp;
  IntervalTimer timer;
  RecordingMemory memory;

  TimerBench(sc_module_name name, const sharc::Image& image, sc_time period)
      : sc_module(name), dsp("dsp"), timer("timer", period), memory("memory") {
    dsp.ext.bind(memory.socket);
    dsp.irq[0](low_);
    dsp.irq[1](low_);
    dsp.irq[2](timer.irq);
    dsp.load(image);
  }

 private:
  sc_signal<bool> low_{"low", false};
};

// DSP + decoder + IDT7024; INT_R on IRQ1; `script` runs as the host on the left port.
class DpramBench : public sc_module {
 public:
  Adsp21062 dsp;
  ExternalBus bus;
  Idt7024 dpram;
  tlm_utils::simple_initiator_socket<DpramBench> host;
  std::function<void(DpramBench&)> script;

  DpramBench(sc_module_name name, const sharc::Image& image)
      : sc_module(name), dsp("dsp"), bus("bus"), dpram("dpram", sc_time(25, SC_NS)), host("host") {
    dsp.ext.bind(bus.dsp);
    bus.dpram.bind(dpram.right);
    host.bind(dpram.left);
    dsp.irq[0](low_);
    dsp.irq[1](dpram.int_r);
    dsp.irq[2](low_);
    dsp.load(image);
    SC_HAS_PROCESS(DpramBench);
    SC_THREAD(run_script);
  }

  // One host access of 1 us (an ISA cycle), waited out.
  uint16_t access(bool write, unsigned word, uint16_t value) {
    tlm::tlm_generic_payload tx;
    DpramAccess timing;
    timing.hold = sc_time(1, SC_US);
    sc_time delay = SC_ZERO_TIME;
    const uint16_t bus =
        dpram_word_access(host, tx, write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND,
                          2ull * word, value, timing, delay);
    wait(delay);
    return bus;
  }

 private:
  void run_script() {
    if (script) script(*this);
  }
  sc_signal<bool> low_{"low", false};
};

}  // namespace bdda::sc::test
