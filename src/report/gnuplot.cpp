#include "bdda/report/gnuplot.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bdda/io/output_file.h"

namespace bdda::report {

namespace {
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

std::string file_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

bool png_complete(const std::string& path) {
  // A PNG starts with its 8-byte signature and ends with the IEND chunk: length 0, type "IEND",
  // CRC AE 42 60 82 (PNG specification, ISO/IEC 15948, 5.2 and 11.2.5). A file cut anywhere
  // lacks the end.
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string s = bytes.str();
  return s.size() >= kSignature.size() + kEnd.size() && s.compare(0, 8, kSignature) == 0 &&
         s.compare(s.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
}

bool render(const std::string& dir, const Plot& plot, std::string* why) {
  const std::string base = plot.png.substr(0, plot.png.rfind('.'));
  const std::string script = dir + "/" + base + ".gp";
  // The PNG goes through an OutputFile (bdda/io/output_file.h): gnuplot writes the temporary
  // beside it, which is renamed onto it only when complete. The script names the PNG itself, so
  // that `gnuplot X.gp` by hand still draws it; bdda passes the temporary as OUT.
  io::OutputFile png(dir + "/" + plot.png);
  {
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,650 noenhanced font 'sans,10'\n";
    gp << "if (!exists(\"OUT\")) OUT = " << quote(plot.png) << "\n";
    gp << "set output OUT\n";
    gp << "set title " << quote(plot.title) << "\n";
    gp << "set xlabel " << quote(plot.xlabel) << "\nset ylabel " << quote(plot.ylabel) << "\n";
    gp << "set grid\nset key outside right top\n";
    if (plot.equal_axes) gp << "set size ratio -1\n";
    gp << plot.extra << "\n";
    gp << "plot ";
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
      const auto& s = plot.series[i];
      gp << (i ? ", \\\n     " : "") << quote(s.data_file) << " using " << s.using_spec << " with "
         << s.style << " title " << quote(s.title);
    }
    gp << "\n";
    io::write_file(script, gp.str());  // checked: throws io::OutputError on a failed write
  }
  // The temporary is in dir, unless the PNG is not a regular file (then in $TMPDIR).
  const std::string out =
      png.temp_path().rfind(dir + "/", 0) == 0 ? file_name(png.temp_path()) : png.temp_path();
  const std::string cmd =
      fmt::format("cd {} && gnuplot -e {} {} > {}.log 2>&1", quote(dir),
                  quote("OUT = " + quote(out)), quote(base + ".gp"), quote(base));
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    if (why) *why = fmt::format("gnuplot failed on {} (see {}.log)", script, base);
    return false;  // the PNG's temporary goes with `png`
  }
  // gnuplot (cairo) does not report a failed write of the PNG: a cut file is found here.
  if (!png_complete(png.temp_path()))
    throw io::OutputError(png.path(),
                          "gnuplot wrote an incomplete PNG (no IEND chunk at its end; "
                          "the disk may be full)");
  png.commit_external();
  return true;
}

}  // namespace bdda::report
