// Memory system of the ADSP-21062 (sharc.md §8): two internal blocks of 1 Mbit each, seen as
// 32-bit normal words, 48-bit instruction words or 16-bit short words, the IOP register space,
// and the external port, which the SystemC wrapper implements.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace bdda::sharc::iss {

// Which bus an external access travels on.
enum class Bus : uint8_t { Dm, Pm, Fetch };

// One external-port access. For reads the port fills `data`.
struct ExternalAccess {
  uint32_t address;
  uint64_t data;  // 32-bit data in bits 31..0, 48-bit words (Fetch, PX) in bits 47..0
  bool write;
  Bus bus;
  uint64_t cycle;  // core cycle at which the access starts
};

// The external port (address, data, direction) implemented by the board model. `access`
// returns how many cycles the device took, counting the first cycle, as the device's ACK
// decides it (1 = no wait). The core combines this with the WAIT register's programmed wait
// states per the bank's wait mode (timing.h).
class ExternalPort {
 public:
  virtual ~ExternalPort() = default;
  virtual uint32_t access(ExternalAccess& a) = 0;
};

// A port with nothing attached: reads return 0, every access takes 1 cycle (ACK at once).
class NullPort : public ExternalPort {
 public:
  uint32_t access(ExternalAccess& a) override {
    if (!a.write) a.data = 0;
    return 1;
  }
};

// Plain external RAM (for tests and the standalone runner): a sparse map from address to
// 48-bit word, `device_cycles` per access.
class ExternalRam : public ExternalPort {
 public:
  explicit ExternalRam(uint32_t device_cycles = 1) : device_cycles_(device_cycles) {}
  uint32_t access(ExternalAccess& a) override;
  uint64_t peek(uint32_t address) const;
  void poke(uint32_t address, uint64_t value);

 private:
  uint32_t device_cycles_;
  std::vector<std::pair<uint32_t, uint64_t>> words_;  // sorted by address
};

// Address regions of the 21062 (sharc.md §8.1).
namespace addr {
constexpr uint32_t IOP_END = 0x100;
constexpr uint32_t INTERNAL_BEGIN = 0x20000, INTERNAL_END = 0x40000;  // normal / 48-bit words
constexpr uint32_t SHORT_BEGIN = 0x40000, SHORT_END = 0x80000;
constexpr uint32_t EXTERNAL_BEGIN = 0x400000;
constexpr uint32_t BLOCK_WORDS = 0x8000;         // 32-bit words per block
constexpr uint32_t BLOCK_INSTRUCTIONS = 0x5000;  // 48-bit words per block (20K)
}  // namespace addr

// The two internal blocks as 32-bit columns; 48-bit words map onto them as the 21062 does
// (sharc.md §8.1, MAME pm_r mapping).
class InternalMemory {
 public:
  InternalMemory() { clear(); }
  void clear();

  // `index` = word index within the block.
  uint32_t read32(int block, uint32_t index) const { return words_[block][index]; }
  void write32(int block, uint32_t index, uint32_t v) { words_[block][index] = v; }
  uint64_t read48(int block, uint32_t index) const;
  void write48(int block, uint32_t index, uint64_t v);
  uint16_t read16(int block, uint32_t index) const;
  void write16(int block, uint32_t index, uint16_t v);

  // The 48-bit word indices (0..2 of them) that overlap 32-bit word `index`.
  int overlapping48(uint32_t index, uint32_t out[2]) const;

 private:
  std::array<std::vector<uint32_t>, 2> words_;
};

// Block and index of an internal address; false if the address is not internal memory.
// Block 1 is aliased at 0x30000 and 0x38000 on the 21062 (sharc.md §8.1).
inline bool internal_block(uint32_t address, int& block, uint32_t& index) {
  if (address < addr::INTERNAL_BEGIN || address >= addr::INTERNAL_END) return false;
  block = address >= 0x28000 ? 1 : 0;
  index = address & 0x7FFF;
  return true;
}

inline bool short_block(uint32_t address, int& block, uint32_t& index) {
  if (address < addr::SHORT_BEGIN || address >= addr::SHORT_END) return false;
  block = address >= 0x50000 ? 1 : 0;
  index = address & 0xFFFF;
  return true;
}

}  // namespace bdda::sharc::iss
