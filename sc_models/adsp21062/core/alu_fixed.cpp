// Fixed-point ALU entry points (the arithmetic is in alu_fixed_impl.h).
#include "adsp21062/core/alu_fixed_impl.h"

namespace bdda::sharc::iss {

bool alu_fixed_valid(unsigned op) {
  switch (op) {
    case 0x01:
    case 0x02:
    case 0x05:
    case 0x06:
    case 0x09:
    case 0x0A:
    case 0x21:
    case 0x22:
    case 0x25:
    case 0x26:
    case 0x29:
    case 0x2A:
    case 0x30:
    case 0x40:
    case 0x41:
    case 0x42:
    case 0x43:
    case 0x61:
    case 0x62:
    case 0x63:
      return true;
    default:
      return false;
  }
}

uint32_t alu_fixed(unsigned op, uint32_t x, uint32_t y, Flags& f, bool& writes) {
  return alu_fixed_impl(op, x, y, f, writes);
}

}  // namespace bdda::sharc::iss
