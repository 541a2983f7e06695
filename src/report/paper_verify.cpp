// Step 2 of `bdda paper`: the other implementations against the golden trace, and their waves.
#include "bdda/report/paper_verify.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "bdda/error.h"
#include "bdda/golden/cam.h"
#include "bdda/golden/gcode.h"
#include "bdda/report/gtkw.h"

namespace bdda::report {

const char* const kContractDigest =
    "0b6302edd0577f262466a53f39fc89e1e73810df547aa676ca61287ce03ff2c8";

std::string PathCheck::verdict() const {
  switch (status) {
    case Status::kEqual:
      return fmt::format("equal, {} samples", samples);
    case Status::kDiffers:
      return "DIFFERS: " + detail;
    case Status::kFailed:
      break;
  }
  return "FAILED: " + detail;
}

std::vector<PathCheck> verify_paths(const PaperResults& results,
                                    const std::vector<VerificationPath>& paths) {
  std::vector<PathCheck> checks;
  for (const auto& path : paths)
    for (const auto& s : results.steps) {
      PathCheck c;
      c.path = path.name;
      c.du = s.du;
      try {
        const Trace t = path.run(s.program, results.feed, results.taps, &c.notes);
        c.samples = t.samples.size();
        c.detail = first_divergence(s.runs.at(Method::kBufferedDda).trace, t);
        c.status = c.detail.empty() ? PathCheck::Status::kEqual : PathCheck::Status::kDiffers;
      } catch (const std::exception& e) {
        c.status = PathCheck::Status::kFailed;
        c.detail = e.what();
      }
      checks.push_back(std::move(c));
    }
  return checks;
}

std::string file_stem(const std::string& path_name) {
  std::string stem;
  for (char c : path_name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      stem.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    else if (!stem.empty() && stem.back() != '_')
      stem.push_back('_');
  }
  while (!stem.empty() && stem.back() == '_') stem.pop_back();
  return stem;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The save file a path's hint names ("... waves/board.gtkw"), copied next to the waves with its
// filters; returns its name, or "" when the hint names none.
std::string copy_save_file(const PaperOptions& o, const std::string& hint) {
  namespace fs = std::filesystem;
  std::smatch m;
  if (o.gtkw_save_dir.empty() || !std::regex_search(hint, m, std::regex(R"(waves/(\w+\.gtkw))")))
    return "";
  const std::string name = m[1];
  const std::string waves_dir = fs::absolute(o.out_dir + "/waves").lexically_normal().string();
  std::ofstream(waves_dir + "/" + name)
      << relocate_filters(read_text(o.gtkw_save_dir + "/" + name), waves_dir);
  if (!o.gtkw_filter_dir.empty() && fs::is_directory(o.gtkw_filter_dir))
    for (const auto& e : fs::directory_iterator(o.gtkw_filter_dir))
      if (e.path().extension() == ".gtkwf")
        fs::copy_file(e.path(), waves_dir + "/" + e.path().filename().string(),
                      fs::copy_options::overwrite_existing);
  return name;
}

}  // namespace

std::vector<WaveFile> write_waves(const PaperOptions& o, std::int32_t feed) {
  std::vector<WaveFile> files;
  if (o.waves_program.empty()) return files;
  for (const auto& path : o.paths) {
    if (!path.waves) continue;
    std::filesystem::create_directories(o.out_dir + "/waves");
    WaveFile w;
    w.path = path.name;
    w.hint = path.viewer_hint;
    const std::string file = "waves/" + file_stem(path.name) + "." + path.wave_ext;
    try {
      const Program program = segment_part(parse_gcode_file(o.waves_program), 4e-4);
      path.waves(program, feed, o.taps, o.out_dir + "/" + file);
      w.file = file;
      const std::string save = copy_save_file(o, path.viewer_hint);
      w.save = save;
      if (!save.empty())
        w.hint = fmt::format("open with `gtkwave {} waves/{}` in the report folder", file, save);
    } catch (const std::exception& e) {
      w.error = e.what();
    }
    files.push_back(std::move(w));
  }
  return files;
}

}  // namespace bdda::report
