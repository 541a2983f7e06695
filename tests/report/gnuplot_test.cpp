// Plots through gnuplot and bdda::io::OutputFile: the PNG appears whole or not at all, the script
// beside it still draws it by hand, and a cut PNG is recognised (PNG signature and IEND chunk,
// ISO/IEC 15948).
#include "bdda/report/gnuplot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace bdda::report {
namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("bdda_gnuplot_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Plot line(const std::string& png) {
  return Plot{png, "t", "x", "y", {{"d.dat", "1:2", "d", "lines"}}, "", false};
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Gnuplot, PngIsWholeAndNoTemporaryIsLeft) {
  const fs::path d = fresh_dir("whole");
  std::ofstream(d / "d.dat") << "0 0\n1 1\n";
  std::string why;
  ASSERT_TRUE(render(d.string(), line("p.png"), &why)) << why;
  EXPECT_TRUE(png_complete((d / "p.png").string()));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left behind: " << e.path();
  // The script names the PNG itself: run by hand, it draws p.png again.
  EXPECT_NE(read(d / "p.gp").find("OUT = \"p.png\""), std::string::npos);
  fs::remove(d / "p.png");
  ASSERT_EQ(std::system(("cd " + d.string() + " && gnuplot p.gp 2>/dev/null").c_str()), 0);
  EXPECT_TRUE(png_complete((d / "p.png").string()));
  fs::remove_all(d);
}

TEST(Gnuplot, CutPngIsIncomplete) {
  const fs::path d = fresh_dir("cut");
  std::ofstream(d / "d.dat") << "0 0\n1 1\n";
  std::string why;
  ASSERT_TRUE(render(d.string(), line("p.png"), &why)) << why;
  const std::string whole = read(d / "p.png");
  std::ofstream(d / "cut.png", std::ios::binary) << whole.substr(0, whole.size() - 1);
  EXPECT_FALSE(png_complete((d / "cut.png").string()));
  std::ofstream(d / "head.png", std::ios::binary) << whole.substr(1);
  EXPECT_FALSE(png_complete((d / "head.png").string()));
  std::ofstream(d / "empty.png", std::ios::binary);
  EXPECT_FALSE(png_complete((d / "empty.png").string()));
  EXPECT_FALSE(png_complete((d / "missing.png").string()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace bdda::report
