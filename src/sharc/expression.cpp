// Assembler expressions: + - * / % << >> & | ^ ~, unary -, parentheses, numbers, symbols.
#include <cstring>
#include <limits>

#include "statement.h"

namespace bdda::sharc::detail {
namespace {

class Expr {
 public:
  Expr(const std::vector<Token>& t, size_t b, size_t e, const Context& ctx)
      : t_(t), i_(b), end_(e), ctx_(ctx) {}

  Value full() {
    if (i_ >= end_) fail_at(loc(), "expected an expression");
    Value v = binary(0);
    if (i_ < end_) fail_at(t_[i_].loc, "unexpected '" + t_[i_].text + "' in expression");
    return v;
  }

 private:
  Loc loc() const {
    if (i_ < end_) return t_[i_].loc;
    return end_ > 0 ? t_[end_ - 1].loc : Loc{};
  }
  bool punct(const char* p) const {
    return i_ < end_ && t_[i_].kind == Tok::Punct && t_[i_].text == p;
  }

  static int precedence(const std::string& op) {
    if (op == "|") return 1;
    if (op == "^") return 2;
    if (op == "&") return 3;
    if (op == "<<" || op == ">>") return 4;
    if (op == "+" || op == "-") return 5;
    if (op == "*" || op == "/" || op == "%") return 6;
    return -1;
  }

  Value binary(int min_prec) {
    Value lhs = unary();
    while (i_ < end_ && t_[i_].kind == Tok::Punct) {
      const std::string op = t_[i_].text;
      const int p = precedence(op);
      if (p < 0 || p < min_prec) break;
      const Loc at = t_[i_].loc;
      ++i_;
      Value rhs = binary(p + 1);
      if (lhs.is_float || rhs.is_float)
        fail_at(at, "floating-point constant in an integer expression");
      lhs = apply(op, lhs, rhs, at);
    }
    return lhs;
  }

  static Value apply(const std::string& op, Value a, Value b, const Loc& at) {
    Value r;
    r.dm_label = a.dm_label || b.dm_label;
    const auto ua = static_cast<std::uint64_t>(a.v), ub = static_cast<std::uint64_t>(b.v);
    if (op == "+") {
      r.v = static_cast<std::int64_t>(ua + ub);
      r.reloc = a.reloc + b.reloc;
    } else if (op == "-") {
      r.v = static_cast<std::int64_t>(ua - ub);
      r.reloc = a.reloc - b.reloc;
    } else if (op == "*") {
      r.v = static_cast<std::int64_t>(ua * ub);
    } else if (op == "/" || op == "%") {
      if (b.v == 0) fail_at(at, "division by zero");
      if (a.v == std::numeric_limits<std::int64_t>::min() && b.v == -1)
        r.v = op == "/" ? a.v : 0;
      else
        r.v = op == "/" ? a.v / b.v : a.v % b.v;
    } else if (op == "<<") {
      r.v = (b.v < 0 || b.v > 63) ? 0 : static_cast<std::int64_t>(ua << b.v);
    } else if (op == ">>") {
      r.v = (b.v < 0 || b.v > 63) ? (a.v < 0 ? -1 : 0) : (a.v >> b.v);
    } else if (op == "&") {
      r.v = a.v & b.v;
    } else if (op == "|") {
      r.v = a.v | b.v;
    } else {
      r.v = a.v ^ b.v;
    }
    return r;
  }

  Value unary() {
    if (++depth_ > 200) fail_at(loc(), "expression nested too deeply");
    Value v = unary_inner();
    --depth_;
    return v;
  }

  Value unary_inner() {
    if (i_ >= end_) fail_at(loc(), "expected a value");
    const Token& k = t_[i_];
    if (punct("-")) {
      ++i_;
      Value v = unary();
      if (v.is_float) v.f = -v.f;
      v.v = static_cast<std::int64_t>(0 - static_cast<std::uint64_t>(v.v));
      v.reloc = -v.reloc;
      return v;
    }
    if (punct("+")) {
      ++i_;
      return unary();
    }
    if (punct("~")) {
      ++i_;
      Value v = unary();
      if (v.is_float) fail_at(k.loc, "~ of a floating-point constant");
      v.v = ~v.v;
      v.reloc = 0;
      return v;
    }
    if (punct("(")) {
      ++i_;
      Value v = binary(0);
      if (!punct(")")) fail_at(loc(), "expected ')'");
      ++i_;
      return v;
    }
    ++i_;
    if (k.kind == Tok::Number) return Value{k.value, 0, false, 0};
    if (k.kind == Tok::Float) return Value{0, 0, true, k.fvalue};
    if (k.kind == Tok::Ident) {
      if (reserved_name(k.text)) fail_at(k.loc, "'" + k.text + "' is a reserved word, not a value");
      if (auto v = ctx_.lookup ? ctx_.lookup(k.text) : std::nullopt) return *v;
      if (ctx_.allow_undefined) return Value{};
      fail_at(k.loc, "undefined symbol '" + k.text + "'");
    }
    fail_at(k.loc, "expected a value, found '" + k.text + "'");
  }

  const std::vector<Token>& t_;
  size_t i_, end_;
  const Context& ctx_;
  int depth_ = 0;
};

}  // namespace

Value evaluate(const std::vector<Token>& t, size_t begin, size_t end, const Context& ctx) {
  return Expr(t, begin, end, ctx).full();
}

std::uint32_t word32(const Value& v, const Loc& loc) {
  if (v.is_float) {
    const auto f = static_cast<float>(v.f);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
  }
  if (v.v < -2147483648LL || v.v > 0xFFFFFFFFLL)
    fail_at(loc, "value " + std::to_string(v.v) + " does not fit 32 bits");
  return static_cast<std::uint32_t>(v.v);
}

}  // namespace bdda::sharc::detail
