#include "bdda/budget/capture.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "bdda/error.h"

namespace bdda::budget {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// "40 MHz", "1 kHz", "500 Hz", "1.5 GHz" (sr_samplerate_string) -> Hz; 0 when not a rate.
double parse_rate(const std::string& text) {
  std::istringstream in(text);
  double v = 0;
  std::string unit;
  if (!(in >> v >> unit) || v <= 0) return 0;
  if (unit == "Hz") return v;
  if (unit == "kHz") return v * 1e3;
  if (unit == "MHz") return v * 1e6;
  if (unit == "GHz") return v * 1e9;
  return 0;
}

// Seconds per unit of a time column label; 0: not a time label.
double time_unit(const std::string& label, double samplerate) {
  if (label == "samples") return samplerate > 0 ? 1 / samplerate : -1;
  if (label == "milliseconds") return 1e-3;
  if (label == "microseconds") return 1e-6;
  if (label == "nanoseconds") return 1e-9;
  if (label == "picoseconds") return 1e-12;
  if (label.rfind("Time", 0) == 0) {
    // libsigrok prints the time in the smallest unit 1000^-i s that resolves one sample.
    if (samplerate <= 0) return -1;
    double scale = 1;
    while (scale < samplerate) scale *= 1000;
    return 1 / scale;
  }
  return 0;
}

}  // namespace

Capture parse_sigrok_csv(const std::string& text, const std::string& path, double samplerate) {
  Capture c;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool labels = false, has_time = false;
  double unit = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == ';') {
      const auto at = line.find("Samplerate:");
      if (at != std::string::npos && samplerate <= 0) {
        c.samplerate = parse_rate(line.substr(at + 11));
        if (c.samplerate <= 0)
          throw InputError(path, number, 0, "cannot read the sample rate in '" + line + "'");
      }
      continue;
    }
    const auto cells = split(line);
    if (!labels) {
      labels = true;
      if (samplerate > 0) c.samplerate = samplerate;
      unit = time_unit(cells[0], c.samplerate);
      if (unit < 0)
        throw InputError(path, number, 1,
                         "the time column '" + cells[0] +
                             "' needs the sample rate (header '; Samplerate:' or --samplerate)");
      has_time = unit > 0;
      c.channels.assign(cells.begin() + (has_time ? 1 : 0), cells.end());
      if (c.channels.empty()) throw InputError(path, number, 0, "no channel columns");
      if (!has_time && c.samplerate <= 0)
        throw InputError(path, number, 0,
                         "no time column and no sample rate (header '; Samplerate:' or "
                         "--samplerate)");
      columns = cells.size();
      continue;
    }
    if (cells.size() != columns)
      throw InputError(
          path, number, 0,
          std::to_string(cells.size()) + " columns, the label line has " + std::to_string(columns));
    double t;
    if (has_time) {
      char* end = nullptr;
      t = std::strtod(cells[0].c_str(), &end);
      if (cells[0].empty() || *end || !std::isfinite(t) || t < 0)
        throw InputError(path, number, 1, "time '" + cells[0] + "' is not a number >= 0");
      t *= unit;
      if (!c.time.empty() && t < c.time.back())
        throw InputError(path, number, 1, "time goes backwards ('" + cells[0] + "')");
    } else {
      t = double(c.rows.size()) / c.samplerate;
    }
    std::vector<bool> row;
    for (std::size_t k = has_time ? 1 : 0; k < cells.size(); ++k) {
      if (cells[k] != "0" && cells[k] != "1")
        throw InputError(
            path, number, int(k + 1),
            "channel " + c.channels[k - (has_time ? 1 : 0)] + ": '" + cells[k] + "' is not 0 or 1");
      row.push_back(cells[k] == "1");
    }
    c.time.push_back(t);
    c.rows.push_back(row);
  }
  if (!labels) throw InputError(path, number, 0, "no label line and no samples");
  if (c.rows.empty()) throw InputError(path, number, 0, "no samples");
  return c;
}

Capture read_sigrok_csv(const std::string& path, double samplerate) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read the capture");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_sigrok_csv(s.str(), path, samplerate);
}

Pulses pulses(const Capture& c, std::size_t channel) {
  Pulses p;
  bool have_rise = false;
  double rise = 0, last_rise = -1;
  for (std::size_t k = 1; k < c.rows.size(); ++k) {
    const bool was = c.rows[k - 1][channel], is = c.rows[k][channel];
    if (!was && is) {
      if (last_rise >= 0) p.periods.push_back(c.time[k] - last_rise);
      rise = last_rise = c.time[k];
      have_rise = true;
    } else if (was && !is && have_rise) {
      p.widths.push_back(c.time[k] - rise);
      have_rise = false;
    }
  }
  return p;
}

}  // namespace bdda::budget
