// Parsing one assembler statement (the tokens between two ';') into an instruction word.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bdda/sharc/isa.h"
#include "lexer.h"

namespace bdda::sharc::detail {

struct Value {
  std::int64_t v = 0;
  int reloc = 0;          // net count of address labels (1 = an address, 0 = a plain number)
  bool is_float = false;  // a floating-point constant (f), only as a whole operand
  double f = 0;
  bool dm_label = false;  // a DM data label takes part (not a valid branch target)
};

struct Context {
  std::uint32_t pc = 0;
  // Returns the symbol's value; nullopt if undefined (the caller reports it).
  std::function<std::optional<Value>(const std::string&)> lookup;
  bool allow_undefined = false;  // pass 1: undefined symbols evaluate to 0
};

// Expression over tokens [begin, end) (all must be consumed). Throws bdda::InputError.
Value evaluate(const std::vector<Token>& t, size_t begin, size_t end, const Context& ctx);
// IEEE single bits of a value that may be a float constant; integers must fit 32 bits.
std::uint32_t word32(const Value& v, const Loc& loc);

// True when the name is reserved (register, condition, instruction keyword).
bool reserved_name(const std::string& name);

// Assembles tokens [begin, end) of one instruction statement (no labels, no ';').
std::uint64_t assemble_statement(const std::vector<Token>& t, size_t begin, size_t end,
                                 const Context& ctx);

}  // namespace bdda::sharc::detail
