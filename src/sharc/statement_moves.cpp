// Transfers: types 1-5, 7 and 14-17 (build_moves) and the immediate shifts, type 6 (build_shift).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "statement_builder.h"

namespace bdda::sharc::detail {

Decoded Statement::build_shift(Decoded d, const Matched& m, const std::vector<Move>& moves) const {
  d.shiftop = m.op->opcode;
  d.rn = m.c.rn;
  d.rx = m.c.rx;
  const bool field = (d.shiftop >= 0x10 && d.shiftop <= 0x1B);
  if (field) {
    const Value bit = eval(m.exprs[0]), len = eval(m.exprs[1]);
    if (bit.v < 0 || bit.v > 63)
      fail(m.exprs[0].b, "bit position " + std::to_string(bit.v) + " does not fit 6 bits (0..63)");
    if (len.v < 0 || len.v > 63)
      fail(m.exprs[1].b, "field length " + std::to_string(len.v) + " does not fit 6 bits (0..63)");
    d.imm = len.v << 6 | bit.v;
  } else {
    const Value v = eval(m.exprs[0]);
    if (v.v < -128 || v.v > 127)
      fail(m.exprs[0].b,
           "shift count/bit " + std::to_string(v.v) + " does not fit 8 bits (-128..127)");
    d.imm = v.v & 0xFFF;  // sign-extended into data[11:8] as ADI's assembler does (§1.5)
  }
  if (moves.empty()) {
    d.form = Form::Type6Shift;
    return d;
  }
  if (moves.size() > 1)
    fail(parts_.back().b, "illegal parallel combination: an immediate shift allows one transfer");
  const Move& mv = moves[0];
  if (!((mv.kind == Move::Load || mv.kind == Move::Store) && mv.mem.mode == MemRef::PostM))
    fail_at(mv.loc,
            "illegal parallel combination: an immediate shift allows only dreg <-> DM/PM(Ia, Mb)");
  if (mv.reg > 15)
    fail_at(mv.loc, "register illegal in that slot: an immediate shift moves only R0-R15");
  d.form = Form::Type6ShiftMove;
  d.g = mv.mem.pm;
  d.d = mv.kind == Move::Store;
  d.i = mv.mem.ireg & 7;
  d.m = mv.mem.mreg & 7;
  d.dreg = static_cast<std::uint8_t>(mv.reg);
  return d;
}

Decoded Statement::build_moves(Decoded d, const std::vector<Move>& moves, bool have_compute) const {
  const bool cond = d.cond != 31;
  if (moves.empty()) {
    if (!have_compute) fail(b_, "expected an instruction");
    d.form = Form::Type2Compute;
    return d;
  }
  if (moves.size() == 2) {
    const Move *dm = nullptr, *pm = nullptr;
    for (const auto& mv : moves) {
      if (!(mv.kind == Move::Load || mv.kind == Move::Store) || mv.mem.mode != MemRef::PostM)
        fail_at(mv.loc,
                "illegal parallel combination: two transfers must be dreg <-> DM(Ia, Mb) and "
                "dreg <-> PM(Ic, Md)");
      (mv.mem.pm ? pm : dm) = &mv;
    }
    if (!dm || !pm)
      fail_at(moves[1].loc,
              "illegal parallel combination: a dual move needs one DM and one PM transfer");
    if (dm->reg > 15 || pm->reg > 15)
      fail_at((dm->reg > 15 ? dm : pm)->loc,
              "register illegal in that slot: a dual move transfers only R0-R15");
    if (cond) fail(b_, "a compute with two transfers (type 1) cannot be conditional");
    d.form = Form::Type1DualMove;
    d.dm_write = dm->kind == Move::Store;
    d.dm_dreg = static_cast<std::uint8_t>(dm->reg);
    d.dm_i = dm->mem.ireg & 7;
    d.dm_m = dm->mem.mreg & 7;
    d.pm_write = pm->kind == Move::Store;
    d.pm_dreg = static_cast<std::uint8_t>(pm->reg);
    d.pm_i = pm->mem.ireg & 7;
    d.pm_m = pm->mem.mreg & 7;
    return d;
  }
  if (moves.size() > 2)
    fail_at(moves[2].loc, "illegal parallel combination: at most two transfers");
  const Move& mv = moves[0];
  auto standalone = [&](const char* what) {
    if (have_compute)
      fail_at(mv.loc, std::string("illegal parallel combination: ") + what +
                          " cannot be combined with a compute");
    if (cond) fail(b_, std::string(what) + " cannot be conditional");
  };
  auto writable = [&](int reg) {
    if (!ureg_writable(static_cast<std::uint8_t>(reg)))
      fail_at(mv.loc, std::string(ureg_name(static_cast<std::uint8_t>(reg))) + " is read-only");
  };
  switch (mv.kind) {
    case Move::Modify:
      d.form = Form::Type7Modify;
      d.g = mv.ireg >= 8;
      d.i = mv.ireg & 7;
      d.m = mv.mreg & 7;
      return d;
    case Move::RegReg:
      writable(mv.reg);
      d.form = Form::Type5UregUreg;
      d.ureg = static_cast<std::uint8_t>(mv.reg);
      d.src_ureg = static_cast<std::uint8_t>(mv.src);
      return d;
    case Move::RegImm:
      standalone("an immediate load");
      writable(mv.reg);
      d.form = Form::Type17ImmToUreg;
      d.ureg = static_cast<std::uint8_t>(mv.reg);
      d.imm = word32(mv.imm, mv.imm_loc, ctx_);
      return d;
    case Move::StoreImm:
      standalone("storing an immediate");
      if (mv.mem.mode != MemRef::PostM)
        fail_at(mv.mem.loc, "an immediate store needs DM(Ia, Mb) or PM(Ic, Md)");
      d.form = Form::Type16ImmToMem;
      d.g = mv.mem.pm;
      d.i = mv.mem.ireg & 7;
      d.m = mv.mem.mreg & 7;
      d.imm = word32(mv.imm, mv.imm_loc, ctx_);
      return d;
    case Move::Load:
    case Move::Store:
      break;
  }
  if (mv.kind == Move::Load) writable(mv.reg);
  const MemRef& mem = mv.mem;
  d.g = mem.pm;
  d.d = mv.kind == Move::Store;
  d.i = mem.ireg & 7;
  switch (mem.mode) {
    case MemRef::PostM:
    case MemRef::PreM: {
      d.form = Form::Type3UregMem;
      d.u = mem.mode == MemRef::PostM;
      d.m = mem.mreg & 7;
      d.ureg = static_cast<std::uint8_t>(mv.reg);
      const int group = mv.reg >> 4;
      if (group >= 1 && group <= 4 && ((mv.reg & 15) >= 8) == mem.pm && !(d.u == 0 && d.d == 0))
        fail_at(mv.loc, std::string(ureg_name(static_cast<std::uint8_t>(mv.reg))) +
                            " belongs to the addressing DAG: only a pre-modify read DM/PM(Mb, "
                            "Ia) may transfer it");
      return d;
    }
    case MemRef::PostImm:
    case MemRef::PreImm: {
      const std::int64_t v = mem.imm.v;
      // ADI: an unconditional pre-modify transfer with no compute is type 15 (32-bit offset,
      // even for a data register and a small offset); otherwise a dreg with a 6-bit
      // modifier is type 4 (docs/sharc-encoding.md §3).
      const bool type15 = mem.mode == MemRef::PreImm && !have_compute && !cond;
      std::int64_t v6 = v;
      if (!type15 && mv.reg <= 15 && v >= 32 && v <= 63) {
        // The a21000 accepts 32..63 and wraps it into the 6-bit field (sharc.md §1.3 type 4).
        v6 = v - 64;
        if (ctx_.warn)
          ctx_.warn(mem.loc, "immediate modifier " + std::to_string(v) +
                                 " does not fit 6 bits (-32..31): wrapped to " +
                                 std::to_string(v6));
      }
      if (!type15 && mv.reg <= 15 && v6 >= -32 && v6 <= 31) {
        d.form = Form::Type4DregImmMod;
        d.u = mem.mode == MemRef::PostImm;
        d.dreg = static_cast<std::uint8_t>(mv.reg);
        d.imm = v6;
        return d;
      }
      if (mem.mode == MemRef::PreImm && !have_compute && !cond) {
        d.form = Form::Type15Offset;
        d.ureg = static_cast<std::uint8_t>(mv.reg);
        if (mem.pm) {
          if (v < -(1 << 23) || v > 0xFFFFFF)
            fail_at(mem.loc, "PM offset " + std::to_string(v) + " does not fit 24 bits");
          d.imm = (v & 0x800000) ? (v & 0xFFFFFF) - (1 << 24) : (v & 0xFFFFFF);
        } else {
          d.imm = static_cast<std::int32_t>(word32(mem.imm, mem.loc));
        }
        const int group = mv.reg >> 4;
        if (group >= 1 && group <= 4 && ((mv.reg & 15) >= 8) == mem.pm && d.d == 1)
          fail_at(mv.loc, std::string(ureg_name(static_cast<std::uint8_t>(mv.reg))) +
                              " belongs to the addressing DAG and cannot be written through it");
        return d;
      }
      if (mv.reg > 15)
        fail_at(mv.loc,
                "register illegal in that slot: an immediate modifier moves only R0-R15 (or use "
                "DM(offset, Ia) alone)");
      fail_at(mem.loc,
              "immediate modifier " + std::to_string(v) + " does not fit 6 bits (-32..31)");
    }
    case MemRef::Direct: {
      standalone("a direct-address transfer");
      d.form = Form::Type14Direct;
      d.ureg = static_cast<std::uint8_t>(mv.reg);
      const std::uint32_t a = word32(mem.imm, mem.loc);
      if (mem.pm && a > 0xFFFFFF) fail_at(mem.loc, "PM address does not fit 24 bits");
      d.imm = a;
      return d;
    }
  }
  return d;
}

}  // namespace bdda::sharc::detail
