#include "board/external_bus.h"

#include <cstring>

#include "idt7024/dpram_access.h"

namespace bdda::sc {

ExternalBus::ExternalBus(sc_core::sc_module_name name, uint32_t dpram_base)
    : sc_module(name), dsp("dsp"), dpram("dpram"), base_(dpram_base) {
  dsp.register_b_transport(this, &ExternalBus::b_transport);
  dsp.register_transport_dbg(this, &ExternalBus::transport_dbg);
}

bool ExternalBus::map(tlm::tlm_generic_payload& outer, tlm::tlm_generic_payload& inner,
                      unsigned char* lanes) {
  if (outer.get_data_length() != 4 || outer.get_streaming_width() != 4 ||
      outer.get_byte_enable_ptr() != nullptr) {
    outer.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return false;
  }
  const uint64_t address = outer.get_address();
  if (address < base_ || address - base_ >= kWindowWords) {
    outer.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return false;
  }
  uint32_t value = 0;
  std::memcpy(&value, outer.get_data_ptr(), sizeof value);
  lanes[0] = static_cast<unsigned char>(value);
  lanes[1] = static_cast<unsigned char>(value >> 8);
  inner.set_command(outer.get_command());
  inner.set_address(2 * (address - base_));
  inner.set_data_ptr(lanes);
  inner.set_data_length(2);
  inner.set_streaming_width(2);
  inner.set_byte_enable_ptr(nullptr);
  inner.set_dmi_allowed(false);
  inner.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  return true;
}

void ExternalBus::finish(tlm::tlm_generic_payload& outer, const tlm::tlm_generic_payload& inner,
                         const unsigned char* lanes) {
  if (outer.is_read() && !inner.is_response_error()) {
    const uint32_t value = static_cast<uint32_t>(lanes[0]) | (static_cast<uint32_t>(lanes[1]) << 8);
    std::memcpy(outer.get_data_ptr(), &value, sizeof value);
  }
  outer.set_response_status(inner.get_response_status());
  outer.set_dmi_allowed(false);
}

void ExternalBus::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  tlm::tlm_generic_payload inner;
  unsigned char lanes[2];
  if (!map(tx, inner, lanes)) return;
  DpramAccess* timing = tx.get_extension<DpramAccess>();
  if (timing != nullptr) inner.set_extension(timing);
  dpram->b_transport(inner, delay);
  if (timing != nullptr) inner.clear_extension(timing);  // owned by the DSP's payload
  finish(tx, inner, lanes);
}

unsigned ExternalBus::transport_dbg(tlm::tlm_generic_payload& tx) {
  tlm::tlm_generic_payload inner;
  unsigned char lanes[2];
  if (!map(tx, inner, lanes)) return 0;
  const unsigned n = dpram->transport_dbg(inner);
  finish(tx, inner, lanes);
  return n == 2 ? 4 : 0;
}

}  // namespace bdda::sc
