// A TLM-2.0 extension that tells the IDT7024 how an initiator drives its port and tells the
// initiator how long BUSY held it. Optional: without it an access lasts the chip's access time.
// Also the one place that builds a generic payload for the chip (models, tests and benches).
#pragma once

#include <cstdint>
#include <systemc>
#include <tlm>

namespace bdda::sc {

struct DpramAccess : tlm::tlm_extension<DpramAccess> {
  // In: how long the initiator keeps CE low and the address stable (its bus cycle, e.g.
  // (1 + wait states) DSP cycles). Zero means the chip's access time.
  sc_core::sc_time hold = sc_core::SC_ZERO_TIME;
  // In: the initiator's clock period. The initiator samples its ready line (the SHARC's ACK,
  // the ISA bus's IOCHRDY) on clock edges, so a BUSY stall is rounded up to whole periods.
  // Zero means no rounding.
  sc_core::sc_time clock = sc_core::SC_ZERO_TIME;
  // Out: how long this access waited on BUSY (zero when it won or did not collide).
  sc_core::sc_time busy_wait = sc_core::SC_ZERO_TIME;

  tlm::tlm_extension_base* clone() const override { return new DpramAccess(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    *this = static_cast<const DpramAccess&>(other);
  }
};

// Makes `tx` a fresh access of `length` bytes at byte `address` with data at `data`: no byte
// enables, no DMI, response "incomplete" (TLM-2.0 base protocol rules for a reused payload).
inline void set_access(tlm::tlm_generic_payload& tx, tlm::tlm_command cmd, std::uint64_t address,
                       unsigned char* data, unsigned length) {
  tx.set_command(cmd);
  tx.set_address(address);
  tx.set_data_ptr(data);
  tx.set_data_length(length);
  tx.set_streaming_width(length);
  tx.set_byte_enable_ptr(nullptr);
  tx.set_byte_enable_length(0);
  tx.set_dmi_allowed(false);
  tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
}

// One 16-bit access of the IDT7024 at byte `address` (word w is at 2w, little-endian) through
// anything with b_transport (a socket, or a pointer to an interface): `timing` is attached for
// the call, `delay` is annotated. Returns the word on the bus afterwards (read: the data).
// The caller checks tx's response.
template <class Port>
std::uint16_t dpram_word_access(Port& port, tlm::tlm_generic_payload& tx, tlm::tlm_command cmd,
                                std::uint64_t address, std::uint16_t value, DpramAccess& timing,
                                sc_core::sc_time& delay) {
  unsigned char data[2] = {static_cast<unsigned char>(value),
                           static_cast<unsigned char>(value >> 8)};
  set_access(tx, cmd, address, data, 2);
  tx.set_extension(&timing);
  port->b_transport(tx, delay);
  tx.clear_extension(&timing);
  tx.set_data_ptr(nullptr);  // `data` dies here
  return static_cast<std::uint16_t>(data[0] | (data[1] << 8));
}

}  // namespace bdda::sc
