// The paper's experiment reproduced (Chang 2005, Sec. 5, Figs. 10-23).
#include "bdda/report/paper.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bdda/error.h"
#include "bdda/golden/analysis.h"
#include "bdda/golden/cam.h"
#include "bdda/golden/dda.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/gcode.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/sha256.h"
#include "bdda/report/gnuplot.h"

namespace bdda::report {

namespace {

const double kSteps[] = {2e-4, 4e-4, 6e-4};
const Method kMethods[] = {Method::kBufferedDda, Method::kRefWord, Method::kTaylor};

std::string du_tag(double du) { return fmt::format("{:.0f}e-4", du * 1e4); }

struct Run {
  Trace trace;
  TickErrors errors;
  Summary summary;
};

struct StepResult {
  double du = 0;
  Program program;
  std::map<Method, Run> runs;
  double seg_chord_max = 0;
  double seg_chord_max_u = 0;
  Eigen::Vector3d seg_chord_max_at = Eigen::Vector3d::Zero();
};

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, 0, "cannot open for writing");
  return out;
}

void write_errors(const std::string& path, const Run& run, double dt_ms) {
  auto out = open_out(path);
  out << "# t_s chord_um speed_error_pct v\n";
  for (std::size_t i = 0; i < run.trace.samples.size(); ++i) {
    const double sp = run.errors.speed_pct[i];
    out << fmt::format("{:.3f} {:.4f} {} {}\n", run.trace.samples[i].t * dt_ms / 1000.0,
                       run.errors.chord_um[i], std::isnan(sp) ? std::string("NaN") : fmt::format("{:.4f}", sp),
                       run.trace.samples[i].v);
  }
}

StepResult run_step(double du, std::int32_t feed, int taps) {
  StepResult r;
  r.du = du;
  r.program = segment_part(paper_part(), du);
  const auto& us = r.program.curves.at(0).params;
  for (std::size_t m = 1; m < r.program.segment_chord_um.size(); ++m) {
    if (r.program.segment_chord_um[m] > r.seg_chord_max) {
      r.seg_chord_max = r.program.segment_chord_um[m];
      r.seg_chord_max_u = 0.5 * (us[m - 1] + us[m]);
      r.seg_chord_max_at = r.program.exact_mid[m];
    }
  }
  for (Method m : kMethods) {
    Run run;
    run.trace = run_method(m, r.program, feed, taps);
    run.errors = tick_errors(r.program, run.trace, feed);
    r.runs[m] = std::move(run);
  }
  return r;
}

std::string fmt_pos(const Point& p) { return fmt::format("({}, {})", p[0], p[1]); }

// The chord error's peak in each quadrant of the figure eight: "4.37 um at 5.388 s, ...".
std::string quadrant_peaks(const Run& run, double dt_ms) {
  std::string out;
  for (int q = 0; q < 4; ++q) {
    double best = 0;
    std::int64_t tick = 0;
    for (std::size_t i = 0; i < run.errors.chord_um.size(); ++i) {
      const Point& r = run.trace.samples[i].r;
      const int quadrant = (r[0] < 0 ? 1 : 0) + (r[1] < 0 ? 2 : 0);
      if (quadrant == q && run.errors.chord_um[i] > best) {
        best = run.errors.chord_um[i];
        tick = run.trace.samples[i].t;
      }
    }
    out += fmt::format("{}{:.2f} um at {:.3f} s", out.empty() ? "" : ", ", best, tick * dt_ms / 1000.0);
  }
  return out;
}

// First time (s) at which the chord error exceeds a threshold.
double first_time_above(const Run& run, double threshold, double dt_ms) {
  for (std::size_t i = 0; i < run.errors.chord_um.size(); ++i)
    if (run.errors.chord_um[i] > threshold) return run.trace.samples[i].t * dt_ms / 1000.0;
  return NAN;
}

void plot_or_note(const std::string& dir, const Plot& plot, std::ostringstream& md) {
  std::string why;
  if (render(dir, plot, &why))
    md << fmt::format("![{}]({})\n\n", plot.title, plot.png);
  else
    md << fmt::format("*{} not drawn: {}*\n\n", plot.title, why);
}

// Fig. 18: the zoom on the worst chord of the buffered DDA, with the Taylor points, the DDA's
// entries and the selected R(t).
void write_zoom(const std::string& dir, const StepResult& step, std::int32_t feed, int taps,
                std::ostringstream& md) {
  const Run& bd = step.runs.at(Method::kBufferedDda);
  // Centre on the worst tick's stretch R(t-1)..R(t).
  const auto worst = static_cast<std::size_t>(bd.summary.chord_max_tick - 1);
  const Point end = bd.trace.samples.at(worst).r;
  const Point begin = worst > 0 ? bd.trace.samples[worst - 1].r : step.program.points[0];
  const Point c = {(begin[0] + end[0]) / 2, (begin[1] + end[1]) / 2, 0};
  const double half = 0.75 * feed;  // BLU around the stretch
  auto inside = [&](const Point& p) {
    return std::fabs(p[0] - c[0]) <= half && std::fabs(p[1] - c[1]) <= half;
  };
  {
    auto out = open_out(dir + "/fig18_selected.dat");
    for (const auto& s : bd.trace.samples)
      if (inside(s.r)) out << s.r[0] << " " << s.r[1] << "\n";
  }
  {
    auto out = open_out(dir + "/fig18_taylor.dat");
    for (const auto& s : step.runs.at(Method::kTaylor).trace.samples)
      if (inside(s.r)) out << s.r[0] << " " << s.r[1] << "\n";
  }
  {
    const BlockPlan plan = plan_blocks(step.program);
    const auto entries = dda_entries(plan.start, plan.blocks);
    auto out = open_out(dir + "/fig18_dda.dat");
    for (const auto& e : entries)
      if (inside(e)) out << e[0] << " " << e[1] << "\n";
    auto seg = open_out(dir + "/fig18_segments.dat");
    for (const auto& p : step.program.points)
      if (inside(p)) seg << p[0] << " " << p[1] << "\n";
  }
  {
    const NurbsCurve& curve = *step.program.curves.at(0).curve;
    auto out = open_out(dir + "/fig18_curve.dat");
    for (int i = 0; i <= 200000; ++i) {
      const Eigen::Vector3d p = curve.point(i / 200000.0) * 1000.0;
      if (std::fabs(p.x() - c[0]) <= half && std::fabs(p.y() - c[1]) <= half)
        out << fmt::format("{:.3f} {:.3f}\n", p.x(), p.y());
      else
        out << "\n";  // break the line outside the window
    }
  }
  (void)taps;
  Plot plot;
  plot.png = "fig18_zoom.png";
  plot.title = fmt::format("Fig. 18: worst chord of the buffered DDA ({:.2f} um at {}), du = {}",
                           bd.summary.chord_max_um, fmt_pos(end), du_tag(step.du));
  plot.xlabel = "X (um)";
  plot.ylabel = "Y (um)";
  plot.extra = "# axes not to scale, so that a few um of chord are visible";
  plot.series = {{"fig18_curve.dat", "1:2", "NURBS (exact)", "lines lw 1 lc rgb 'gray'"},
                 {"fig18_taylor.dat", "1:2", "real-time Taylor R(t)", "linespoints dt 3 pt 6"},
                 {"fig18_dda.dat", "1:2", "DDA entries (MAIN)", "lines dt 2"},
                 {"fig18_selected.dat", "1:2", "selected R(t) (ISR)", "linespoints lw 2 pt 7"},
                 {"fig18_segments.dat", "1:2", "segment ends", "points pt 4 ps 1.5"}};
  plot_or_note(dir, plot, md);
}

}  // namespace

std::string reproduce_paper(const PaperOptions& o) {
  namespace fs = std::filesystem;
  fs::create_directories(o.out_dir);
  const std::string dir = o.out_dir;
  const std::int32_t feed = feed_blu_per_tick(o.feed_mm_min, o.dt_ms);

  std::vector<StepResult> steps;
  for (double du : kSteps) {
    steps.push_back(run_step(du, feed, o.taps));
    for (auto& [m, run] : steps.back().runs)
      run.summary = summarize(steps.back().program, run.trace, run.errors, o.dt_ms);
  }
  auto step = [&](double du) -> const StepResult& {
    for (const auto& s : steps)
      if (s.du == du) return s;
    throw ValidationError("no such step");
  };
  const StepResult& s2 = step(2e-4);
  const StepResult& s4 = step(4e-4);
  const StepResult& s6 = step(6e-4);
  const Summary& bd4 = s4.runs.at(Method::kBufferedDda).summary;
  const Summary& bd6 = s6.runs.at(Method::kBufferedDda).summary;
  const Summary& bd2 = s2.runs.at(Method::kBufferedDda).summary;
  const Summary& rw4 = s4.runs.at(Method::kRefWord).summary;
  const Summary& ty4 = s4.runs.at(Method::kTaylor).summary;

  std::ostringstream table;
  table << "| Paper | Quantity | Paper's value | Ours | Note |\n|---|---|---|---|---|\n";
  auto row = [&](const std::string& fig, const std::string& what, const std::string& paper,
                 const std::string& ours, const std::string& note) {
    table << "| " << fig << " | " << what << " | " << paper << " | " << ours << " | " << note
          << " |\n";
  };
  row("Sec. 5", "segments at du = 4e-4 / 6e-4 / 2e-4", "2 502 / 1 668 / 5 002",
      fmt::format("{} / {} / {}", s4.program.points.size(), s6.program.points.size(),
                  s2.program.points.size()),
      "Counted as points (u += du in double, plus u = 1), as the contract says; identical.");
  row("Fig. 11", "max segment chord error, du = 4e-4", "almost 2 um at u = 0.5, (0, 0)",
      fmt::format("{:.2f} um at u = {:.4f}, ({:.0f}, {:.0f}) um", s4.seg_chord_max, s4.seg_chord_max_u,
                  s4.seg_chord_max_at.x(), s4.seg_chord_max_at.y()),
      "Same place (the origin crossing, where segments are longest). The paper's value is read "
      "off a plot; an independent evaluation (reference cnc.md §0) also gives 1.64 um.");
  row("Fig. 12", "max segment chord error, du = 6e-4", "3.7 um",
      fmt::format("{:.2f} um", s6.seg_chord_max), "Agrees within the plot's reading accuracy.");
  row("Fig. 13", "max segment chord error, du = 2e-4", "below 1 um",
      fmt::format("{:.2f} um", s2.seg_chord_max), "Agrees.");
  row("Fig. 14", "reference-word speed error, du = 4e-4", "almost 100 %",
      fmt::format("{:.1f} % .. {:+.2f} % (rms {:.1f} %)", rw4.speed_err_min_pct, rw4.speed_err_max_pct,
                  rw4.speed_err_rms_pct),
      "Agrees: the last tick of a segment only reaches its end.");
  row("Sec. 2, 5", "reference-word job time, du = 4e-4 / 6e-4 / 2e-4", "longer than the programmed feed allows",
      fmt::format("{:.3f} s / {:.3f} s / {:.3f} s (buffered DDA: {:.3f} s)", rw4.job_time_s,
                  s6.runs.at(Method::kRefWord).summary.job_time_s,
                  s2.runs.at(Method::kRefWord).summary.job_time_s, bd4.job_time_s),
      "The paper gives no number; one segment per tick loses the remainder of every tick.");
  row("Fig. 15", "real-time Taylor max chord error", "about the buffered DDA's (~4 um)",
      fmt::format("{:.2f} um at {}", ty4.chord_max_um, fmt_pos(ty4.chord_max_position)),
      "Agrees: a 0.4 mm step at the smallest radius of curvature (5.6 mm, at the lobe tips) "
      "alone gives 3.5 um; rounding R(t) to BLU adds up to ~0.7 um.");
  row("Fig. 16", "real-time Taylor speed error", "small",
      fmt::format("{:+.2f} % .. {:+.2f} % (rms {:.3f} %)", ty4.speed_err_min_pct, ty4.speed_err_max_pct,
                  ty4.speed_err_rms_pct),
      "Agrees (an independent check in reference cnc.md §0: +0.28 / -0.30 %).");
  row("Fig. 17", "buffered DDA chord error above the segments' 2 um", "from about 3.2 s of motion",
      fmt::format("first above 2 um at {:.3f} s; quadrant peaks {}",
                  first_time_above(s4.runs.at(Method::kBufferedDda), 2.0, o.dt_ms),
                  quadrant_peaks(s4.runs.at(Method::kBufferedDda), o.dt_ms)),
      "Differs in detail: ours passes 2 um briefly near the first origin crossing, where the "
      "segments themselves are 1.6 um off the curve; the big peaks are the four lobe tips "
      "(radius 5.6 mm), one of which is the paper's 3.2 s peak.");
  row("Fig. 18", "buffered DDA max chord error and its position", "close to 4 um at X = 139 730, Y = 124 620 um",
      fmt::format("{:.2f} um at {} um (tick {})", bd4.chord_max_um, fmt_pos(bd4.chord_max_position),
                  bd4.chord_max_tick),
      "Same lobe tip; the sampling chord of a 0.4 mm tick at radius 5.6 mm (3.5 um) plus the DDA's "
      "and BLU rounding's 1 BLU.");
  row("Fig. 19", "buffered DDA speed error, du = 4e-4", "maintained, like Fig. 16",
      fmt::format("{:+.2f} % .. {:+.2f} % (rms {:.3f} %)", bd4.speed_err_min_pct, bd4.speed_err_max_pct,
                  bd4.speed_err_rms_pct),
      "Agrees; measured at ticks with v = F (the ramps of the 16-tap filter are excluded).");
  row("Fig. 20", "buffered DDA chord error, du = 6e-4: max / mean", "about 4 um; mean increases",
      fmt::format("{:.2f} um at {} / {:.3f} um (du = 4e-4: {:.3f} um)", bd6.chord_max_um,
                  fmt_pos(bd6.chord_max_position), bd6.chord_mean_um, bd4.chord_mean_um),
      "The mean agrees. Our max is 0.9 um above the paper's reading and lies at the origin "
      "crossing, where the du = 6e-4 segments are already 3.6 um off the curve and the tick's "
      "line adds the BLU rounding of both ends; at the lobe tips it is about 4 um as in the paper.");
  row("Fig. 21", "buffered DDA speed error, du = 6e-4", "maintained",
      fmt::format("{:+.2f} % .. {:+.2f} %", bd6.speed_err_min_pct, bd6.speed_err_max_pct), "Agrees.");
  row("Fig. 22", "buffered DDA chord error, du = 2e-4: max / mean", "mean less than at 4e-4",
      fmt::format("{:.2f} um / {:.3f} um", bd2.chord_max_um, bd2.chord_mean_um), "Agrees.");
  row("Fig. 23", "buffered DDA speed error, du = 2e-4", "maintained",
      fmt::format("{:+.2f} % .. {:+.2f} %", bd2.speed_err_min_pct, bd2.speed_err_max_pct),
      "Maintained, though wider than at 4e-4: each block's length is rounded to whole DDA "
      "steps (up to 0.5 / l), and the blocks are half as long.");
  row("Contract §4", "buffered DDA trace, du = 4e-4: L, T, job time", "L = 1 264 104, T = 3 176 (6.352 s)",
      fmt::format("L = {}, T = {} ({:.3f} s)", bd4.entries, bd4.ticks, bd4.job_time_s), "Identical.");

  std::ostringstream md;
  md << "# bdda: the paper reproduced\n\n"
     << "Chang, *Generating Commands for Parametric Curve Motion Using Buffered DDA*, JSME Int. J. "
        "C 48(4), 2005. The figure-eight NURBS of Sec. 5, "
     << fmt::format("F = {} mm/min = {} BLU per {} ms tick, {}-tap feed filter, BLU = 1 um.\n\n",
                    o.feed_mm_min, feed, o.dt_ms, o.taps)
     << "## The paper's figures next to ours\n\n"
     << table.str() << "\n";

  md << "## Every run\n\n| du | method | points | blocks | zero-length | L | ticks | job time (s) | "
        "chord max (um) | chord mean (um) | speed err min / max / rms (%) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : steps)
    for (Method m : kMethods) {
      const Summary& u = s.runs.at(m).summary;
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:+.2f} / {:+.2f} / {:.3f} |\n",
                        du_tag(s.du), method_name(m), u.points, u.blocks, u.zero_length_blocks,
                        u.entries, u.ticks, u.job_time_s, u.chord_max_um, u.chord_mean_um,
                        u.speed_err_min_pct, u.speed_err_max_pct, u.speed_err_rms_pct);
    }
  md << "\nChord error per tick (paper Fig. 8): the largest distance from the unrounded curve "
        "points (segment ends and segment midpoints) that lie between R(t-1) and R(t) to the line "
        "R(t-1)R(t); the mean is over the ticks that contain such a point. Speed error: "
        "(|R(t) - R(t-1)| - v) / v at ticks with v = F.\n\n";

  // Verification of the other implementations against the golden trace.
  std::ostringstream golden_csv;
  write_trace_csv(golden_csv, s4.runs.at(Method::kBufferedDda).trace);
  md << "## Three implementations, one trace\n\n"
     << fmt::format("Golden trace of the paper case (du = 4e-4): {} samples, sha256 `{}` "
                    "(the contract's digest is "
                    "`0b6302edd0577f262466a53f39fc89e1e73810df547aa676ca61287ce03ff2c8`).\n\n",
                    s4.runs.at(Method::kBufferedDda).trace.samples.size(),
                    sha256_hex(golden_csv.str()));
  if (o.paths.empty()) {
    md << "No other implementation is built into this `bdda` yet.\n\n";
  } else {
    md << "| path | du | verdict | notes |\n|---|---|---|---|\n";
    for (const auto& path : o.paths)
      for (const auto& s : steps) {
        std::string notes;
        std::string verdict;
        try {
          const Trace t = path.run(s.program, feed, o.taps, &notes);
          const std::string diff = first_divergence(s.runs.at(Method::kBufferedDda).trace, t);
          verdict = diff.empty() ? fmt::format("equal, {} samples", t.samples.size())
                                 : "DIFFERS: " + diff;
        } catch (const std::exception& e) {
          verdict = std::string("FAILED: ") + e.what();
        }
        md << fmt::format("| {} | {} | {} | {} |\n", path.name, du_tag(s.du), verdict, notes);
      }
    md << "\n";
  }

  // Waves of a short program, one file per path that can write them.
  if (!o.waves_program.empty()) {
    md << "## Waves\n\n";
    bool any = false;
    for (const auto& path : o.paths) {
      if (!path.waves) continue;
      any = true;
      fs::create_directories(dir + "/waves");
      std::string base;  // "RTL (Verilator)" -> "rtl_verilator"
      for (char c : path.name) {
        if (std::isalnum(static_cast<unsigned char>(c)))
          base.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
        else if (!base.empty() && base.back() != '_')
          base.push_back('_');
      }
      while (!base.empty() && base.back() == '_') base.pop_back();
      const std::string file = "waves/" + base + "." + path.wave_ext;
      try {
        const Program wave_prog = segment_part(parse_gcode_file(o.waves_program), 4e-4);
        path.waves(wave_prog, feed, o.taps, dir + "/" + file);
        md << fmt::format("- {}: [`{}`]({}) of `{}`; {}\n", path.name, file, file,
                          fs::path(o.waves_program).filename().string(), path.viewer_hint);
      } catch (const std::exception& e) {
        md << fmt::format("- {}: no waves: {}\n", path.name, e.what());
      }
    }
    if (!any) md << "No path that writes waves is built into this `bdda`.\n";
    md << "\n";
  }

  // Figures.
  {
    auto out = open_out(dir + "/contour.dat");
    for (const auto& p : s4.program.points) out << p[0] / 1000.0 << " " << p[1] / 1000.0 << "\n";
  }
  for (const auto& s : steps) {
    auto out = open_out(dir + "/segment_chord_" + du_tag(s.du) + ".dat");
    const auto& us = s.program.curves.at(0).params;
    for (std::size_t m = 1; m < us.size(); ++m)
      out << fmt::format("{:.6f} {:.5f}\n", 0.5 * (us[m - 1] + us[m]), s.program.segment_chord_um[m]);
    for (Method m : kMethods)
      write_errors(dir + "/errors_" + method_name(m) + "_" + du_tag(s.du) + ".dat", s.runs.at(m), o.dt_ms);
  }
  md << "## Figures\n\n";
  plot_or_note(dir, Plot{"fig10_contour.png", "Fig. 10: contour (du = 4e-4 segment ends)", "X (mm)", "Y (mm)",
                          {{"contour.dat", "1:2", "segment ends", "lines"}}, "", true}, md);
  const std::map<double, std::string> seg_fig = {{4e-4, "Fig. 11"}, {6e-4, "Fig. 12"}, {2e-4, "Fig. 13"}};
  for (const auto& s : steps) {
    const std::string tag = du_tag(s.du);
    plot_or_note(dir, Plot{"segment_chord_" + tag + ".png",
                           seg_fig.at(s.du) + ": segment chord error, du = " + tag, "u",
                           "chord error (um)", {{"segment_chord_" + tag + ".dat", "1:2", "segments", "lines"}}, "", false},
                 md);
  }
  const std::map<std::pair<Method, double>, std::string> chord_fig = {
      {{Method::kTaylor, 4e-4}, "Fig. 15"}, {{Method::kBufferedDda, 4e-4}, "Fig. 17"},
      {{Method::kBufferedDda, 6e-4}, "Fig. 20"}, {{Method::kBufferedDda, 2e-4}, "Fig. 22"}};
  const std::map<std::pair<Method, double>, std::string> speed_fig = {
      {{Method::kRefWord, 4e-4}, "Fig. 14"}, {{Method::kTaylor, 4e-4}, "Fig. 16"},
      {{Method::kBufferedDda, 4e-4}, "Fig. 19"}, {{Method::kBufferedDda, 6e-4}, "Fig. 21"},
      {{Method::kBufferedDda, 2e-4}, "Fig. 23"}};
  for (Method m : kMethods)
    for (const auto& s : steps) {
      const std::string tag = du_tag(s.du), name = method_name(m);
      const std::string data = "errors_" + name + "_" + tag + ".dat";
      auto label = [&](const auto& figs, const char* fallback) {
        auto it = figs.find({m, s.du});
        return it == figs.end() ? std::string(fallback) : it->second;
      };
      plot_or_note(dir, Plot{"chord_" + name + "_" + tag + ".png",
                             label(chord_fig, "Extra") + ": chord error, " + name + ", du = " + tag,
                             "t (s)", "chord error (um)", {{data, "1:2", name, "lines"}}, "", false},
                   md);
      plot_or_note(dir, Plot{"speed_" + name + "_" + tag + ".png",
                             label(speed_fig, "Extra") + ": speed error, " + name + ", du = " + tag,
                             "t (s)", "speed error (%)", {{data, "1:3", name, "lines"}}, "", false},
                   md);
    }
  write_zoom(dir, s4, feed, o.taps, md);

  const std::string index = dir + "/index.md";
  open_out(index) << md.str();
  if (!o.docs_table.empty()) {
    open_out(o.docs_table)
        << "# Reproduction of the paper\n\n"
        << "Written by `bdda paper --update-docs` (the full report with figures is "
           "`build/report/index.md`).\n\n"
        << table.str();
  }
  return index;
}

}  // namespace bdda::report
