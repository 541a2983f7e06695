// `bdda paper`'s GTKWave screenshots (paper_screens.h): scripts/gtkwave-shot under xvfb-run.
#include "bdda/report/paper_screens.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bdda::report {

namespace {

namespace fs = std::filesystem;

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / tool;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) &&
        (fs::status(candidate, ec).permissions() & fs::perms::owner_exec) != fs::perms::none)
      return true;
  }
  return false;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string last_line(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::string missing_screenshot_tool() {
  for (const char* tool : {"xvfb-run", "gtkwave", "import", "identify"})
    if (!on_path(tool)) return tool;
  return "";
}

Screenshots take_screenshots(const PaperOptions& o, const std::vector<WaveFile>& waves) {
  Screenshots s;
  if (!o.screenshots) {
    s.not_taken = "not taken (`bdda paper --no-screenshots`)";
    return s;
  }
  if (const std::string tool = missing_screenshot_tool(); !tool.empty()) {
    s.not_taken = fmt::format(
        "not taken: `{}` is not installed (Debian packages xvfb, gtkwave, imagemagick; "
        "scripts/setup installs them)",
        tool);
    return s;
  }
  const std::string out = fs::absolute(o.out_dir).lexically_normal().string();
  fs::create_directories(out + "/screens");
  for (const auto& w : waves) {
    if (w.file.empty() || w.save.empty()) continue;
    Screenshot shot;
    shot.path = w.path;
    const std::string stem = fs::path(w.file).stem().string();
    const std::string png = "screens/" + stem + ".png";
    const std::string log = out + "/screens/" + stem + ".log";
    // The save files copied next to the waves name their filters by absolute path, so the
    // working folder is free: a scratch folder per shot keeps GTKWave's own files apart.
    const std::string cmd =
        fmt::format("xvfb-run -a -s '-screen 0 1600x1000x24' {} {} {} {} {} > {} 2>&1",
                    shell_quote(o.gtkw_shot), shell_quote(out + "/" + w.file),
                    shell_quote(out + "/waves/" + w.save), shell_quote(out + "/screens/" + stem),
                    shell_quote(out + "/" + png), shell_quote(log));
    if (std::system(cmd.c_str()) == 0 && fs::exists(out + "/" + png))
      shot.png = png;
    else
      shot.error = fmt::format("GTKWave screenshot failed ({}: {})", "screens/" + stem + ".log",
                               last_line(log));
    s.shots.push_back(std::move(shot));
  }
  return s;
}

}  // namespace bdda::report
