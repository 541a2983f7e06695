#include "bdda/report/gnuplot.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>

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
}  // namespace

bool render(const std::string& dir, const Plot& plot, std::string* why) {
  const std::string base = plot.png.substr(0, plot.png.rfind('.'));
  const std::string script = dir + "/" + base + ".gp";
  {
    std::ofstream gp(script);
    if (!gp) {
      if (why) *why = "cannot write " + script;
      return false;
    }
    gp << "set terminal pngcairo size 1000,650 noenhanced font 'sans,10'\n";
    gp << "set output " << quote(plot.png) << "\n";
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
  }
  const std::string cmd = fmt::format("cd {} && gnuplot {} > {}.log 2>&1", quote(dir),
                                      quote(base + ".gp"), quote(base));
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    if (why) *why = fmt::format("gnuplot failed on {} (see {}.log)", script, base);
    return false;
  }
  return true;
}

}  // namespace bdda::report
