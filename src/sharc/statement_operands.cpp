// Operands: conditions, memory references, transfers and branch modifiers of a statement.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "statement_builder.h"

namespace bdda::sharc::detail {

int Statement::parse_condition(size_t& i, size_t end, bool for_do) const {
  if (i >= end || t_[i].kind != Tok::Ident) fail(i < end ? i : end - 1, "expected a condition");
  std::string name = upper(t_[i].text);
  size_t used = 1;
  if (name == "NOT" && i + 1 < end && t_[i + 1].kind == Tok::Ident) {
    name += " " + upper(t_[i + 1].text);
    used = 2;
  }
  if (name == "NOT BM") name = "NBM";  // ADI spells code 30 both ways (§2)
  if (!for_do && name == "TRUE") {     // condition 31 written out (IF TRUE = always)
    warn(i, "IF TRUE is always true: the instruction is unconditional");
    i += used;
    return 31;
  }
  for (int code = 0; code < 32; ++code) {
    const char* n = for_do ? do_condition_name(static_cast<std::uint8_t>(code))
                           : if_condition_name(static_cast<std::uint8_t>(code));
    if (n && *n && name == n) {
      i += used;
      return code;
    }
  }
  if (!for_do && name == "LCE")
    fail(i, "IF LCE does not exist: use IF NOT LCE, or DO ... UNTIL LCE");
  fail(i, "expected a condition (EQ, NE, LT, GE, ..., " +
              std::string(for_do ? "LCE, FOREVER" : "NOT LCE") + "), found '" + t_[i].text + "'");
}

MemRef Statement::parse_mem(size_t& i, size_t end) const {
  MemRef m;
  m.loc = t_[i].loc;
  m.pm = is_ident(t_[i], "PM");
  ++i;
  expect_punct(i, "(", end, "after DM/PM");
  size_t close = i;
  int depth = 1;
  for (; close < end; ++close) {
    if (punct(close, "(", end)) ++depth;
    if (punct(close, ")", end) && --depth == 0) break;
  }
  if (close >= end) fail(end - 1, "expected ')' closing the memory operand");
  const size_t comma = find_top(i, close, ",");
  if (i == close) fail(i, "expected an address in DM(...)/PM(...)");
  if (comma == close) {
    for (size_t k = i; k < close; ++k)
      if (register_code(t_[k]) >= 0)
        fail(k,
             "expected (Ia, Mb), (Mb, Ia), (Ia, offset), (offset, Ia) or (address) in the memory "
             "operand");
    m.mode = MemRef::Direct;
    m.imm = eval({i, close});
  } else {
    const Range a{i, comma}, b{comma + 1, close};
    if (a.b == a.e || b.b == b.e) fail(comma, "expected two operands around ','");
    const int ra = (a.e - a.b == 1) ? register_code(t_[a.b]) : -1;
    const int rb = (b.e - b.b == 1) ? register_code(t_[b.b]) : -1;
    if (is_i_reg(ra) && is_m_reg(rb)) {
      m.mode = MemRef::PostM;
      m.ireg = ra & 15;
      m.mreg = rb & 15;
    } else if (is_m_reg(ra) && is_i_reg(rb)) {
      m.mode = MemRef::PreM;
      m.ireg = rb & 15;
      m.mreg = ra & 15;
    } else if (is_i_reg(ra) && rb < 0) {
      m.mode = MemRef::PostImm;
      m.ireg = ra & 15;
      m.imm = eval(b);
    } else if (ra < 0 && is_i_reg(rb)) {
      m.mode = MemRef::PreImm;
      m.ireg = rb & 15;
      m.imm = eval(a);
    } else {
      fail(a.b, "expected (Ia, Mb), (Mb, Ia), (Ia, offset) or (offset, Ia) in the memory operand");
    }
    const bool dag2 = m.pm;
    if ((m.ireg >= 8) != dag2)
      fail(a.b, std::string(m.pm ? "PM" : "DM") + " addressing needs " +
                    (m.pm ? "I8-I15" : "I0-I7") + " (DAG" + (m.pm ? "2" : "1") + ")");
    if ((m.mode == MemRef::PostM || m.mode == MemRef::PreM) && (m.mreg >= 8) != dag2)
      fail(a.b, std::string(m.pm ? "PM" : "DM") + " addressing needs " +
                    (m.pm ? "M8-M15" : "M0-M7") + " (DAG" + (m.pm ? "2" : "1") + ")");
  }
  i = close + 1;
  return m;
}

bool Statement::is_mem_start(size_t i, size_t end) const {
  return (kw(i, "DM", end) || kw(i, "PM", end)) && punct(i + 1, "(", end);
}

Move Statement::parse_move(Range r) const {
  Move mv;
  mv.loc = t_[r.b].loc;
  if (kw(r.b, "MODIFY", r.e)) {
    size_t i = r.b + 1;
    expect_punct(i, "(", r.e, "after MODIFY");
    const int ir = i < r.e ? register_code(t_[i]) : -1;
    const int mr = i + 2 < r.e ? register_code(t_[i + 2]) : -1;
    if (!is_i_reg(ir) || !punct(i + 1, ",", r.e) || !is_m_reg(mr) || !punct(i + 3, ")", r.e) ||
        i + 4 != r.e)
      fail(i < r.e ? i : r.e - 1, "expected MODIFY(Ia, Mb) in a multi-part instruction");
    if (((ir & 15) >= 8) != ((mr & 15) >= 8))
      fail(i + 2, "MODIFY needs I and M registers of the same DAG");
    mv.kind = Move::Modify;
    mv.ireg = ir & 15;
    mv.mreg = mr & 15;
    return mv;
  }
  const size_t eq = find_top(r.b, r.e, "=");
  if (eq == r.e)
    fail(r.b, "expected a transfer 'dest = source' or MODIFY(...), found '" + t_[r.b].text + "'");
  if (eq + 1 >= r.e) fail(eq, "expected a source after '='");
  if (is_mem_start(r.b, eq)) {
    size_t i = r.b;
    mv.mem = parse_mem(i, eq);
    if (i != eq) fail(i, "expected '=' after the memory operand");
    const int src = (r.e - eq - 1 == 1) ? register_code(t_[eq + 1]) : -1;
    if (src >= 0) {
      mv.kind = Move::Store;
      mv.reg = src;
    } else {
      mv.kind = Move::StoreImm;
      mv.imm = eval({eq + 1, r.e});
      mv.imm_loc = t_[eq + 1].loc;
    }
    return mv;
  }
  if (eq != r.b + 1) fail(r.b, "expected a register before '='");
  const int dst = register_code(t_[r.b]);
  if (dst < 0)
    fail(r.b, "expected a register or DM(...)/PM(...) before '=', found '" + t_[r.b].text + "'");
  mv.reg = dst;
  if (is_mem_start(eq + 1, r.e)) {
    size_t i = eq + 1;
    mv.mem = parse_mem(i, r.e);
    if (i != r.e) fail(i, "unexpected text after the memory operand");
    mv.kind = Move::Load;
    return mv;
  }
  const int src = (r.e - eq - 1 == 1) ? register_code(t_[eq + 1]) : -1;
  if (src >= 0) {
    mv.kind = Move::RegReg;
    mv.src = src;
    return mv;
  }
  for (size_t k = eq + 1; k < r.e; ++k)
    if (t_[k].kind == Tok::Ident && reserved_name(t_[k].text))
      fail(eq + 1, "no operation matches '" + text(eq + 1, r.e) +
                       "': expected a compute operation (check operand registers and a multiplier "
                       "modifier such as (SSI)), a register, DM(...)/PM(...) or a value");
  mv.kind = Move::RegImm;
  mv.imm = eval({eq + 1, r.e});
  mv.imm_loc = t_[eq + 1].loc;
  return mv;
}

void Statement::parse_modifiers(size_t& i, size_t end, Flow& f) const {
  while (punct(i, "(", end)) {
    ++i;
    for (;;) {
      if (i >= end) fail(end - 1, "expected a branch modifier (DB, LA, CI, LR)");
      const std::string m = upper(t_[i].text);
      bool* flag = m == "DB"   ? &f.db
                   : m == "LA" ? &f.la
                   : m == "CI" ? &f.ci
                   : m == "LR" ? &f.lr
                               : nullptr;
      if (!flag || t_[i].kind != Tok::Ident)
        fail(i, "expected a branch modifier (DB, LA, CI, LR), found '" + t_[i].text + "'");
      if (*flag) fail(i, "modifier (" + m + ") given twice");
      const bool is_return = f.kind == Flow::Rts || f.kind == Flow::Rti;
      if (is_return && (m == "LA" || m == "CI")) fail(i, "(" + m + ") is not allowed on RTS/RTI");
      if (!is_return && m == "LR") fail(i, "(LR) is only allowed on RTS");
      if (f.kind == Flow::Rti && m == "LR") fail(i, "(LR) is only allowed on RTS");
      if (f.kind == Flow::Call && (m == "LA" || m == "CI"))
        fail(i, "(" + m + ") is not allowed on CALL");
      *flag = true;
      ++i;
      if (punct(i, ",", end)) {
        ++i;
        continue;
      }
      expect_punct(i, ")", end, "after the branch modifier");
      break;
    }
  }
}

Flow Statement::parse_flow(Range r) const {
  Flow f;
  f.loc = t_[r.b].loc;
  const std::string k = upper(t_[r.b].text);
  f.kind = k == "JUMP" ? Flow::Jump : k == "CALL" ? Flow::Call : k == "RTS" ? Flow::Rts : Flow::Rti;
  size_t i = r.b + 1;
  if (f.kind == Flow::Jump || f.kind == Flow::Call) {
    if (i >= r.e) fail(r.b, "expected a target after " + k);
    f.expr_loc = t_[i].loc;
    const int a = i + 1 < r.e ? register_code(t_[i + 1]) : -1;
    if (punct(i, "(", r.e) && kw(i + 1, "PC", r.e) && punct(i + 2, ",", r.e)) {
      size_t depth = 0, j = i;
      for (; j < r.e; ++j) {
        if (punct(j, "(", r.e)) ++depth;
        if (punct(j, ")", r.e) && --depth == 0) break;
      }
      if (j >= r.e) fail(r.e - 1, "expected ')' closing (PC, offset)");
      f.target = Flow::PcRel;
      f.expr = eval({i + 3, j});
      check_target(f.expr, t_[i + 3].loc);
      i = j + 1;
    } else if (punct(i, "(", r.e) && is_m_reg(a) && punct(i + 2, ",", r.e)) {
      const int ir = i + 3 < r.e ? register_code(t_[i + 3]) : -1;
      if (!is_i_reg(ir) || !punct(i + 4, ")", r.e))
        fail(i + 3, "expected (Md, Ic) with an I register");
      if ((a & 15) < 8 || (ir & 15) < 8)
        fail(i + 1, "indirect JUMP/CALL needs M8-M15 and I8-I15 (DAG2)");
      f.target = Flow::Indirect;
      f.mreg = a & 15;
      f.ireg = ir & 15;
      i += 5;
    } else {
      // Direct target: an expression, up to a trailing modifier list "(DB)".
      size_t j = i;
      for (size_t end = i + 1; end <= r.e; ++end) {
        if (!(end == r.e || is_modifier_list(end, r.e))) continue;
        if (syntax_ok(i, end)) {
          j = end;
          break;
        }
      }
      if (j == i) fail(i, "expected a jump target (label, address, (PC, offset) or (Md, Ic))");
      f.target = Flow::Direct;
      f.expr = eval({i, j});
      check_target(f.expr, t_[i].loc);
      i = j;
    }
  }
  parse_modifiers(i, r.e, f);
  if (i != r.e) fail(i, "unexpected '" + t_[i].text + "' after " + k);
  return f;
}

bool Statement::is_modifier_list(size_t i, size_t end) const {
  while (i < end) {
    if (!punct(i, "(", end)) return false;
    ++i;
    for (;;) {
      if (!(kw(i, "DB", end) || kw(i, "LA", end) || kw(i, "CI", end) || kw(i, "LR", end)))
        return false;
      ++i;
      if (punct(i, ",", end)) {
        ++i;
        continue;
      }
      if (!punct(i, ")", end)) return false;
      ++i;
      break;
    }
  }
  return true;
}

}  // namespace bdda::sharc::detail
