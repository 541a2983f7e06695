// Internal memory layout and the simple external RAM (see memory.h).
#include "adsp21062/core/memory.h"

#include <algorithm>

namespace bdda::sharc::iss {
namespace {

// 48-bit word n of a block: slot = n >> 12, k = n & 0xFFF, pair base = k + (slot >> 1) * 0x3000.
// Even slot: bits 47..16 = word[base], bits 15..0 = upper half of word[base + 0x1000];
// odd slot: bits 47..16 = word[base + 0x2000], bits 15..0 = lower half of word[base + 0x1000].
struct Place48 {
  uint32_t main, shared;
  bool upper;
};

Place48 place48(uint32_t n) {
  const uint32_t slot = n >> 12, k = n & 0xFFF, base = k + (slot >> 1) * 0x3000;
  if ((slot & 1) == 0) return {base, base + 0x1000, true};
  return {base + 0x2000, base + 0x1000, false};
}

}  // namespace

void InternalMemory::clear() {
  for (auto& b : words_) b.assign(addr::BLOCK_WORDS, 0);
}

uint64_t InternalMemory::read48(int block, uint32_t n) const {
  const Place48 p = place48(n);
  const auto& w = words_[block];
  const uint32_t shared = p.upper ? (w[p.shared] >> 16) : (w[p.shared] & 0xFFFF);
  return (uint64_t(w[p.main]) << 16) | shared;
}

void InternalMemory::write48(int block, uint32_t n, uint64_t v) {
  const Place48 p = place48(n);
  auto& w = words_[block];
  w[p.main] = uint32_t(v >> 16);
  const uint32_t low = uint32_t(v & 0xFFFF);
  w[p.shared] =
      p.upper ? ((w[p.shared] & 0x0000FFFFu) | (low << 16)) : ((w[p.shared] & 0xFFFF0000u) | low);
}

// Short word 2k is the low half of normal word k, 2k+1 the high half.
uint16_t InternalMemory::read16(int block, uint32_t index) const {
  const uint32_t w = words_[block][index >> 1];
  return uint16_t((index & 1) ? (w >> 16) : w);
}

void InternalMemory::write16(int block, uint32_t index, uint16_t v) {
  uint32_t& w = words_[block][index >> 1];
  w = (index & 1) ? ((w & 0x0000FFFFu) | (uint32_t(v) << 16)) : ((w & 0xFFFF0000u) | v);
}

int InternalMemory::overlapping48(uint32_t index, uint32_t out[2]) const {
  const uint32_t group = index >> 12, k = index & 0xFFF, pair = group / 3, r = group % 3;
  int n = 0;
  auto add = [&](uint32_t slot) {
    const uint32_t w48 = (slot << 12) | k;
    if (w48 < addr::BLOCK_INSTRUCTIONS) out[n++] = w48;
  };
  if (r == 0) add(2 * pair);
  if (r == 1) {
    add(2 * pair);
    add(2 * pair + 1);
  }
  if (r == 2) add(2 * pair + 1);
  return n;
}

uint32_t ExternalRam::access(ExternalAccess& a) {
  auto it = std::lower_bound(words_.begin(), words_.end(), a.address,
                             [](const auto& e, uint32_t key) { return e.first < key; });
  if (a.write) {
    if (it != words_.end() && it->first == a.address) {
      it->second = a.data;
    } else {
      words_.insert(it, {a.address, a.data});
    }
  } else {
    a.data = (it != words_.end() && it->first == a.address) ? it->second : 0;
  }
  return device_cycles_;
}

uint64_t ExternalRam::peek(uint32_t address) const {
  auto it = std::lower_bound(words_.begin(), words_.end(), address,
                             [](const auto& e, uint32_t key) { return e.first < key; });
  return (it != words_.end() && it->first == address) ? it->second : 0;
}

void ExternalRam::poke(uint32_t address, uint64_t value) {
  ExternalAccess a{address, value, true, Bus::Dm, 0};
  access(a);
}

}  // namespace bdda::sharc::iss
