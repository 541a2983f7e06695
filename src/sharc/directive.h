// Shared parsing of the .MEMORY directive (memory description files and sources).
#pragma once

#include <vector>

#include "bdda/sharc/assembler.h"
#include "lexer.h"

namespace bdda::sharc::detail {

// Tokens [b, e) starting at the .MEMORY directive token.
MemorySegment parse_memory_directive(const std::vector<Token>& t, size_t b, size_t e);

}  // namespace bdda::sharc::detail
