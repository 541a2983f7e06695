// The statement builder shared by statement*.cpp: one assembler statement (the tokens between
// two ';') parsed into a Decoded and encoded through the shared table. Split along the
// instruction types (docs/sharc-encoding.md): statement.cpp (parts, entry), statement_operands
// (conditions, memory, transfers, branch modifiers), statement_compute (compute field),
// statement_build (type selection, sequencer-only types), statement_moves (types 1-7,
// 14-17), statement_flow (types 8-11). Internal to src/sharc.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compute_ops.h"
#include "statement.h"

namespace bdda::sharc::detail {

struct Range {
  size_t b, e;
};

bool is_ident(const Token& t, const char* kw);

// Register number of "R<n>"/"F<n>" (letter given), or -1.
int data_register(const Token& t, char letter);

int register_code(const Token& t);

bool is_i_reg(int code);
bool is_m_reg(int code);

struct MemRef {
  bool pm = false;
  enum Mode { PostM, PreM, PostImm, PreImm, Direct } mode = Direct;
  int ireg = 0, mreg = 0;  // register numbers 0..15
  Value imm;
  Loc loc;
};

struct Move {
  enum Kind { Load, Store, StoreImm, RegReg, RegImm, Modify } kind = Load;
  int reg = 0;  // ureg code (Load dest / Store source / RegReg dest / RegImm dest)
  int src = 0;  // RegReg source
  MemRef mem;
  Value imm;
  int ireg = 0, mreg = 0;  // Modify
  Loc loc, imm_loc;
};

struct Flow {
  enum Kind { Jump, Call, Rts, Rti } kind = Jump;
  enum Target { Direct, PcRel, Indirect } target = Direct;
  Value expr;
  Loc expr_loc;
  int ireg = 0, mreg = 0;
  bool db = false, la = false, ci = false, lr = false;
  Loc loc;
};

struct Matched {
  const ComputeOp* op = nullptr;
  Compute c;
  std::vector<Range> exprs;
  std::uint16_t bound = 0;  // slots already bound (a slot used twice must hold one register)
  bool defaulted = false;   // the multiplier modifier was omitted and ADI's default taken
  // Relaxed matching (diagnosis only): the first operand outside its slot's registers and the
  // first modifier that differs from the template's.
  int bad_slot = -1, bad_reg = 0;
  size_t bad_at = 0;
  std::string want_mod, got_mod;
};

bool is_modifier_word(const std::string& t);

class Statement {
 public:
  Statement(const std::vector<Token>& t, size_t b, size_t e, const Context& ctx)
      : t_(t), b_(b), e_(e), ctx_(ctx) {}

  std::uint64_t run();

 private:
  // ---- helpers ----------------------------------------------------------------------------
  [[noreturn]] void fail(size_t i, const std::string& why) const {
    fail_at(i < t_.size() ? t_[i].loc : t_[e_ - 1].loc, why);
  }
  bool punct(size_t i, const char* p, size_t end) const {
    return i < end && t_[i].kind == Tok::Punct && t_[i].text == p;
  }
  bool kw(size_t i, const char* k, size_t end) const { return i < end && is_ident(t_[i], k); }
  void expect_punct(size_t& i, const char* p, size_t end, const char* context) const {
    if (!punct(i, p, end))
      fail(i < end ? i : end - 1, std::string("expected '") + p + "' " + context);
    ++i;
  }
  Value eval(Range r) const { return evaluate(t_, r.b, r.e, ctx_); }
  std::string text(size_t b, size_t e) const {
    std::string s;
    for (size_t k = b; k < e; ++k) s += (k > b ? " " : "") + t_[k].text;
    return s;
  }
  // Offset of a PC-relative operand: an address (label) becomes label - PC, a number is the
  // offset itself (so `(PC, 3)` and `(PC, loop_end)` both work as in ADI sources).
  std::int64_t pc_offset(const Value& v) const { return v.reloc ? v.v - ctx_.pc : v.v; }
  // Branch and loop targets are PM code addresses: a DM data label there is a mistake.
  void check_target(const Value& v, const Loc& at) const {
    if (v.dm_label)
      fail_at(at, "branch target is a DM data address, expected a PM code label or address");
  }

  size_t find_top(size_t b, size_t e, const char* p) const {
    int depth = 0;
    for (size_t i = b; i < e; ++i) {
      if (t_[i].kind != Tok::Punct) continue;
      if (t_[i].text == "(" || t_[i].text == "[") ++depth;
      if (t_[i].text == ")" || t_[i].text == "]") --depth;
      if (depth == 0 && t_[i].text == p) return i;
    }
    return e;
  }

  void split_parts();

  // ---- compute templates ------------------------------------------------------------------
  bool match(const ComputeOp& op, size_t ti, size_t si, size_t se, Matched& m) const;

  bool syntax_ok(size_t b, size_t e) const;

  // Tries to match parts [p, p+k) against all compute templates with k parts.
  bool match_compute(size_t p, size_t k, bool shift_imm, Matched& out) const;

  std::uint32_t compute_word(const Matched& m) const;

  // ---- parts --------------------------------------------------------------------------------
  int parse_condition(size_t& i, size_t end, bool for_do) const;

  MemRef parse_mem(size_t& i, size_t end) const;

  bool is_mem_start(size_t i, size_t end) const;

  Move parse_move(Range r) const;

  void parse_modifiers(size_t& i, size_t end, Flow& f) const;

  Flow parse_flow(Range r) const;

  bool is_modifier_list(size_t i, size_t end) const;

  // ---- instruction building -----------------------------------------------------------------
  Decoded build();

  Decoded build_shift(Decoded d, const Matched& m, const std::vector<Move>& moves) const;

  Decoded build_moves(Decoded d, const std::vector<Move>& moves, bool have_compute) const;

  Decoded build_flow(Decoded d, const Flow& f, bool else_branch, const Matched* cm, bool shift_imm,
                     const std::vector<Move>& moves) const;

  Decoded build_do(Range p, const Range* lcntr) const;

  void warn(size_t i, const std::string& why) const;

  // Why parts [p, p + k) that each are a compute do not form a multifunction instruction.
  std::string multifunction_diagnosis(size_t p) const;

  const std::vector<Token>& t_;
  size_t b_, e_;
  const Context& ctx_;
  std::vector<Range> parts_;
  mutable bool relaxed_ = false;
};

}  // namespace bdda::sharc::detail
