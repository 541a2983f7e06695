// bdda sharc-as FILE.asm -o IMAGE [--listing FILE.lst] [--map FILE.map] [-I DIR] [-D NAME=VAL]
//                [--memory FILE]
#include <fstream>
#include <memory>
#include <sstream>

#include "bdda/error.h"
#include "bdda/sharc/assembler.h"
#include "command.h"

namespace {

struct AsArgs {
  std::string file, output, listing, map, memory;
  std::vector<std::string> include_dirs, defines;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw bdda::InputError(path, 0, 0, "cannot write file");
  out << text;
}

bdda::cli::Command reg("sharc-as", [](CLI::App& app) {
  auto* sub = app.add_subcommand("sharc-as",
                                 "Assemble ADSP-21062 (ADSP-21000 family) assembly into an image");
  auto a = std::make_shared<AsArgs>();
  sub->add_option("FILE", a->file, "assembly source (.asm)")->required();
  sub->add_option("-o,--output", a->output, "output image (docs/sharc-image-format.md)")
      ->required();
  sub->add_option("--listing", a->listing, "write a listing: address, opcode, source line");
  sub->add_option("--map", a->map, "write a symbol map");
  sub->add_option("-I", a->include_dirs, "#include search directory")->take_all();
  sub->add_option("-D", a->defines, "predefine a macro NAME[=VAL]")->take_all();
  sub->add_option("--memory", a->memory,
                  "memory description (.MEMORY lines) replacing the default 21062 map");
  sub->callback([a] {
    bdda::sharc::AssembleOptions options;
    options.include_dirs = a->include_dirs;
    for (const auto& d : a->defines) {
      const size_t eq = d.find('=');
      if (eq == 0) throw bdda::ValidationError("-D needs NAME[=VAL], got '" + d + "'");
      if (eq == std::string::npos)
        options.defines.emplace_back(d, "1");
      else
        options.defines.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    }
    if (!a->memory.empty()) {
      std::ifstream in(a->memory, std::ios::binary);
      if (!in) throw bdda::InputError(a->memory, 0, 0, "cannot open memory description");
      std::stringstream ss;
      ss << in.rdbuf();
      options.memory = bdda::sharc::parse_memory_description(ss.str(), a->memory);
    }
    const auto out = bdda::sharc::assemble_file(a->file, options);
    bdda::sharc::save_image(out.image, a->output);
    if (!a->listing.empty()) write_text(a->listing, out.listing);
    if (!a->map.empty()) write_text(a->map, out.map);
    bdda::cli::exit_code() = 0;
  });
});

}  // namespace
