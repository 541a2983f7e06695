// Loading an assembled image (bdda/sharc/image.h) into the core's memory.
#include "adsp21062/core/core.h"

namespace bdda::sharc::iss {

void Core::load(const Image& image) {
  for (const auto& [address, word] : image.code) write_pm48(address, word);
  // 32-bit PM data and DM data live at normal-word addresses of the same space.
  for (const auto& [address, value] : image.pm_data) write_dm32(address, value);
  for (const auto& [address, value] : image.dm_data) write_dm32(address, value);
}

void Core::idle_until(uint64_t cycle) {
  // Never past an internal event (timer expiry, pin latch): run() handles those.
  if (idle_ && cycle > cycle_) cycle_ = cycle < real_next_event_ ? cycle : real_next_event_;
}

}  // namespace bdda::sharc::iss
