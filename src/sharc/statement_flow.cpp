// Branches: JUMP/CALL/RTS/RTI, types 8-11 (build_flow).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "statement_builder.h"

namespace bdda::sharc::detail {

Decoded Statement::build_flow(Decoded d, const Flow& f, bool else_branch, const Matched* cm,
                              bool shift_imm, const std::vector<Move>& moves) const {
  if (shift_imm)
    fail(parts_[1].b, "illegal parallel combination: an immediate shift cannot go with a branch");
  if (else_branch && d.cond == 31) fail(b_, "ELSE needs IF cond before the branch");
  if (else_branch && !cm && moves.empty()) fail(b_, "ELSE needs an operation after it");
  d.compute = cm ? compute_word(*cm) : 0;
  d.db = f.db;
  d.la = f.la;
  d.ci = f.ci;
  d.lr = f.lr;
  d.else_branch = else_branch;
  auto rel6 = [&](std::int64_t off) {
    if (off < -32 || off > 31)
      fail_at(f.expr_loc, "jump target out of range: PC-relative offset " + std::to_string(off) +
                              " does not fit 6 bits (-32..31) in a jump with a parallel operation");
    return off;
  };
  const std::int64_t target_off =
      f.target == Flow::PcRel ? pc_offset(f.expr) : f.expr.v - static_cast<std::int64_t>(ctx_.pc);
  if (f.kind == Flow::Rts || f.kind == Flow::Rti) {
    if (!moves.empty())
      fail_at(moves[0].loc, "illegal parallel combination: RTS/RTI allows only a compute");
    d.form = Form::Type11Return;
    d.rti = f.kind == Flow::Rti;
    d.else_branch = else_branch;
    return d;
  }
  d.call = f.kind == Flow::Call;
  if (!moves.empty()) {
    if (moves.size() > 1)
      fail_at(moves[1].loc, "illegal parallel combination: a jump allows one DM transfer");
    const Move& mv = moves[0];
    if (!((mv.kind == Move::Load || mv.kind == Move::Store) && !mv.mem.pm &&
          mv.mem.mode == MemRef::PostM))
      fail_at(mv.loc, "illegal parallel combination: a jump allows only dreg <-> DM(Ia, Mb)");
    if (mv.reg > 15) fail_at(mv.loc, "register illegal in that slot: only R0-R15 with a jump");
    if (d.call || f.db || f.la || f.ci)
      fail_at(f.loc,
              "a jump with a transfer (type 10) is a plain JUMP: no CALL, (DB), (LA) or (CI)");
    if (!else_branch) fail_at(mv.loc, "a jump with a transfer needs IF cond JUMP ..., ELSE ...");
    if (mv.kind == Move::Load) {
      if (!ureg_writable(static_cast<std::uint8_t>(mv.reg))) fail_at(mv.loc, "read-only register");
    }
    d.dm_write = mv.kind == Move::Store;
    d.dm_dreg = static_cast<std::uint8_t>(mv.reg);
    d.dm_i = mv.mem.ireg & 7;
    d.dm_m = mv.mem.mreg & 7;
    if (f.target == Flow::Indirect) {
      d.form = Form::Type10Indirect;
      d.pm_i = f.ireg & 7;
      d.pm_m = f.mreg & 7;
    } else {
      d.form = Form::Type10Rel6;
      d.imm = rel6(target_off);
    }
    return d;
  }
  if (f.target == Flow::Indirect) {
    d.form = Form::Type9Indirect;
    d.pm_i = f.ireg & 7;
    d.pm_m = f.mreg & 7;
    return d;
  }
  if (cm || else_branch) {
    d.form = Form::Type9Rel6;
    d.imm = rel6(target_off);
    return d;
  }
  if (f.target == Flow::Direct) {
    if (f.expr.v < 0 || f.expr.v > 0xFFFFFF)
      fail_at(f.expr_loc, "jump target out of range: address does not fit 24 bits");
    d.form = Form::Type8Jump;
    d.imm = f.expr.v;
    return d;
  }
  if (target_off < -(1 << 23) || target_off >= (1 << 23))
    fail_at(f.expr_loc, "jump target out of range: PC-relative offset does not fit 24 bits");
  d.form = Form::Type8JumpRel;
  d.imm = target_off;
  return d;
}

}  // namespace bdda::sharc::detail
