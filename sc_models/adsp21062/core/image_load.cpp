// Loading an assembled image (bdda/sharc/image.h, docs/sharc-image-format.md) into the core's
// memory. Every word must land in memory that exists (sharc.md §8.1, restated in
// docs/sharc-image-format.md §1): 48-bit words (code, pm48 data, dm40 data, which is the top 40
// bits of a 48-bit word) in the 48-bit view of a block or in external memory, 32-bit words at
// normal-word addresses of a block or in external memory.
#include <string>

#include "adsp21062/core/core.h"
#include "adsp21062/core/core_hot.h"
#include "bdda/error.h"

namespace bdda::sharc::iss {
namespace {

bool has_48bit_word(uint32_t address) {
  int blk;
  uint32_t idx;
  return (internal_block(address, blk, idx) && idx < addr::BLOCK_INSTRUCTIONS) ||
         address >= addr::EXTERNAL_BEGIN;
}

bool has_32bit_word(uint32_t address) {
  int blk;
  uint32_t idx;
  return internal_block(address, blk, idx) || address >= addr::EXTERNAL_BEGIN;
}

[[noreturn]] void refuse(const char* what, uint32_t address, const char* why) {
  throw ValidationError(std::string("image: ") + what + " at " + hex(address, 8) + ": " + why);
}

}  // namespace

void Core::load(const Image& image) {
  for (const auto& [address, word] : image.code) {
    if (image.pm_data.count(address) || image.pm48_data.count(address))
      refuse("code", address, "PM data at the same address");
    if (!has_48bit_word(address))
      refuse("code", address,
             "no 48-bit program memory there (internal 0x20000-0x24FFF, "
             "0x28000-0x2CFFF, or external from 0x400000)");
  }
  for (const auto& [address, word] : image.pm48_data)
    if (!has_48bit_word(address)) refuse("pm48 data", address, "no 48-bit memory there");
  for (const auto& [address, word] : image.dm40_data)
    if (!has_48bit_word(address)) refuse("dm40 data", address, "no 40/48-bit memory there");
  for (const auto* mem : {&image.pm_data, &image.dm_data})
    for (const auto& [address, value] : *mem)
      if (!has_32bit_word(address))
        refuse(mem == &image.pm_data ? "pm32 data" : "dm32 data", address,
               "no 32-bit data memory there (internal 0x20000-0x3FFFF or external)");
  for (const auto& [address, word] : image.code) write_pm48(address, word);
  // 32-bit PM data and DM data live at normal-word addresses of the same space.
  for (const auto& [address, value] : image.pm_data) write_dm32(address, value);
  for (const auto& [address, value] : image.dm_data) write_dm32(address, value);
  // 48-bit PM data as PX would write it; 40-bit DM data is the top 40 bits of the 48-bit word at
  // that address, as an extended-word (SYSCON.IMDWx) access reads it.
  for (const auto& [address, word] : image.pm48_data) write_pm48(address, word);
  for (const auto& [address, value] : image.dm40_data) write_pm48(address, value << 8);
}

void Core::idle_until(uint64_t cycle) {
  // Never past an internal event (timer expiry, pin latch): run() handles those.
  if (idle_ && cycle > cycle_) skip_idle_to(cycle < real_next_event_ ? cycle : real_next_event_);
}

}  // namespace bdda::sharc::iss
