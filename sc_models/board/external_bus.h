// The board's address decoder on the DSP side: SHARC external-port accesses to the DPRAM
// window become IDT7024 right-port accesses (firmware/dpram_protocol.h, "Where the DSP sees
// the DPRAM").
//
// Target side (`dsp`), the convention for the ADSP-21062 model: TLM address = SHARC word
// address, data length 4 = one 32-bit data word (host byte order, bits 31..0). Word
// DP_DSP_BASE + w (w < 0x1000) is DPRAM word w, DP_DSP_BASE + 0x1000 + n is semaphore n.
// The DPRAM sits on the low 16 data bits: a read returns the word zero-extended, a write
// stores bits 15..0. Any other address or length is answered with the TLM error response
// (address / burst error) and reaches no device.
//
// The annotated delay and the DpramAccess extension (hold, clock, busy_wait) pass through
// unchanged, so the DPRAM arbitrates on the DSP's true access time and the DSP model learns
// how long BUSY held it. A DSP access therefore costs (busy_wait + hold); in cycles that is
// the device's ACK-determined length, which the core combines with the WAIT register.
#pragma once

#include <cstdint>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "dpram_protocol.h"

namespace bdda::sc {

class ExternalBus : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<ExternalBus> dsp;       // from the ADSP-21062 model
  tlm_utils::simple_initiator_socket<ExternalBus> dpram;  // to the IDT7024 right port

  explicit ExternalBus(sc_core::sc_module_name name, uint32_t dpram_base = DP_DSP_BASE);

  uint32_t dpram_base() const { return base_; }

 private:
  static constexpr uint32_t kWindowWords = DP_SEM_WINDOW + DP_SEM_COUNT;  // RAM + semaphores

  void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& tx);
  // Builds the 16-bit DPRAM transaction for a 32-bit DSP one; false if it does not map.
  bool map(tlm::tlm_generic_payload& outer, tlm::tlm_generic_payload& inner, unsigned char* lanes);
  static void finish(tlm::tlm_generic_payload& outer, const tlm::tlm_generic_payload& inner,
                     const unsigned char* lanes);

  uint32_t base_;
};

}  // namespace bdda::sc
