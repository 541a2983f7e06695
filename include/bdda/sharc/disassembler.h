// Disassembler: one 48-bit word -> algebraic text that assemble_instruction() turns back into
// the same word. Invalid words are shown as such (".INVALID 0x...  ! reason").
#pragma once

#include <cstdint>
#include <string>

#include "bdda/sharc/image.h"
#include "bdda/sharc/isa.h"

namespace bdda::sharc {

// Text of one instruction, ending in ';'. PC-relative targets are printed as (PC, n).
std::string disassemble(std::uint64_t word48);
// Text of a compute field alone (no ';'), "" for 0; "?" for an invalid field.
std::string disassemble_compute(std::uint32_t field23);
// Whole image listing: addresses, words, labels, instructions, data words.
std::string disassemble_image(const Image& image);

}  // namespace bdda::sharc
