// One instruction statement -> Decoded -> encode() through the shared table: the parts of a
// statement, the entry point and the reserved names. Type selection follows
// docs/sharc-encoding.md and the a21000 rules restated there; the builder is split along the
// instruction types (statement_builder.h).
#include "statement.h"

#include <cctype>
#include <stdexcept>

#include "statement_builder.h"

namespace bdda::sharc::detail {

bool is_ident(const Token& t, const char* kw) {
  return t.kind == Tok::Ident && iequals(t.text, kw);
}
int data_register(const Token& t, char letter) {
  if (t.kind != Tok::Ident || t.text.size() < 2 || t.text.size() > 3) return -1;
  if (std::toupper(static_cast<unsigned char>(t.text[0])) != letter) return -1;
  int n = 0;
  for (size_t k = 1; k < t.text.size(); ++k) {
    if (!std::isdigit(static_cast<unsigned char>(t.text[k]))) return -1;
    n = n * 10 + (t.text[k] - '0');
  }
  if (t.text.size() == 3 && t.text[1] == '0') return -1;
  return n < 16 ? n : -1;
}
int register_code(const Token& t) {
  return t.kind == Tok::Ident ? ureg_code(t.text) : -1;
}
bool is_i_reg(int code) {
  return code >= 0x10 && code <= 0x1F;
}
bool is_m_reg(int code) {
  return code >= 0x20 && code <= 0x2F;
}
bool is_modifier_word(const std::string& t) {
  static const char* mods[] = {"SSF",  "SSFR", "SSI",  "SSIR", "SUF",  "SUFR", "SUI",
                               "SUIR", "USF",  "USFR", "USI",  "USIR", "UUF",  "UUFR",
                               "UUI",  "UUIR", "SF",   "UF",   "SI",   "UI"};
  for (const char* m : mods)
    if (iequals(t, m)) return true;
  return false;
}

std::uint64_t Statement::run() {
  if (b_ >= e_) fail_at(Loc{}, "empty instruction");
  split_parts();
  Decoded d = build();
  try {
    return encode(d);
  } catch (const std::invalid_argument& ex) {
    fail_at(t_[b_].loc, ex.what());
  }
}

void Statement::split_parts() {
  size_t start = b_;
  int depth = 0;
  for (size_t i = b_; i < e_; ++i) {
    if (t_[i].kind == Tok::Punct) {
      if (t_[i].text == "(") ++depth;
      if (t_[i].text == ")") --depth;
      if (depth < 0) fail(i, "unbalanced ')'");
      if (depth == 0 && t_[i].text == ",") {
        if (i == start) fail(i, "expected an operation before ','");
        parts_.push_back({start, i});
        start = i + 1;
      }
    }
  }
  if (depth != 0) fail(e_ - 1, "expected ')'");
  if (start >= e_) fail(e_ - 1, "expected an operation after ','");
  parts_.push_back({start, e_});
}

void Statement::warn(size_t i, const std::string& why) const {
  if (ctx_.warn) ctx_.warn(t_[i < e_ ? i : e_ - 1].loc, why);
}

bool reserved_name(const std::string& name) {
  if (ureg_code(name) >= 0) return true;
  static const char* words[] = {
      "DM",    "PM",    "IF",      "ELSE",   "JUMP",  "CALL",   "RTS",    "RTI",     "DO",
      "UNTIL", "LCE",   "FOREVER", "NOT",    "BY",    "MRF",    "MRB",    "MR0F",    "MR1F",
      "MR2F",  "MR0B",  "MR1B",    "MR2B",   "NOP",   "IDLE",   "MODIFY", "BITREV",  "PUSH",
      "POP",   "FLUSH", "CACHE",   "IDLE16", "TRUE",  "BIT",    "DB",     "LA",      "CI",
      "LR",    "AND",   "OR",      "XOR",    "PASS",  "COMP",   "ABS",    "LSHIFT",  "ASHIFT",
      "ROT",   "FEXT",  "FDEP",    "BSET",   "BCLR",  "BTGL",   "BTST",   "MIN",     "MAX",
      "CLIP",  "SAT",   "RND",     "EXP",    "LEFTZ", "LEFTO",  "FPACK",  "FUNPACK", "FIX",
      "FLOAT", "TRUNC", "SCALB",   "MANT",   "LOGB",  "RECIPS", "RSQRTS", "COPYSIGN"};
  for (const char* w : words)
    if (iequals(name, w)) return true;
  for (int code = 0; code < 32; ++code) {
    const char* n = if_condition_name(static_cast<std::uint8_t>(code));
    if (n && *n && iequals(name, n)) return true;
  }
  return false;
}

std::uint64_t assemble_statement(const std::vector<Token>& t, size_t begin, size_t end,
                                 const Context& ctx) {
  return Statement(t, begin, end, ctx).run();
}

}  // namespace bdda::sharc::detail
