// The assembler driver: preprocessing, two passes over the statements, segments placed by the
// memory description, directives, and the image / listing / map outputs.
#include "bdda/sharc/assembler.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bdda/error.h"
#include "directive.h"
#include "lexer.h"
#include "preprocessor.h"
#include "statement.h"

namespace bdda::sharc {
namespace detail {
namespace {

std::string hex(std::uint64_t v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*llX", digits, static_cast<unsigned long long>(v));
  return buf;
}

struct SymbolInfo {
  Symbol sym;
  Loc loc;
};

struct SegmentState {
  MemorySegment mem;
  std::uint32_t next = 0;
  bool used = false;
};

class Assembler {
 public:
  Assembler(const AssembleOptions& o) : memory_(o.memory ? *o.memory : default_memory_map()) {}

  AssemblyOutput run(const std::vector<SourceLine>& lines) {
    for (const auto& l : lines) line_text_[{l.file ? *l.file : std::string(), l.line}] = l.original;
    tokens_ = tokenize(lines);
    const MemoryMap initial = memory_;
    pass(false);
    memory_ = initial;
    pass(true);
    return finish();
  }

 private:
  bool punct(size_t i, const char* p, size_t e) const {
    return i < e && tokens_[i].kind == Tok::Punct && tokens_[i].text == p;
  }

  Context context(std::uint32_t pc) const {
    Context c;
    c.pc = pc;
    c.lookup = [this](const std::string& name) -> std::optional<Value> {
      auto it = symbols_.find(name);
      if (it == symbols_.end()) return std::nullopt;
      return Value{it->second.sym.address, 1, false, 0, it->second.sym.space == Space::DM};
    };
    return c;
  }

  void pass(bool final) {
    final_ = final;
    segments_.clear();
    current_ = nullptr;
    size_t b = 0;
    for (size_t i = 0; i < tokens_.size(); ++i) {
      if (!punct(i, ";", tokens_.size())) continue;
      statement(b, i);
      b = i + 1;
    }
    if (b < tokens_.size()) fail_at(tokens_.back().loc, "expected ';' at the end of the statement");
    if (current_ && final)
      fail_at(tokens_.back().loc, "segment " + current_->mem.name + " has no .ENDSEG");
  }

  void define_label(const Token& t) {
    if (reserved_name(t.text))
      fail_at(t.loc, "'" + t.text + "' is a reserved word and cannot be a label");
    if (!current_) fail_at(t.loc, "label '" + t.text + "' outside a segment");
    if (final_) return;
    auto it = symbols_.find(t.text);
    if (it != symbols_.end()) {
      const Loc& p = it->second.loc;
      fail_at(t.loc, "duplicate label '" + t.text + "' (first defined at " +
                         (p.file ? *p.file : "") + ":" + std::to_string(p.line) + ")");
    }
    SymbolInfo s;
    s.sym.name = t.text;
    s.sym.space = current_->mem.space;
    s.sym.address = current_->next;
    s.sym.segment = current_->mem.name;
    s.loc = t.loc;
    symbols_[t.text] = s;
  }

  void statement(size_t b, size_t e) {
    while (b + 1 < e && tokens_[b].kind == Tok::Ident && punct(b + 1, ":", e)) {
      define_label(tokens_[b]);
      b += 2;
    }
    if (b >= e) return;
    const Token& first = tokens_[b];
    if (first.kind == Tok::Directive) return directive(b, e);
    if (!current_)
      fail_at(first.loc, "code only inside a segment (.SEGMENT/PM seg_pmco; ... .ENDSEG;)");
    if (!current_->mem.code)
      fail_at(first.loc,
              "instruction in data segment " + current_->mem.name + " (code needs a code segment)");
    const std::uint32_t pc = reserve(1, first.loc);
    if (final_) {
      const std::uint64_t w = assemble_statement(tokens_, b, e, context(pc));
      image_.code[pc] = w;
      listing_.push_back({pc, w, 12, first.loc});
    }
  }

  std::uint32_t reserve(std::uint32_t words, const Loc& loc) {
    const std::uint64_t at = current_->next;
    if (at + words - 1 > current_->mem.end || at + words < at)
      fail_at(loc, "segment " + current_->mem.name + " overflows its memory (ends at 0x" +
                       hex(current_->mem.end, 5) + ")");
    current_->next = static_cast<std::uint32_t>(at + words);
    current_->used = true;
    return static_cast<std::uint32_t>(at);
  }

  void put_data(std::uint32_t addr, std::uint32_t value, const Loc& loc, bool list_source) {
    auto& mem = current_->mem.space == Space::DM ? image_.dm_data : image_.pm_data;
    if (mem.count(addr)) fail_at(loc, "address 0x" + hex(addr, 5) + " is used twice");
    mem[addr] = value;
    listing_.push_back({addr, value, 8, list_source ? loc : Loc{}});
  }

  void directive(size_t b, size_t e) {
    const Token& d = tokens_[b];
    const std::string& name = d.text;
    if (name == ".SEGMENT" || name == ".SECTION") {
      if (current_)
        fail_at(d.loc, "segment " + current_->mem.name + " is still open (.ENDSEG missing)");
      size_t i = b + 1;
      std::optional<Space> space;
      while (punct(i, "/", e)) {
        ++i;
        if (i >= e || tokens_[i].kind != Tok::Ident) fail_at(d.loc, "expected /PM or /DM");
        const std::string q = upper(tokens_[i].text);
        if (q == "PM" || q == "DM")
          space = q == "PM" ? Space::PM : Space::DM;
        else if (q != "CODE" && q != "DATA" && q != "RAM" && q != "ROM")
          fail_at(tokens_[i].loc, "unknown segment qualifier /" + q);
        ++i;
      }
      if (i + 1 != e || tokens_[i].kind != Tok::Ident)
        fail_at(d.loc, "expected a segment name: .SEGMENT/PM seg_pmco;");
      const std::string seg = tokens_[i].text;
      const MemorySegment* mem = memory_.find(seg);
      if (!mem) fail_at(tokens_[i].loc, "segment '" + seg + "' is not in the memory description");
      if (space && *space != mem->space)
        fail_at(d.loc, "segment '" + seg + "' is in " + (mem->space == Space::PM ? "PM" : "DM") +
                           " memory");
      auto it = segments_.find(upper(seg));
      if (it == segments_.end()) {
        SegmentState s;
        s.mem = *mem;
        s.next = mem->begin;
        it = segments_.emplace(upper(seg), s).first;
        order_.insert(upper(seg));
      }
      current_ = &it->second;
      return;
    }
    if (name == ".ENDSEG") {
      if (!current_) fail_at(d.loc, ".ENDSEG without .SEGMENT");
      if (e != b + 1) fail_at(tokens_[b + 1].loc, "unexpected text after .ENDSEG");
      current_ = nullptr;
      return;
    }
    if (name == ".MEMORY") {
      if (!segments_.empty()) fail_at(d.loc, ".MEMORY must come before the first .SEGMENT");
      memory_.set(parse_memory_directive(tokens_, b, e));
      return;
    }
    if (name == ".GLOBAL") {
      for (size_t i = b + 1; i < e; ++i) {
        if (punct(i, ",", e)) continue;
        if (tokens_[i].kind != Tok::Ident)
          fail_at(tokens_[i].loc, "expected a symbol name in .GLOBAL");
        if (final_) {
          auto it = symbols_.find(tokens_[i].text);
          if (it == symbols_.end())
            fail_at(tokens_[i].loc, ".GLOBAL of undefined symbol '" + tokens_[i].text + "'");
          it->second.sym.global = true;
        }
      }
      return;
    }
    if (name == ".EXTERN")
      fail_at(d.loc,
              ".EXTERN: this assembler links one source file; external symbols are not supported");
    if (name == ".NEWPAGE" || name == ".ROUND_NEAREST") return;
    if (name == ".PRECISION") {
      size_t i = b + 1;
      if (punct(i, "=", e)) ++i;
      if (i + 1 != e || tokens_[i].kind != Tok::Number || tokens_[i].value != 32)
        fail_at(d.loc, "only .PRECISION=32 is supported");
      return;
    }
    if (!current_) fail_at(d.loc, name + " outside a segment");
    if (name == ".ALIGN") {
      const Value v = evaluate(tokens_, b + 1, e, context(current_->next));
      if (v.v <= 0 || v.v > 0x10000)
        fail_at(d.loc, ".ALIGN needs a positive alignment up to 65536");
      const auto n = static_cast<std::uint32_t>(v.v);
      while (current_->next % n) {
        const std::uint32_t a = reserve(1, d.loc);
        if (final_) {
          if (current_->mem.code) {
            image_.code[a] = 0;  // NOP
            listing_.push_back({a, 0, 12, d.loc});
          } else
            put_data(a, 0, d.loc, false);
        }
      }
      return;
    }
    if (name == ".VAR") return var(b, e);
    fail_at(d.loc, "unknown directive " + name);
  }

  // .VAR name; .VAR name[n]; .VAR name = v; .VAR name[n] = v, ...; .VAR a, b, c;
  void var(size_t b, size_t e) {
    const Token& d = tokens_[b];
    if (current_->mem.code)
      fail_at(d.loc, ".VAR needs a data segment (" + current_->mem.name + " holds code)");
    size_t i = b + 1;
    const size_t eq = [&] {
      for (size_t k = i; k < e; ++k)
        if (punct(k, "=", e)) return k;
      return e;
    }();
    std::vector<std::pair<const Token*, std::int64_t>> names;  // name, size (-1 = scalar)
    while (i < eq) {
      if (tokens_[i].kind != Tok::Ident)
        fail_at(tokens_[i].loc, "expected a variable name in .VAR");
      const Token* nm = &tokens_[i++];
      std::int64_t size = -1;
      if (punct(i, "[", eq)) {
        size_t close = i + 1;
        while (close < eq && !punct(close, "]", eq)) ++close;
        if (close >= eq) fail_at(tokens_[i].loc, "expected ']'");
        const Value v = evaluate(tokens_, i + 1, close, context(current_->next));
        if (v.v <= 0 || v.v > 0x100000)
          fail_at(tokens_[i + 1].loc, "array size must be 1..1048576");
        size = v.v;
        i = close + 1;
      }
      names.push_back({nm, size});
      if (i < eq) {
        if (!punct(i, ",", eq)) fail_at(tokens_[i].loc, "expected ',' or '=' in .VAR");
        ++i;
      }
    }
    if (names.empty()) fail_at(d.loc, "expected a variable name after .VAR");
    std::vector<std::pair<size_t, size_t>> inits;
    if (eq < e) {
      if (names.size() != 1) fail_at(tokens_[eq].loc, "an initialised .VAR defines one variable");
      size_t s = eq + 1;
      int depth = 0;
      for (size_t k = eq + 1; k <= e; ++k) {
        if (k < e && punct(k, "(", e)) ++depth;
        if (k < e && punct(k, ")", e)) --depth;
        if (k == e || (depth == 0 && punct(k, ",", e))) {
          if (k == s) fail_at(tokens_[k < e ? k : e - 1].loc, "expected an initial value");
          inits.push_back({s, k});
          s = k + 1;
        }
      }
      const std::int64_t size = names[0].second < 0 ? 1 : names[0].second;
      if (static_cast<std::int64_t>(inits.size()) > size)
        fail_at(tokens_[inits[static_cast<size_t>(size)].first].loc,
                "more initial values than the " + std::to_string(size) + " words of " +
                    names[0].first->text);
    }
    for (const auto& [nm, size] : names) {
      define_label(*nm);
      const auto words = static_cast<std::uint32_t>(size < 0 ? 1 : size);
      const std::uint32_t at = reserve(words, nm->loc);
      if (!final_) continue;
      for (std::uint32_t k = 0; k < words; ++k) {
        std::uint32_t value = 0;
        if (k < inits.size()) {
          const Value v = evaluate(tokens_, inits[k].first, inits[k].second, context(at + k));
          value = word32(v, tokens_[inits[k].first].loc);
        }
        put_data(at + k, value, nm->loc, k == 0);
      }
    }
  }

  AssemblyOutput finish() {
    AssemblyOutput out;
    for (const auto& [name, info] : symbols_) image_.symbols.push_back(info.sym);
    std::sort(image_.symbols.begin(), image_.symbols.end(), [](const Symbol& a, const Symbol& b) {
      if (a.space != b.space) return a.space < b.space;
      if (a.address != b.address) return a.address < b.address;
      return a.name < b.name;
    });
    image_.entry = image_.code.count(0x20004) ? 0x20004
                   : image_.code.empty()      ? 0
                                              : image_.code.begin()->first;
    out.image = image_;
    // Listing: address, opcode, file:line, the source line (after preprocessing).
    std::ostringstream lst;
    lst << "; bdda sharc-as listing: address  opcode  file:line  source\n";
    for (const auto& l : listing_) {
      lst << hex(l.address, 6) << "  " << (l.digits == 8 ? "    " : "") << hex(l.word, l.digits);
      if (l.loc.file) {
        auto it = line_text_.find({*l.loc.file, l.loc.line});
        std::string text = it == line_text_.end() ? std::string() : it->second;
        const size_t a = text.find_first_not_of(" \t");
        text = a == std::string::npos ? std::string() : text.substr(a);
        while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.pop_back();
        lst << "  " << *l.loc.file << ":" << l.loc.line << "  " << text;
      }
      lst << "\n";
    }
    out.listing = lst.str();
    std::ostringstream map;
    map << "; bdda sharc-as map\n; segments: name space kind begin end used-words\n";
    for (const auto& [key, s] : segments_) {
      map << "segment " << s.mem.name << " " << (s.mem.space == Space::PM ? "PM" : "DM") << " "
          << (s.mem.code ? "code" : "data") << " 0x" << hex(s.mem.begin, 6) << " 0x"
          << hex(s.mem.end, 6) << " " << (s.next - s.mem.begin) << "\n";
    }
    map << "; symbols: name space address scope segment\n";
    for (const auto& s : image_.symbols)
      map << "symbol " << s.name << " " << (s.space == Space::PM ? "PM" : "DM") << " 0x"
          << hex(s.address, 6) << " " << (s.global ? "global" : "local") << " " << s.segment
          << "\n";
    map << "entry 0x" << hex(image_.entry, 6) << "\n";
    out.map = map.str();
    return out;
  }

  struct ListingEntry {
    std::uint32_t address;
    std::uint64_t word;
    int digits;
    Loc loc;
  };

  MemoryMap memory_;
  std::vector<Token> tokens_;
  std::map<std::pair<std::string, int>, std::string> line_text_;
  std::map<std::string, SymbolInfo> symbols_;
  std::map<std::string, SegmentState> segments_;
  std::set<std::string> order_;
  SegmentState* current_ = nullptr;
  bool final_ = false;
  Image image_;
  std::vector<ListingEntry> listing_;
};

}  // namespace
}  // namespace detail

AssemblyOutput assemble(const std::string& source, const AssembleOptions& options,
                        const std::string& filename) {
  detail::PreprocessOptions po{options.include_dirs, options.defines};
  const auto lines = detail::preprocess(source, filename, po);
  detail::Assembler a(options);
  return a.run(lines);
}

AssemblyOutput assemble_file(const std::string& path, const AssembleOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open source file");
  std::stringstream ss;
  ss << in.rdbuf();
  return assemble(ss.str(), options, path);
}

std::uint64_t assemble_instruction(const std::string& statement, std::uint32_t address) {
  const auto lines = detail::preprocess(statement, "<instruction>", {});
  auto tokens = detail::tokenize(lines);
  size_t e = tokens.size();
  if (e > 0 && tokens[e - 1].kind == detail::Tok::Punct && tokens[e - 1].text == ";") --e;
  for (size_t i = 0; i < e; ++i)
    if (tokens[i].kind == detail::Tok::Punct && tokens[i].text == ";")
      detail::fail_at(tokens[i].loc, "expected one instruction");
  if (e == 0) throw InputError("<instruction>", 1, 1, "expected an instruction");
  detail::Context ctx;
  ctx.pc = address;
  return detail::assemble_statement(tokens, 0, e, ctx);
}

}  // namespace bdda::sharc
