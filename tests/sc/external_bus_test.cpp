// The DSP-side address decoder: SHARC word addresses in the DPRAM window reach the IDT7024's
// right port as 16-bit accesses on the low data bits; timing and BUSY pass through.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "board/external_bus.h"
#include "dpram_protocol.h"
#include "idt7024/dpram_access.h"
#include "idt7024/idt7024.h"

namespace bdda::sc::test {
namespace {

using namespace sc_core;

struct Result {
  uint32_t data = 0;
  sc_time delay;
  sc_time busy_wait;
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
};

class BusBench : public sc_module {
 public:
  Idt7024 dpram{"dpram", sc_time(25, SC_NS)};
  ExternalBus bus{"bus"};
  tlm_utils::simple_initiator_socket<BusBench> dsp{"dsp"};
  tlm_utils::simple_initiator_socket<BusBench> host{"host"};
  std::function<void(BusBench&)> script;

  explicit BusBench(sc_module_name name) : sc_module(name) {
    dsp.bind(bus.dsp);
    bus.dpram.bind(dpram.right);
    host.bind(dpram.left);
    SC_HAS_PROCESS(BusBench);
    SC_THREAD(run);
  }

  // A SHARC access: word address, 32-bit data, 2 cycles of 25 ns.
  Result dsp_access(tlm::tlm_command cmd, uint64_t address, uint32_t value = 0,
                    sc_time offset = SC_ZERO_TIME, unsigned length = 4) {
    unsigned char data[8] = {};
    std::memcpy(data, &value, sizeof value);
    tlm::tlm_generic_payload tx;
    DpramAccess timing;
    timing.hold = sc_time(50, SC_NS);
    timing.clock = sc_time(25, SC_NS);
    set_access(tx, cmd, address, data, length);
    tx.set_extension(&timing);
    Result r;
    r.delay = offset;
    dsp->b_transport(tx, r.delay);
    tx.clear_extension(&timing);
    std::memcpy(&r.data, data, sizeof r.data);
    r.busy_wait = timing.busy_wait;
    r.status = tx.get_response_status();
    return r;
  }
  Result read(uint64_t address, sc_time offset = SC_ZERO_TIME) {
    return dsp_access(tlm::TLM_READ_COMMAND, address, 0, offset);
  }
  Result write(uint64_t address, uint32_t v, sc_time offset = SC_ZERO_TIME) {
    return dsp_access(tlm::TLM_WRITE_COMMAND, address, v, offset);
  }
  void host_write(unsigned word, uint16_t v, sc_time hold) {
    tlm::tlm_generic_payload tx;
    DpramAccess timing;
    timing.hold = hold;
    sc_time delay = SC_ZERO_TIME;
    dpram_word_access(host, tx, tlm::TLM_WRITE_COMMAND, 2ull * word, v, timing, delay);
  }

 private:
  void run() {
    if (script) script(*this);
  }
};

sc_time ns(double v) {
  return sc_time(v, SC_NS);
}

TEST(ExternalBus, MapsTheWindowOntoTheLow16DataBits) {
  BusBench b("b");
  b.script = [](BusBench& b) {
    EXPECT_EQ(b.write(DP_DSP_BASE + 5, 0xABCD1234u).status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.dpram.peek(5), 0x1234);
    b.dpram.poke(0xFFD, 0x8001);
    const Result r = b.read(DP_DSP_BASE + 0xFFD, ns(100));
    EXPECT_EQ(r.data, 0x00008001u);  // zero-extended: the firmware sign-extends if it wants
    EXPECT_EQ(r.delay, ns(150));
  };
  sc_start();
}

TEST(ExternalBus, SemaphoresFollowTheRam) {
  BusBench b("b");
  b.script = [](BusBench& b) {
    const uint64_t sem = DP_DSP_BASE + DP_SEM_WINDOW + DP_SEM_PARAMS;
    b.write(sem, 0);
    EXPECT_EQ(b.read(sem, ns(100)).data, 0u);  // owned
    EXPECT_EQ(b.dpram.semaphore_seen_by(Idt7024::kLeft, DP_SEM_PARAMS), 0xFFFF);
    b.write(sem, 1, ns(200));
    EXPECT_EQ(b.read(DP_DSP_BASE + DP_SEM_WINDOW + 7, ns(300)).data, 0xFFFFu);  // free
  };
  sc_start();
}

TEST(ExternalBus, RejectsWhatDoesNotMapWithoutTouchingTheDpram) {
  BusBench b("b");
  b.script = [](BusBench& b) {
    EXPECT_EQ(b.read(DP_DSP_BASE - 1).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(b.read(DP_DSP_BASE + DP_SEM_WINDOW + DP_SEM_COUNT).status,
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(b.dsp_access(tlm::TLM_READ_COMMAND, DP_DSP_BASE, 0, SC_ZERO_TIME, 8).status,
              tlm::TLM_BURST_ERROR_RESPONSE);
  };
  sc_start();
  EXPECT_EQ(b.dpram.stats(Idt7024::kRight).accesses, 0u);
}

TEST(ExternalBus, PassesTimingAndBusyThrough) {
  BusBench b("b");
  b.script = [](BusBench& b) {
    b.host_write(7, 0x4444, ns(500));  // the host holds word 7 from 0 to 500 ns
    const Result r = b.read(DP_DSP_BASE + 7, ns(110));
    EXPECT_EQ(r.busy_wait, ns(400));  // 390 ns rounded up to 16 cycles of 25 ns
    EXPECT_EQ(r.delay, ns(110 + 400 + 50));
    EXPECT_EQ(r.data, 0x4444u);
    b.write(DP_DSP_BASE + DP_MBOX_TO_HOST, DP_NOTE_SAMPLES, ns(1000));  // INT_L at 1050 ns
    wait(ns(2000));
    EXPECT_TRUE(b.dpram.int_l.read());
  };
  sc_start();
}

TEST(ExternalBus, DebugAccessesMapToo) {
  BusBench b("b");
  b.dpram.poke(0x123, 0xBEEF);
  uint32_t value = 0;
  tlm::tlm_generic_payload tx;
  set_access(tx, tlm::TLM_READ_COMMAND, DP_DSP_BASE + 0x123,
             reinterpret_cast<unsigned char*>(&value), 4);
  EXPECT_EQ(b.dsp->transport_dbg(tx), 4u);
  EXPECT_EQ(value, 0xBEEFu);
}

}  // namespace
}  // namespace bdda::sc::test
