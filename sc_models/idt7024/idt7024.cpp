#include "idt7024/idt7024.h"

#include <string>

#include "bdda/error.h"
#include "idt7024/dpram_access.h"

namespace bdda::sc {

using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

Idt7024::Idt7024(sc_core::sc_module_name name, sc_time access_time)
    : sc_module(name),
      left("left"),
      right("right"),
      int_l("int_l", false),
      int_r("int_r", false),
      busy_l("busy_l", false),
      busy_r("busy_r", false),
      access_time_(access_time) {
  if (access_time_ <= SC_ZERO_TIME) {
    throw ValidationError(std::string(this->name()) + ": the access time must be positive");
  }
  left.register_b_transport(this, &Idt7024::b_transport_left);
  right.register_b_transport(this, &Idt7024::b_transport_right);
  left.register_transport_dbg(this, &Idt7024::dbg_left);
  right.register_transport_dbg(this, &Idt7024::dbg_right);
  SC_HAS_PROCESS(Idt7024);
  SC_METHOD(drive_pins);
  sensitive << pins_due_;
  dont_initialize();
}

uint16_t Idt7024::semaphore_seen_by(Port p, unsigned n) const {
  return semaphores_.at(n).owner == static_cast<int>(p) ? 0x0000 : 0xFFFF;
}

bool Idt7024::decode(tlm::tlm_generic_payload& tx, unsigned& word, unsigned& lanes) const {
  const uint64_t address = tx.get_address();
  const unsigned length = tx.get_data_length();
  if (tx.get_streaming_width() != length || (length != 1 && length != 2)) {
    tx.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return false;
  }
  if ((length == 2 && (address & 1)) || (address >> 1) >= kSemaphoreWord + kSemaphores) {
    tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return false;
  }
  word = static_cast<unsigned>(address >> 1);
  const unsigned char* be = tx.get_byte_enable_ptr();
  const unsigned be_length = tx.get_byte_enable_length();
  auto enabled = [&](unsigned i) {
    return be == nullptr || be_length == 0 || be[i % be_length] == TLM_BYTE_ENABLED;
  };
  if (length == 2) {
    lanes = (enabled(0) ? 1u : 0u) | (enabled(1) ? 2u : 0u);
  } else {
    lanes = enabled(0) ? (1u << (address & 1)) : 0u;
  }
  return true;
}

void Idt7024::transport(Port p, tlm::tlm_generic_payload& tx, sc_time& delay) {
  unsigned word = 0;
  unsigned lanes = 0;
  if (!decode(tx, word, lanes)) return;
  tx.set_dmi_allowed(false);
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
  if (tx.is_read() == tx.is_write()) return;  // TLM_IGNORE_COMMAND: no access

  auto* ext = tx.get_extension<DpramAccess>();
  const sc_time hold = ext != nullptr && ext->hold > SC_ZERO_TIME ? ext->hold : access_time_;
  const sc_time clock = ext != nullptr ? ext->clock : SC_ZERO_TIME;
  const sc_time start = sc_core::sc_time_stamp() + delay;
  PortStats& stats = stats_[p];
  ++stats.accesses;
  if (hold < access_time_) ++stats.short_holds;

  sc_time wait = SC_ZERO_TIME;
  // UB = LB = high deselects the port: no access, no arbitration.
  if (lanes != 0) {
    // The byte of lane i: data[i] for a word access, data[0] for a byte access.
    unsigned char* data = tx.get_data_ptr();
    const bool word_access = tx.get_data_length() == 2;
    if (word < kWords) {
      wait = arbitrate(p, word, start, hold, clock);
      access_ram(p, tx.is_write(), word, lanes, data, word_access, start + wait + hold);
    } else {
      access_semaphore(p, tx.is_write(), word - kSemaphoreWord, lanes, data, word_access);
    }
  }
  if (ext != nullptr) ext->busy_wait = wait;
  delay += wait + hold;
}

unsigned Idt7024::debug(Port p, tlm::tlm_generic_payload& tx) {
  unsigned word = 0;
  unsigned lanes = 0;
  if (!decode(tx, word, lanes)) return 0;
  unsigned char* data = tx.get_data_ptr();
  const bool word_access = tx.get_data_length() == 2;
  uint16_t value = word < kWords ? ram_[word] : semaphore_seen_by(p, word - kSemaphoreWord);
  for (unsigned lane = 0; lane < 2; ++lane) {
    if (!(lanes & (1u << lane))) continue;
    unsigned char& byte = data[word_access ? lane : 0];
    if (tx.is_read()) {
      byte = static_cast<unsigned char>(value >> (8 * lane));
    } else if (word < kWords) {
      value = static_cast<uint16_t>((value & ~(0xFFu << (8 * lane))) | (byte << (8 * lane)));
    }
  }
  if (tx.is_write() && word < kWords) ram_[word] = value;  // debug writes skip the semaphores
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
  return tx.get_data_length();
}

sc_time Idt7024::arbitrate(Port p, unsigned word, const sc_time& start, const sc_time& hold,
                           const sc_time& clock) {
  const Window& other = last_[1 - p];
  sc_time wait = SC_ZERO_TIME;
  const bool overlap =
      other.valid && other.word == word && start < other.end && other.start < start + hold;
  if (overlap) {
    // The other access was presented first: it keeps the word, this one sees BUSY until the
    // other's window ends (board.md §A.5: the later port waits; its write is inhibited, so it
    // is performed after the wait, as the initiator holds it through ACK/IOCHRDY).
    if (other.start > start) ++ordering_violations_;
    wait = other.end - start;
    if (clock > SC_ZERO_TIME) {
      const uint64_t c = clock.value();
      const uint64_t n = (wait.value() + c - 1) / c;
      wait = sc_time::from_value(n * c);
    }
    ++stats_[p].busy_waits;
    stats_[p].busy_time += wait;
    const Pin busy = p == kLeft ? kBusyL : kBusyR;
    schedule_pin(busy, true, start);
    schedule_pin(busy, false, start + wait);
  }
  last_[p] = Window{true, word, start + wait, start + wait + hold};
  return wait;
}

void Idt7024::access_ram(Port p, bool write, unsigned word, unsigned lanes, unsigned char* data,
                         bool word_access, const sc_time& end) {
  uint16_t& cell = ram_[word];
  for (unsigned lane = 0; lane < 2; ++lane) {
    if (!(lanes & (1u << lane))) continue;
    unsigned char& byte = data[word_access ? lane : 0];
    const unsigned shift = 8 * lane;
    if (write) {
      cell = static_cast<uint16_t>((cell & ~(0xFFu << shift)) | (unsigned{byte} << shift));
    } else {
      byte = static_cast<unsigned char>(cell >> shift);
    }
  }
  // Mailboxes (board.md §A.3): the writer's side sets, the reader's side clears.
  if (word == kMailboxLeft) {
    if (write && p == kRight) schedule_pin(kIntL, true, end);
    if (!write && p == kLeft) schedule_pin(kIntL, false, end);
  } else if (word == kMailboxRight) {
    if (write && p == kLeft) schedule_pin(kIntR, true, end);
    if (!write && p == kRight) schedule_pin(kIntR, false, end);
  }
}

void Idt7024::access_semaphore(Port p, bool write, unsigned n, unsigned lanes, unsigned char* data,
                               bool word_access) {
  Semaphore& s = semaphores_[n];
  const int me = static_cast<int>(p);
  const int other = 1 - me;
  if (!write) {
    const uint16_t value = semaphore_seen_by(p, n);
    for (unsigned lane = 0; lane < 2; ++lane) {
      if (lanes & (1u << lane)) data[word_access ? lane : 0] = static_cast<unsigned char>(value);
    }
    return;
  }
  if (!(lanes & 1u)) return;  // only D0 (lower byte lane) is written
  const bool d0 = data[0] & 1u;
  if (!d0) {  // request
    if (s.owner == -1) {
      s.owner = me;
    } else if (s.owner != me) {
      s.pending[me] = true;
    }
  } else if (s.owner == me) {  // release; a pending request takes over at once
    if (s.pending[other]) {
      s.owner = other;
      s.pending[other] = false;
    } else {
      s.owner = -1;
    }
  } else {
    s.pending[me] = false;  // a non-owner writing 1 withdraws its own request
  }
}

void Idt7024::schedule_pin(Pin pin, bool value, const sc_time& at) {
  pin_changes_.emplace(at, std::make_pair(pin, value));
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time first = pin_changes_.begin()->first;
  pins_due_.notify(first > now ? first - now : SC_ZERO_TIME);
}

void Idt7024::drive_pins() {
  const sc_time now = sc_core::sc_time_stamp();
  while (!pin_changes_.empty() && pin_changes_.begin()->first <= now) {
    const auto [pin, value] = pin_changes_.begin()->second;
    pin_changes_.erase(pin_changes_.begin());
    switch (pin) {
      case kIntL:
        int_l.write(value);
        break;
      case kIntR:
        int_r.write(value);
        break;
      case kBusyL:
        busy_l.write(value);
        break;
      case kBusyR:
        busy_r.write(value);
        break;
    }
  }
  if (!pin_changes_.empty()) pins_due_.notify(pin_changes_.begin()->first - now);
}

void Idt7024::trace(sc_core::sc_trace_file* tf) const {
  sc_core::sc_trace(tf, int_l, int_l.name());
  sc_core::sc_trace(tf, int_r, int_r.name());
  sc_core::sc_trace(tf, busy_l, busy_l.name());
  sc_core::sc_trace(tf, busy_r, busy_r.name());
}

}  // namespace bdda::sc
