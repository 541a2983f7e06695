// bdda cam: the CAM step on its own: a program's curves cut at du, written as G01 blocks.
#include <fmt/format.h>

#include <fstream>
#include <memory>

#include "bdda/error.h"
#include "bdda/golden/gcode.h"
#include "bdda/golden/program.h"
#include "command.h"

namespace {

struct CamArgs {
  std::string case_name, file, out;
  double du = 4e-4;
  double feed = 12000;
};

std::string mm(std::int32_t blu) {
  const char* sign = blu < 0 ? "-" : "";
  const std::int64_t a = blu < 0 ? -static_cast<std::int64_t>(blu) : blu;
  return fmt::format("{}{}.{:03d}", sign, a / 1000, a % 1000);
}

bdda::cli::Command reg("cam", [](CLI::App& app) {
  auto args = std::make_shared<CamArgs>();
  auto* sub = app.add_subcommand("cam", "Segment a program's curves at du and write G01 G-code");
  auto* c =
      sub->add_option("--case", args->case_name, "built-in case")->check(CLI::IsMember({"paper"}));
  sub->add_option("FILE", args->file, "G-code program")->excludes(c);
  sub->add_option("--du", args->du, "parameter step")->capture_default_str();
  sub->add_option("--feed-mm-min", args->feed, "F word to write when the program has none")
      ->capture_default_str();
  sub->add_option("-o,--output", args->out, "G-code file to write")->required();
  sub->callback([args] {
    if (args->case_name.empty() && args->file.empty())
      throw bdda::ValidationError("give the program: --case paper or a G-code FILE");
    const bdda::Part part =
        args->case_name == "paper" ? bdda::paper_part() : bdda::parse_gcode_file(args->file);
    const bdda::Program prog = bdda::segment_part(part, args->du);
    std::ofstream out(args->out);
    if (!out) throw bdda::InputError(args->out, 0, 0, "cannot open for writing");
    out << fmt::format("( {} cut at du = {} by bdda cam: {} points )\n", part.name, args->du,
                       prog.points.size());
    out << "G21 G90 G17\n";
    const auto& p0 = prog.points[0];
    out << fmt::format("G00 X{} Y{} Z{}\n", mm(p0[0]), mm(p0[1]), mm(p0[2]));
    for (std::size_t i = 1; i < prog.points.size(); ++i) {
      const auto& p = prog.points[i];
      out << (i == 1 ? "G01 " : "") << fmt::format("X{} Y{} Z{}", mm(p[0]), mm(p[1]), mm(p[2]));
      if (i == 1) out << fmt::format(" F{}", part.feed_mm_min.value_or(args->feed));
      out << "\n";
    }
    out << "M30\n";
  });
});

}  // namespace
