// Compute operations: matching a part against the compute table (compute_ops.h), its 23-bit
// compute word, and the diagnosis of a multifunction that does not fit (types 1-7, 9-11's
// compute field).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "statement_builder.h"

namespace bdda::sharc::detail {

bool Statement::match(const ComputeOp& op, size_t ti, size_t si, size_t se, Matched& m) const {
  if (ti == op.tokens.size()) return si == se;
  if (static_cast<int>(ti) == op.default_modifier && !punct(si, "(", se)) {
    m.defaulted = true;  // "(SSF)" / "(SF)" omitted: ADI's default
    return match(op, ti + 3, si, se, m);
  }
  const std::uint8_t kind = op.kind[ti];
  if (kind == kExprToken) {
    for (size_t end = si + 1; end <= se; ++end) {
      if (!syntax_ok(si, end)) continue;
      Matched copy = m;
      copy.exprs.push_back({si, end});
      if (match(op, ti + 1, end, se, copy)) {
        m = copy;
        return true;
      }
    }
    return false;
  }
  if (si >= se) return false;
  if (kind != kLiteralToken) {
    const auto slot = static_cast<Slot>(kind & ~kFloatFlag);
    int r = data_register(t_[si], (kind & kFloatFlag) ? 'F' : 'R');
    if (r < slot_base(slot) || r >= slot_base(slot) + slot_span(slot)) {
      if (!relaxed_ || r < 0) return false;
      if (m.bad_slot < 0) {
        m.bad_slot = slot;
        m.bad_reg = r;
        m.bad_at = si;
      }
      r = slot_base(slot);
    }
    if ((m.bound & (1u << slot)) && slot_get(m.c, slot) != r) return false;
    m.bound = static_cast<std::uint16_t>(m.bound | (1u << slot));
    slot_set(m.c, slot, r);
    return match(op, ti + 1, si + 1, se, m);
  }
  if (t_[si].kind == Tok::String || !iequals(t_[si].text, op.tokens[ti])) {
    if (!(relaxed_ && t_[si].kind == Tok::Ident && is_modifier_word(op.tokens[ti]) &&
          is_modifier_word(t_[si].text)))
      return false;
    if (m.want_mod.empty()) {
      m.want_mod = op.tokens[ti];
      m.got_mod = upper(t_[si].text);
      m.bad_at = si;
    }
  }
  return match(op, ti + 1, si + 1, se, m);
}

bool Statement::syntax_ok(size_t b, size_t e) const {
  Context probe;
  probe.allow_undefined = true;
  try {
    evaluate(t_, b, e, probe);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool Statement::match_compute(size_t p, size_t k, bool shift_imm, Matched& out) const {
  if (p + k > parts_.size()) return false;
  const Range r{parts_[p].b, parts_[p + k - 1].e};
  for (const auto& op : compute_ops()) {
    if ((op.cls == OpClass::ShiftImm) != shift_imm) continue;
    if (op.parts != k) continue;
    // Without expression operands a template matches only as many tokens as it has.
    if (op.cls != OpClass::ShiftImm && op.tokens.size() != r.e - r.b &&
        !(op.default_modifier >= 0 && op.tokens.size() == r.e - r.b + 3))
      continue;
    if (relaxed_ && op.cls != OpClass::Multi && op.cls != OpClass::MultiDual) continue;
    Matched m;
    m.op = &op;
    if (match(op, 0, r.b, r.e, m)) {
      out = m;
      return true;
    }
  }
  return false;
}

std::uint32_t Statement::compute_word(const Matched& m) const {
  Compute c = m.c;
  switch (m.op->cls) {
    case OpClass::Alu:
      c.kind = ComputeKind::Alu;
      break;
    case OpClass::AluDual:
      c.kind = ComputeKind::AluDual;
      break;
    case OpClass::Mul:
      c.kind = ComputeKind::Mul;
      break;
    case OpClass::Shift:
      c.kind = ComputeKind::Shift;
      break;
    case OpClass::Multi:
      c.kind = ComputeKind::Multi;
      break;
    case OpClass::MultiDual:
      c.kind = ComputeKind::MultiDual;
      break;
    case OpClass::MrTransfer:
      c.kind = ComputeKind::MrTransfer;
      c.mr_to_reg = (m.op->opcode & 0x10) == 0;
      c.mreg = m.op->opcode & 0xF;
      break;
    case OpClass::ShiftImm:
      break;
  }
  c.opcode = m.op->opcode;
  if (c.kind == ComputeKind::Multi || c.kind == ComputeKind::MultiDual) {
    // Unused multifunction operand slots hold their bank's first register (field 0).
    if (!(m.op->slots_used & (1u << SlotXm))) c.rxm = 0;
    if (!(m.op->slots_used & (1u << SlotYm))) c.rym = 4;
    if (!(m.op->slots_used & (1u << SlotXa))) c.rxa = 8;
    if (!(m.op->slots_used & (1u << SlotYa))) c.rya = 12;
  }
  return encode_compute(c);
}

std::string Statement::multifunction_diagnosis(size_t p) const {
  Matched add, sub;
  if (match_compute(p, 1, false, add) && match_compute(p + 1, 1, false, sub) &&
      add.op->cls == OpClass::Alu && sub.op->cls == OpClass::Alu &&
      (add.op->opcode & 0x7F) == 0x01 && (sub.op->opcode & 0x7F) == 0x02)
    return "illegal dual add/subtract: both parts must use the same operands, Ra = Rx + Ry, "
           "Rs = Rx - Ry";
  static const char* names[SlotCount] = {"",
                                         "",
                                         "",
                                         "",
                                         "",
                                         "",
                                         "",
                                         "the multiplier's x operand",
                                         "the multiplier's y operand",
                                         "the ALU's x operand",
                                         "the ALU's y operand"};
  for (size_t k = 3; k >= 2; --k) {
    Matched m;
    relaxed_ = true;
    const bool hit = match_compute(p, k, false, m);
    relaxed_ = false;
    if (!hit) continue;
    if (m.bad_slot >= 0) {
      const auto slot = static_cast<Slot>(m.bad_slot);
      const int base = slot_base(slot);
      const char letter = t_[m.bad_at].text[0] == 'F' || t_[m.bad_at].text[0] == 'f' ? 'F' : 'R';
      return "illegal multifunction operand: " + std::string(names[slot]) + " must be one of " +
             letter + std::to_string(base) + "-" + letter + std::to_string(base + 3) +
             " (multiplier x R0-R3, y R4-R7; ALU x R8-R11, y R12-R15), found " + t_[m.bad_at].text;
    }
    if (!m.want_mod.empty())
      return "illegal multifunction modifier: this multiplication allows only (" + m.want_mod +
             "), found (" + m.got_mod + ")";
  }
  return "illegal parallel combination: these compute operations do not form a multifunction "
         "instruction (a multiplication Rm = Rx * Ry (SSFR), MRF/Rm = MRF +/- Rx * Ry, or "
         "Fm = Fx * Fy, with x R0-R3 and y R4-R7, then an ALU +, -, (x + y)/2 or a dual "
         "add/subtract with x R8-R11 and y R12-R15)";
}

}  // namespace bdda::sharc::detail
