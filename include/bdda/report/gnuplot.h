// Plots through gnuplot: data files and a script are written next to the PNG, so every plot
// can be regenerated and edited by hand.
#pragma once

#include <string>
#include <vector>

namespace bdda::report {

struct Series {
  std::string data_file;   // relative to the plot directory
  std::string using_spec;  // gnuplot "using" clause, e.g. "1:2"
  std::string title;
  std::string style = "lines";
};

struct Plot {
  std::string png;  // file name in the plot directory
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  std::string extra;  // extra gnuplot commands (ranges, key position, ...)
  bool equal_axes = false;
};

// Writes PLOT.gp into dir and runs gnuplot on it. Returns false (with the reason in *why) when
// gnuplot is missing or fails; the report then says so instead of showing the picture. The PNG
// is written through bdda::io::OutputFile (a temporary beside it, renamed when complete): a
// script or PNG that cannot be written completely (full disk, cut file) throws io::OutputError,
// and the command exits non-zero.
bool render(const std::string& dir, const Plot& plot, std::string* why);

// The file is a whole PNG: the PNG signature first and the IEND chunk last.
bool png_complete(const std::string& path);

}  // namespace bdda::report
