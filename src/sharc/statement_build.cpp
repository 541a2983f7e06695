// Choosing the instruction type of a statement: the sequencer-only instructions (types 18-22,
// 12-13, 19) here, the rest handed to build_moves, build_shift or build_flow.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "statement_builder.h"

namespace bdda::sharc::detail {

Decoded Statement::build() {
  Decoded d;
  size_t first = 0;
  Range p0 = parts_[0];
  int cond = 31;
  if (kw(p0.b, "IF", p0.e)) {
    size_t i = p0.b + 1;
    cond = parse_condition(i, p0.e, false);
    if (i >= p0.e) fail(p0.e - 1, "expected an operation after the condition");
    parts_[0].b = i;
    p0 = parts_[0];
  }
  const Token& lead = t_[p0.b];
  auto no_cond = [&](const char* what) {
    if (cond != 31) fail(b_, std::string(what) + " cannot be conditional");
  };
  auto single = [&](const char* what) {
    if (parts_.size() != 1)
      fail(parts_[1].b,
           std::string("illegal parallel combination: ") + what + " takes no other operation");
  };
  // Sequencer-only instructions.
  if (is_ident(lead, "NOP") || is_ident(lead, "IDLE") || is_ident(lead, "IDLE16")) {
    no_cond(lead.text.c_str());
    single(lead.text.c_str());
    if (p0.e != p0.b + 1) fail(p0.b + 1, "unexpected text after " + lead.text);
    d.form = is_ident(lead, "NOP")    ? Form::Type21Nop
             : is_ident(lead, "IDLE") ? Form::Type22Idle
                                      : Form::Type22Idle16;
    return d;
  }
  if (is_ident(lead, "PUSH") || is_ident(lead, "POP") || is_ident(lead, "FLUSH")) {
    no_cond("PUSH/POP/FLUSH CACHE");
    d.form = Form::Type20Stack;
    for (const auto& p : parts_) {
      int bit = -1;
      if (p.e - p.b == 2 && kw(p.b, "FLUSH", p.e) && kw(p.b + 1, "CACHE", p.e)) bit = 0;
      if (p.e - p.b == 2 && (kw(p.b, "PUSH", p.e) || kw(p.b, "POP", p.e))) {
        const bool push = kw(p.b, "PUSH", p.e);
        if (kw(p.b + 1, "LOOP", p.e)) bit = push ? 6 : 5;
        if (kw(p.b + 1, "STS", p.e)) bit = push ? 4 : 3;
        if (kw(p.b + 1, "PCSTK", p.e)) bit = push ? 2 : 1;
      }
      if (bit < 0) fail(p.b, "expected PUSH/POP LOOP, STS or PCSTK, or FLUSH CACHE");
      if (d.stack & (1 << bit)) fail(p.b, "stack operation given twice");
      d.stack = static_cast<std::uint8_t>(d.stack | (1 << bit));
    }
    return d;
  }
  if (is_ident(lead, "BIT")) {
    no_cond("BIT");
    single("BIT");
    size_t i = p0.b + 1;
    static const char* ops[] = {"SET", "CLR", "TGL", "", "TST", "XOR"};
    int bop = -1;
    for (int k = 0; k < 6; ++k)
      if (*ops[k] && kw(i, ops[k], p0.e)) bop = k;
    if (bop < 0) fail(i < p0.e ? i : p0.e - 1, "expected SET, CLR, TGL, TST or XOR after BIT");
    ++i;
    const int sreg = i < p0.e ? register_code(t_[i]) : -1;
    if (sreg < 0x70 || sreg > 0x7F || !sreg_name(static_cast<std::uint8_t>(sreg & 15)))
      fail(i < p0.e ? i : p0.e - 1,
           "expected a system register (MODE1, MODE2, IRPTL, IMASK, IMASKP, ASTAT, STKY, USTAT1, "
           "USTAT2)");
    ++i;
    if (i >= p0.e) fail(p0.e - 1, "expected a bit mask");
    d.form = Form::Type18Bit;
    d.bop = static_cast<std::uint8_t>(bop);
    d.sreg = static_cast<std::uint8_t>(sreg & 15);
    d.imm = word32(eval({i, p0.e}), t_[i].loc);
    return d;
  }
  if (is_ident(lead, "DO")) {
    no_cond("DO");
    single("DO UNTIL");
    return build_do(p0, nullptr);
  }
  if (is_ident(lead, "LCNTR") && parts_.size() > 2 && kw(parts_[1].b, "DO", parts_[1].e))
    fail(parts_[2].b,
         "illegal parallel combination: LCNTR = ..., DO ... UNTIL LCE takes no other operation");
  if (is_ident(lead, "LCNTR") && parts_.size() == 2 && kw(parts_[1].b, "DO", parts_[1].e)) {
    no_cond("LCNTR = ..., DO");
    return build_do(parts_[1], &p0);
  }
  if ((is_ident(lead, "MODIFY") || is_ident(lead, "BITREV")) && punct(p0.b + 1, "(", p0.e)) {
    // MODIFY(I, imm32) / BITREV(I, imm32) (type 19) stand alone; MODIFY(I, M) is type 7.
    size_t i = p0.b + 2;
    const int ir = i < p0.e ? register_code(t_[i]) : -1;
    const int second = i + 2 < p0.e ? register_code(t_[i + 2]) : -1;
    if (!is_i_reg(ir)) fail(i < p0.e ? i : p0.e - 1, "expected an I register");
    if (is_ident(lead, "BITREV") || !is_m_reg(second)) {
      no_cond(is_ident(lead, "BITREV") ? "BITREV" : "MODIFY(I, immediate)");
      single("MODIFY/BITREV with an immediate");
      if (!punct(i + 1, ",", p0.e)) fail(i + 1, "expected ',' after the I register");
      if (!punct(p0.e - 1, ")", p0.e) || p0.e - 1 <= i + 2) fail(p0.e - 1, "expected ')'");
      d.form = Form::Type19ModifyImm;
      d.bitrev = is_ident(lead, "BITREV");
      d.g = (ir & 15) >= 8;
      d.i = ir & 7;
      const Value v = eval({i + 2, p0.e - 1});
      d.imm = static_cast<std::int32_t>(word32(v, t_[i + 2].loc));
      return d;
    }
  }
  // General form: [flow [, ELSE]] [compute (1-3 parts)] [transfers].
  std::optional<Flow> flow;
  bool else_branch = false;
  if (is_ident(lead, "JUMP") || is_ident(lead, "CALL") || is_ident(lead, "RTS") ||
      is_ident(lead, "RTI")) {
    flow = parse_flow(p0);
    first = 1;
    if (first < parts_.size() && kw(parts_[first].b, "ELSE", parts_[first].e)) {
      else_branch = true;
      parts_[first].b++;
      if (parts_[first].b >= parts_[first].e)
        fail(parts_[first].b - 1, "expected an operation after ELSE");
    }
  }
  for (size_t p = first; p < parts_.size(); ++p)
    if (kw(parts_[p].b, "ELSE", parts_[p].e))
      fail(parts_[p].b, "ELSE must follow IF cond JUMP/CALL/RTS/RTI");
  Matched cm;
  bool have_compute = false, shift_imm = false;
  size_t next = first;
  for (size_t k = 3; k >= 1 && !have_compute; --k)
    if (match_compute(first, k, false, cm)) {
      have_compute = true;
      next = first + k;
    }
  if (!have_compute && match_compute(first, 1, true, cm)) {
    have_compute = shift_imm = true;
    next = first + 1;
  }
  if (have_compute && cm.defaulted)
    warn(parts_[first].b, std::string("no multiplier modifier: ADI's default (") +
                              (cm.op->tokens[static_cast<size_t>(cm.op->default_modifier) + 1]) +
                              ") is taken");
  std::vector<Move> moves;
  for (size_t p = next; p < parts_.size(); ++p) {
    Matched probe;
    if (match_compute(p, 1, false, probe) || match_compute(p, 1, true, probe) ||
        match_compute(p, 2, false, probe))
      fail(parts_[p].b, p == next && have_compute
                            ? multifunction_diagnosis(first)
                            : "the compute operation must come first in a multi-part "
                              "instruction (ADI rule): write it before the transfers");
    moves.push_back(parse_move(parts_[p]));
  }
  d.cond = static_cast<std::uint8_t>(cond);
  if (flow)
    return build_flow(d, *flow, else_branch, have_compute && !shift_imm ? &cm : nullptr, shift_imm,
                      moves);
  if (shift_imm) return build_shift(d, cm, moves);
  d.compute = have_compute ? compute_word(cm) : 0;
  return build_moves(d, moves, have_compute);
}

Decoded Statement::build_do(Range p, const Range* lcntr) const {
  Decoded d;
  size_t i = p.b + 1;
  if (i >= p.e) fail(p.b, "expected the loop end after DO");
  const size_t until = [&] {
    for (size_t k = p.e; k-- > i;)
      if (kw(k, "UNTIL", p.e)) return k;
    return p.e;
  }();
  if (until == p.e) fail(p.e - 1, "expected UNTIL in DO ... UNTIL");
  std::int64_t off;
  if (punct(i, "(", until) && kw(i + 1, "PC", until) && punct(i + 2, ",", until) &&
      punct(until - 1, ")", until)) {
    const Value v = eval({i + 3, until - 1});
    check_target(v, t_[i + 3].loc);
    off = pc_offset(v);
  } else {
    const Value v = eval({i, until});
    check_target(v, t_[i].loc);
    off = v.v - static_cast<std::int64_t>(ctx_.pc);
  }
  if (off < -(1 << 23) || off >= (1 << 23))
    fail(i, "loop end out of range: offset does not fit 24 bits");
  size_t c = until + 1;
  const int term = parse_condition(c, p.e, true);
  if (c != p.e) fail(c, "unexpected text after the termination condition");
  d.imm = off;
  if (!lcntr) {
    d.form = Form::Type13Do;
    d.cond = static_cast<std::uint8_t>(term);
    return d;
  }
  if (term != 15) fail(until + 1, "LCNTR = ..., DO needs UNTIL LCE");
  const Range& l = *lcntr;
  if (!punct(l.b + 1, "=", l.e) || l.b + 2 >= l.e) fail(l.b, "expected LCNTR = count");
  const int reg = (l.e - l.b == 3) ? register_code(t_[l.b + 2]) : -1;
  if (reg >= 0) {
    d.form = Form::Type12LoopUreg;
    d.ureg = static_cast<std::uint8_t>(reg);
    return d;
  }
  const Value n = eval({l.b + 2, l.e});
  if (n.v < 0 || n.v > 0xFFFF)
    fail(l.b + 2, "loop count " + std::to_string(n.v) + " does not fit 16 bits (0..65535)");
  d.form = Form::Type12LoopImm;
  d.count = static_cast<std::uint16_t>(n.v);
  return d;
}

}  // namespace bdda::sharc::detail
