// bdda sharc-dis IMAGE        disassemble a whole image
// bdda sharc-dis --word HEX   disassemble one 48-bit word
#include <iostream>
#include <memory>

#include "bdda/error.h"
#include "bdda/sharc/disassembler.h"
#include "command.h"

namespace {

struct DisArgs {
  std::string image, word;
};

bdda::cli::Command reg("sharc-dis", [](CLI::App& app) {
  auto* sub = app.add_subcommand("sharc-dis", "Disassemble an ADSP-21062 image or one 48-bit word");
  auto a = std::make_shared<DisArgs>();
  sub->add_option("IMAGE", a->image, "image written by sharc-as");
  sub->add_option("--word", a->word, "one instruction word in hex (12 digits)");
  sub->callback([a] {
    if (a->image.empty() == a->word.empty())
      throw bdda::ValidationError("sharc-dis needs either IMAGE or --word HEX");
    if (!a->word.empty()) {
      std::string w = a->word;
      if (w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) w = w.substr(2);
      if (w.empty() || w.size() > 12 ||
          w.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
        throw bdda::ValidationError("--word needs up to 12 hex digits, got '" + a->word + "'");
      std::cout << bdda::sharc::disassemble(std::stoull(w, nullptr, 16)) << "\n";
    } else {
      std::cout << bdda::sharc::disassemble_image(bdda::sharc::load_image(a->image));
    }
    bdda::cli::exit_code() = 0;
  });
});

}  // namespace
