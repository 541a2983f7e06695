// bdda sharc-run PROG.asm|IMAGE [--max-cycles N] [--trace] [--irq CYCLE:PIN ...]
//                [--timing FILE] [--causes]
//
// Runs ADSP-21062 code on the standalone instruction-set simulator: assembles PROG.asm first
// (any other file is read as an image, docs/sharc-image-format.md), starts at the image's entry
// point, and runs until IDLE with nothing pending or the cycle limit. Prints the cycle count and
// a register dump. --trace prints the commit log: one line per executed instruction with its
// start cycle, PC, disassembly and the registers (and memory words) it wrote.
//
// Exit status: 0 stopped in IDLE with nothing pending; 3 (kCycleLimitExit) the cycle limit was
// reached first; 1 an error (bad input, or the core stopped on an instruction it refuses).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "adsp21062/core/core.h"
#include "bdda/error.h"
#include "bdda/sharc/assembler.h"
#include "bdda/sharc/disassembler.h"
#include "bdda/sharc/image.h"
#include "command.h"
#include "timing_option.h"

namespace {

namespace iss = bdda::sharc::iss;

constexpr int kCycleLimitExit = 3;

struct RunArgs {
  std::string file;
  std::string max_cycles_text;
  uint64_t max_cycles = 10000000;
  bool trace = false;
  bool causes = false;
  std::string timing;
  std::vector<std::string> irqs;
};

struct IrqEvent {
  uint64_t cycle;
  int pin;
};

bool has_suffix(std::string s, const std::string& suffix) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A decimal or 0x-hexadecimal count: digits only (no sign, no spaces), no wrap-around.
bool parse_count(const std::string& text, uint64_t& out) {
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  try {
    size_t used = 0;
    out = std::stoull(text, &used, 0);
    return used == text.size();
  } catch (const std::logic_error&) {
    return false;
  }
}

IrqEvent parse_irq(const std::string& text) {
  const size_t colon = text.find(':');
  auto bad = [&] {
    return bdda::ValidationError("--irq needs CYCLE:PIN with PIN 0, 1 or 2, got '" + text + "'");
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size()) throw bad();
  IrqEvent e{};
  uint64_t pin = 0;
  if (!parse_count(text.substr(0, colon), e.cycle) || !parse_count(text.substr(colon + 1), pin) ||
      pin > 2)
    throw bad();
  e.pin = int(pin);
  return e;
}

std::string reg_name(uint16_t code) {
  switch (code) {
    case iss::pseudo::MR0F:
      return "MR0F";
    case iss::pseudo::MR1F:
      return "MR1F";
    case iss::pseudo::MR2F:
      return "MR2F";
    case iss::pseudo::MR0B:
      return "MR0B";
    case iss::pseudo::MR1B:
      return "MR1B";
    case iss::pseudo::MR2B:
      return "MR2B";
    default:
      break;
  }
  const char* n = code < 0x100 ? bdda::sharc::ureg_name(uint8_t(code)) : nullptr;
  return n ? n : "?";
}

// The commit log printer.
class TracePrinter : public iss::CommitHook {
 public:
  void commit(const iss::Commit& c) override {
    if (c.interrupt >= 0) {
      std::printf("%10llu  %06X  <interrupt %d>", static_cast<unsigned long long>(c.cycle), c.pc,
                  c.interrupt);
    } else {
      std::printf("%10llu  %06X  %-44s", static_cast<unsigned long long>(c.cycle), c.pc,
                  bdda::sharc::disassemble(c.word).c_str());
    }
    for (const iss::RegWrite& w : c.regs) {
      // R registers print their 40 bits; everything else its value.
      if (w.code < 0x10)
        std::printf(" %s=%010llX", reg_name(w.code).c_str(),
                    static_cast<unsigned long long>(w.value));
      else
        std::printf(" %s=%08llX", reg_name(w.code).c_str(),
                    static_cast<unsigned long long>(w.value));
    }
    for (const iss::MemWrite& m : c.mem)
      std::printf(" %s[%08X]=%0*llX", m.pm48 ? "PM" : "DM", m.address, m.pm48 ? 12 : 8,
                  static_cast<unsigned long long>(m.value));
    std::printf("\n");
  }
};

void dump(iss::Core& core, const char* why) {
  const iss::State& s = core.state();
  std::printf("stopped: %s\n", why);
  std::printf("cycles: %llu\ninstructions: %llu\n", static_cast<unsigned long long>(core.cycle()),
              static_cast<unsigned long long>(core.instructions()));
  std::printf("PC=%06X  ASTAT=%08X  STKY=%08X  MODE1=%08X  MODE2=%08X\n", s.pc, s.astat, s.stky,
              s.mode1, s.mode2);
  std::printf("IRPTL=%08X  IMASK=%08X  IMASKP=%08X  USTAT1=%08X  USTAT2=%08X\n", s.irptl, s.imask,
              s.imaskp, s.ustat1, s.ustat2);
  std::printf("LCNTR=%08X  CURLCNTR=%08X  PCSTKP=%d  TPERIOD=%08X  TCOUNT=%08X\n", s.lcntr,
              s.curlcntr(), s.pcstkp, s.timer.tperiod, core.tcount());
  for (int k = 0; k < 16; ++k)
    std::printf("R%-2d=%010llX%s", k, static_cast<unsigned long long>(s.r[k]),
                k % 4 == 3 ? "\n" : "  ");
  const char* names = "IMLB";
  for (int g = 0; g < 4; ++g) {
    const auto& a = g == 0 ? s.dag.i : g == 1 ? s.dag.m : g == 2 ? s.dag.l : s.dag.b;
    for (int k = 0; k < 16; ++k)
      std::printf("%c%-2d=%08X%s", names[g], k, a[k], k % 8 == 7 ? "\n" : " ");
  }
  std::printf("MRF=%04X%08X%08X  MRB=%04X%08X%08X  PX=%012llX\n", s.mrf.mr2 & 0xFFFF, s.mrf.mr1,
              s.mrf.mr0, s.mrb.mr2 & 0xFFFF, s.mrb.mr1, s.mrb.mr0,
              static_cast<unsigned long long>(s.px));
}

void run(const RunArgs& a) {
  bdda::sharc::Image image;
  if (has_suffix(a.file, ".asm") || has_suffix(a.file, ".s") || has_suffix(a.file, ".dsp")) {
    image = bdda::sharc::assemble_file(a.file).image;
  } else {
    image = bdda::sharc::load_image(a.file);
  }
  if (image.code.empty())
    throw bdda::ValidationError(a.file + ": the image holds no code (nothing to run)");
  std::vector<IrqEvent> irqs;
  for (const auto& t : a.irqs) irqs.push_back(parse_irq(t));
  std::sort(irqs.begin(), irqs.end(),
            [](const IrqEvent& x, const IrqEvent& y) { return x.cycle < y.cycle; });

  iss::ExternalRam external;
  iss::Core core(external);
  core.set_timing(bdda::cli::timing_profile(a.timing).profile);
  core.load(image);
  core.state().pc = image.entry ? image.entry : 0x20004;
  TracePrinter printer;
  if (a.trace) core.set_commit_hook(&printer);

  size_t next_irq = 0;
  const char* why = "cycle limit";
  try {
    while (core.cycle() < a.max_cycles) {
      while (next_irq < irqs.size() && irqs[next_irq].cycle <= core.cycle())
        core.raise_irq(irqs[next_irq++].pin);
      const uint64_t stop =
          next_irq < irqs.size() ? std::min(irqs[next_irq].cycle, a.max_cycles) : a.max_cycles;
      core.run(stop - core.cycle());
      if (core.idle() && core.cycle() < stop) {  // nothing internal can wake it
        if (next_irq >= irqs.size()) {
          why = "idle, no interrupt pending";
          break;
        }
        core.idle_until(irqs[next_irq].cycle);
      }
    }
  } catch (const iss::Error& e) {
    dump(core, "error");
    throw;
  }
  dump(core, why);
  if (a.causes) std::printf("%s", bdda::cli::causes_text(core.cycles_by_cause()).c_str());
  if (std::string(why) == "cycle limit") {
    std::fprintf(stderr, "sharc-run: the cycle limit %llu was reached before IDLE (exit %d)\n",
                 static_cast<unsigned long long>(a.max_cycles), kCycleLimitExit);
    bdda::cli::exit_code() = kCycleLimitExit;
  }
}

bdda::cli::Command reg("sharc-run", [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sharc-run", "Run ADSP-21062 code on the cycle-accurate instruction-set simulator");
  auto a = std::make_shared<RunArgs>();
  sub->add_option("PROG", a->file, "assembly source (.asm) or image file")->required();
  sub->add_option("--max-cycles", a->max_cycles_text,
                  "stop after this many cycles, 1 or more (default 10000000); reaching the "
                  "limit before IDLE exits with status 3");
  sub->add_flag("--trace", a->trace, "print every executed instruction: cycle, PC, text, writes");
  sub->add_option("--irq", a->irqs, "assert IRQ pin PIN (0-2) at cycle CYCLE, as CYCLE:PIN")
      ->take_all();
  bdda::cli::add_timing_option(sub, a->timing);
  sub->add_flag("--causes", a->causes,
                "print the cycles by cause (docs/sharc-timing.md §1b): each timing rule's share");
  sub->footer(
      "Exit status: 0 = stopped in IDLE with nothing pending, 3 = cycle limit reached, "
      "1 = error.");
  sub->callback([a] {
    if (!a->max_cycles_text.empty() &&
        (!parse_count(a->max_cycles_text, a->max_cycles) || a->max_cycles == 0))
      throw bdda::ValidationError("--max-cycles needs a whole number of cycles, 1 or more, got '" +
                                  a->max_cycles_text + "'");
    bdda::cli::exit_code() = 0;
    run(*a);
  });
});

}  // namespace
