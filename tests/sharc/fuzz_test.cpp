// Fuzz: random text fed to the assembler must give an image or a bdda::InputError — never a
// crash, a hang or another exception. Fixed seed, bounded iterations (fast).
#include <gtest/gtest.h>

#include <random>

#include "bdda/error.h"
#include "bdda/sharc/assembler.h"
#include "bdda/sharc/disassembler.h"

namespace sh = bdda::sharc;

namespace {

const char* kFragments[] = {
    "R0",         "R15",     "F3",      "I0",          "I8",       "M1",      "M9",     "L0",
    "B2",         "PX",      "MODE1",   "USTAT1",      "LCNTR",    "MRF",     "MRB",    "MR0F",
    "=",          "+",       "-",       "*",           "/",        "<<",      ">>",     "&",
    "|",          "~",       "(",       ")",           ",",        ";",       ":",      "[",
    "]",          "DM",      "PM",      "IF",          "EQ",       "NOT",     "LCE",    "ELSE",
    "JUMP",       "CALL",    "RTS",     "RTI",         "(DB)",     "(LA)",    "(CI)",   "(LR)",
    "DO",         "UNTIL",   "FOREVER", "BY",          "LSHIFT",   "FEXT",    "COMP",   "ABS",
    "PASS",       "(SSI)",   "(SSFR)",  "BIT",         "SET",      "TST",     "MODIFY", "BITREV",
    "PUSH",       "POP",     "STS",     "LOOP",        "FLUSH",    "CACHE",   "NOP",    "IDLE",
    "0",          "1",       "-3",      "31",          "0x20000",  "H#1F",    "1.5",    "label",
    "x",          "label:",  ".VAR",    ".SEGMENT/PM", "seg_pmco", ".ENDSEG", ".ALIGN", ".GLOBAL",
    ".MEMORY/PM", "#define", "#ifdef",  "#endif",      "#include", "\"f\"",   "/*",     "*/",
    "!",          "//",      "\n",      " ",           "PC",       "$",       "@",      "'",
};

}  // namespace

TEST(SharcFuzz, RandomTokenSoupNeverCrashes) {
  std::mt19937 rng(4242);
  int ok = 0, errors = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string src = (rng() % 2) ? ".SEGMENT/PM seg_pmco;\n" : "";
    const int n = 1 + static_cast<int>(rng() % 40);
    for (int k = 0; k < n; ++k) {
      src += kFragments[rng() % (sizeof kFragments / sizeof kFragments[0])];
      src += (rng() % 3) ? " " : "";
    }
    if (rng() % 2) src += ";\n.ENDSEG;\n";
    try {
      const auto out = sh::assemble(src, {}, "fuzz.asm");
      for (const auto& [a, w] : out.image.code) (void)sh::disassemble(w);
      ++ok;
    } catch (const bdda::InputError&) {
      ++errors;
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what() << " for:\n" << src;
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_EQ(ok + errors, 3000);
}

TEST(SharcFuzz, MutatedValidInstructionsNeverCrash) {
  const std::string base[] = {"R0 = R1 + R2, R3 = DM(I0, M1), R4 = PM(I8, M8);",
                              "IF EQ JUMP (M8, I8), ELSE R0 = R0 + 1;",
                              "LCNTR = 10, DO x UNTIL LCE;",
                              "R3 = FEXT R4 BY 8:4 (SE);",
                              "BIT SET MODE1 0x1000;",
                              "R0 = R1 * R5 (SSFR), R8 = R9 + R13, R2 = R9 - R13;",
                              "CALL (PC, 3) (DB);"};
  std::mt19937 rng(777);
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = base[rng() % 7];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !s.empty(); ++k) {
      const size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0:
          s.erase(at, 1);
          break;
        case 1:
          s.insert(at, 1, static_cast<char>(32 + rng() % 95));
          break;
        default:
          s[at] = static_cast<char>(32 + rng() % 95);
          break;
      }
    }
    try {
      (void)sh::assemble_instruction(s);
    } catch (const bdda::InputError&) {
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what() << " for: " << s;
    }
  }
}

TEST(SharcFuzz, RandomBytes) {
  std::mt19937 rng(99);
  for (int iter = 0; iter < 500; ++iter) {
    std::string s;
    const int n = static_cast<int>(rng() % 200);
    for (int k = 0; k < n; ++k) s += static_cast<char>(rng() % 256);
    try {
      (void)sh::assemble(s, {}, "bytes.asm");
    } catch (const bdda::InputError&) {
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what();
    }
  }
}
