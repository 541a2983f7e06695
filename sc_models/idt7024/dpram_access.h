// A TLM-2.0 extension that tells the IDT7024 how an initiator drives its port and tells the
// initiator how long BUSY held it. Optional: without it an access lasts the chip's access time.
#pragma once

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

}  // namespace bdda::sc
