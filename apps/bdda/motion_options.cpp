#include "motion_options.h"

#include <fstream>

#include "bdda/error.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/gcode.h"

namespace bdda::cli {

void add_motion_options(CLI::App* sub, MotionOptions& o, bool with_trace) {
  auto* c =
      sub->add_option("--case", o.case_name, "built-in case")->check(CLI::IsMember({"paper"}));
  auto* f = sub->add_option("FILE", o.file, "G-code program (G00/G01, G06.2)");
  c->excludes(f);
  f->excludes(c);
  sub->add_option("--du", o.du, "CAM parameter step for NURBS")->capture_default_str();
  sub->add_option("--feed-mm-min", o.feed_mm_min,
                  "feed in mm/min (overrides the program's F; default 12000)");
  sub->add_option("--dt-ms", o.dt_ms, "sampling period (timer interrupt) in ms")
      ->capture_default_str();
  sub->add_option("--taps", o.taps, "feed filter taps N (a power of two)")->capture_default_str();
  if (with_trace) sub->add_option("--trace", o.trace, "trace CSV to write (t,x,y,z,v)")->required();
  sub->add_option("--summary", o.summary, "summary JSON to write");
}

Job load_job(const MotionOptions& o) {
  if (o.case_name.empty() && o.file.empty())
    throw ValidationError("give the program: --case paper or a G-code FILE");
  Part part = o.case_name == "paper" ? paper_part() : parse_gcode_file(o.file);
  Job job{segment_part(part, o.du)};
  job.feed_mm_min = o.feed_mm_min.value_or(part.feed_mm_min.value_or(kDefaultFeedMmMin));
  job.feed = feed_blu_per_tick(job.feed_mm_min, o.dt_ms);
  job.taps = o.taps;
  taps_log2(o.taps);  // validates
  job.dt_ms = o.dt_ms;
  return job;
}

nlohmann::json summary_to_json(const Summary& s) {
  nlohmann::json j;
  j["points"] = s.points;
  j["blocks"] = s.blocks;
  j["zero_length_blocks"] = s.zero_length_blocks;
  j["entries"] = s.entries;
  j["ticks"] = s.ticks;
  j["job_time_s"] = s.job_time_s;
  j["chord_max_um"] = s.chord_max_um;
  j["chord_mean_um"] = s.chord_mean_um;
  j["chord_max_tick"] = s.chord_max_tick;
  j["chord_max_position"] = {s.chord_max_position[0], s.chord_max_position[1],
                             s.chord_max_position[2]};
  j["segment_chord_max_um"] = s.segment_chord_max_um;
  j["speed_error_min_pct"] = s.speed_err_min_pct;
  j["speed_error_max_pct"] = s.speed_err_max_pct;
  j["speed_error_rms_pct"] = s.speed_err_rms_pct;
  j["underruns"] = s.underruns;
  return j;
}

void write_json(const std::string& path, const nlohmann::json& json) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, 0, "cannot open the file for writing");
  out << json.dump(2) << "\n";
}

}  // namespace bdda::cli
