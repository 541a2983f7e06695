#include "bdda/regress/case.h"

#include <fstream>
#include <sstream>

#include "bdda/error.h"

namespace bdda::regress {

namespace {
constexpr const char* kFormat = "bdda-regress-case/1";

nlohmann::json point_json(const Point& p) {
  return nlohmann::json::array({p[0], p[1], p[2]});
}
Point json_point(const nlohmann::json& j) {
  return {j.at(0).get<std::int32_t>(), j.at(1).get<std::int32_t>(), j.at(2).get<std::int32_t>()};
}
}  // namespace

std::string Case::name() const {
  return "case-" + std::to_string(seed) + "-" + std::to_string(index);
}

nlohmann::json to_json(const Case& c) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["seed"] = c.seed;
  j["index"] = c.index;
  j["kind"] = c.kind;
  j["gcode"] = c.gcode;
  j["du"] = c.du;
  j["feed"] = c.feed;
  j["taps"] = c.taps;
  j["dt_ms"] = c.dt_ms;
  j["board"] = {{"dsp_clock_mhz", c.board.dsp_clock_mhz},
                {"quantum_cycles", c.board.quantum_cycles},
                {"wait_states", c.board.wait_states},
                {"dpram_access_ns", c.board.dpram_access_ns},
                {"isa_access_ns", c.board.isa_access_ns},
                {"use_interrupt", c.board.use_interrupt},
                {"poll_us", c.board.poll_us}};
  j["fpga_clock_mhz"] = c.fpga_clock_mhz;
  if (c.has_raw_blocks) {
    nlohmann::json blocks = nlohmann::json::array();
    for (const auto& b : c.raw.blocks) blocks.push_back(point_json(b));
    j["raw_blocks"] = {{"start", point_json(c.raw.start)}, {"blocks", blocks}};
  } else {
    j["raw_blocks"] = nullptr;
  }
  j["abort_after_us"] = c.abort_after_us;
  j["feed_override_after_us"] = c.feed_override_after_us;
  j["feed_override"] = c.feed_override;
  j["corrupt_after_blocks"] = c.corrupt_after_blocks;
  j["stop_draining_after"] = c.stop_draining_after;
  j["start_command"] = c.start_command;
  j["extra_command"] = c.extra_command;
  j["extra_command_after_samples"] = c.extra_command_after_samples;
  j["hold_blocks_after"] = c.hold_blocks_after;
  j["hold_blocks_until_samples"] = c.hold_blocks_until_samples;
  j["firmware_fault"] = c.firmware_fault;
  j["fault"] = c.fault;
  return j;
}

Case case_from_json(const nlohmann::json& j, const std::string& file) {
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw InputError(file, 0, 0,
                       std::string("not a case file (\"format\": \"") + kFormat + "\" expected)");
    Case c;
    c.seed = j.at("seed").get<std::uint64_t>();
    c.index = j.at("index").get<std::uint64_t>();
    c.kind = j.at("kind").get<std::string>();
    c.gcode = j.at("gcode").get<std::string>();
    c.du = j.at("du").get<double>();
    c.feed = j.at("feed").get<std::int32_t>();
    c.taps = j.at("taps").get<int>();
    c.dt_ms = j.at("dt_ms").get<double>();
    const auto& b = j.at("board");
    c.board.dsp_clock_mhz = b.at("dsp_clock_mhz").get<double>();
    c.board.quantum_cycles = b.at("quantum_cycles").get<std::uint64_t>();
    c.board.wait_states = b.at("wait_states").get<int>();
    c.board.dpram_access_ns = b.at("dpram_access_ns").get<double>();
    c.board.isa_access_ns = b.at("isa_access_ns").get<double>();
    c.board.use_interrupt = b.at("use_interrupt").get<bool>();
    c.board.poll_us = b.at("poll_us").get<double>();
    c.fpga_clock_mhz = j.at("fpga_clock_mhz").get<double>();
    const auto& raw = j.at("raw_blocks");
    c.has_raw_blocks = !raw.is_null();
    if (c.has_raw_blocks) {
      c.raw.start = json_point(raw.at("start"));
      for (const auto& p : raw.at("blocks")) c.raw.blocks.push_back(json_point(p));
    }
    c.abort_after_us = j.at("abort_after_us").get<double>();
    c.feed_override_after_us = j.at("feed_override_after_us").get<double>();
    c.feed_override = j.at("feed_override").get<std::int32_t>();
    c.corrupt_after_blocks = j.at("corrupt_after_blocks").get<std::int64_t>();
    c.stop_draining_after = j.at("stop_draining_after").get<std::int64_t>();
    // Absent in the case files of older bdda versions: their defaults (no such fault).
    c.start_command = j.value("start_command", 0);
    c.extra_command = j.value("extra_command", 0);
    c.extra_command_after_samples = j.value("extra_command_after_samples", std::int64_t{0});
    c.hold_blocks_after = j.value("hold_blocks_after", std::int64_t{-1});
    c.hold_blocks_until_samples = j.value("hold_blocks_until_samples", std::int64_t{0});
    c.firmware_fault = j.value("firmware_fault", "");
    c.fault = j.value("fault", "");
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, 0, std::string("bad case file: ") + e.what());
  }
}

void save_case(const std::string& path, const Case& c) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, 0, "cannot open the file for writing");
  out << to_json(c).dump(1) << "\n";
}

Case load_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the case file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, 0, std::string("not JSON: ") + e.what());
  }
  return case_from_json(j, path);
}

}  // namespace bdda::regress
