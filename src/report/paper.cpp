// `bdda paper` (Chang 2005, Sec. 5, Figs. 10-23): compute the golden runs, verify the other
// paths against them, render the report. The steps live in paper_compute.cpp,
// paper_compare.cpp, paper_verify.cpp and paper_figures.cpp; this file joins them and lays out
// the report.
#include "bdda/report/paper.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "bdda/golden/sha256.h"
#include "bdda/report/document.h"
#include "bdda/report/paper_compare.h"
#include "bdda/report/paper_compute.h"
#include "bdda/report/paper_figures.h"
#include "bdda/report/paper_screens.h"
#include "bdda/report/paper_verify.h"

namespace bdda::report {

namespace {

// Everything `bdda paper` measured, before it is laid out.
struct Verified {
  PaperResults results;
  std::vector<ComparisonRow> rows;
  std::string golden_digest;
  std::vector<PathCheck> checks;
  std::vector<WaveFile> waves;
  Screenshots screens;
  std::vector<std::string> failures;
};

Verified compute_and_verify(const PaperOptions& o) {
  Verified v;
  v.results = compute_paper(o.feed_mm_min, o.dt_ms, o.taps);
  v.rows = compare_with_paper(measure(v.results));
  std::ostringstream csv;
  write_trace_csv(csv, v.results.step(4e-4).runs.at(Method::kBufferedDda).trace);
  v.golden_digest = sha256_hex(csv.str());
  // The contract's digest holds for its settings only (F = 400 BLU/tick, 16 taps, 2 ms).
  const bool contract_case = v.results.feed == 400 && o.taps == 16 && o.dt_ms == 2;
  if (contract_case && v.golden_digest != kContractDigest)
    v.failures.push_back(
        fmt::format("golden model: the paper case's trace has sha256 {}, the "
                    "contract (§4) says {}",
                    v.golden_digest, kContractDigest));
  for (const auto& r : v.rows)
    if (r.exact && !r.holds && contract_case)
      v.failures.push_back(fmt::format("golden model: {} {}: {}", r.figure, r.quantity, r.verdict));
  v.checks = verify_paths(v.results, o.paths);
  for (const auto& c : v.checks)
    if (c.status != PathCheck::Status::kEqual)
      v.failures.push_back(fmt::format("{}, du = {}: {}", c.path, du_tag(c.du), c.verdict()));
  v.waves = write_waves(o, v.results.feed);
  for (const auto& w : v.waves)
    if (!w.error.empty()) v.failures.push_back(fmt::format("{}: no waves: {}", w.path, w.error));
  v.screens = take_screenshots(o, v.waves);
  return v;
}

std::vector<std::string> comparison_header() {
  return {"Paper", "Quantity", "Paper's value", "Ours", "Tolerance", "Verdict", "Note"};
}
constexpr int kComparisonVerdict = 5;

std::vector<std::vector<std::string>> comparison_cells(const std::vector<ComparisonRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows)
    cells.push_back({r.figure, r.quantity, r.paper, r.ours, r.tolerance, r.verdict, r.note});
  return cells;
}

void add_outcome(Document& doc, const Verified& v) {
  doc.heading(2, "Outcome");
  if (v.failures.empty()) {
    doc.paragraph(fmt::format(
        "**PASSED**: the golden trace carries the contract's digest and {} other path{} equal "
        "it sample by sample at every du.",
        v.checks.size() / 3, v.checks.size() == 3 ? "" : "s"));
    return;
  }
  doc.paragraph(fmt::format("**FAILED**: {} problem{}:", v.failures.size(),
                            v.failures.size() == 1 ? "" : "s"));
  doc.list(v.failures);
}

void add_runs(Document& doc, const PaperResults& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : r.steps)
    for (Method m : kPaperMethods) {
      const Summary& u = s.runs.at(m).summary;
      rows.push_back({du_tag(s.du), method_name(m), std::to_string(u.points),
                      std::to_string(u.blocks), std::to_string(u.zero_length_blocks),
                      std::to_string(u.entries), std::to_string(u.ticks),
                      fmt::format("{:.3f}", u.job_time_s), fmt::format("{:.3f}", u.chord_max_um),
                      fmt::format("{:.3f}", u.chord_mean_um),
                      fmt::format("{:+.2f} / {:+.2f} / {:.3f}", u.speed_err_min_pct,
                                  u.speed_err_max_pct, u.speed_err_rms_pct)});
    }
  doc.heading(2, "Every run");
  doc.table({"du", "method", "points", "blocks", "zero-length", "L", "ticks", "job time (s)",
             "chord max (um)", "chord mean (um)", "speed err min / max / rms (%)"},
            rows);
  doc.paragraph(
      "Chord error per tick (paper Fig. 8): the largest distance from the unrounded curve points "
      "(segment ends and segment midpoints) that lie between R(t-1) and R(t) to the line "
      "R(t-1)R(t); the mean is over the ticks that contain such a point. Speed error: "
      "(|R(t) - R(t-1)| - v) / v at ticks with v = F.");
}

void add_paths(Document& doc, const Verified& v, bool have_paths) {
  doc.heading(2, "Three implementations, one trace");
  const bool digest_ok = v.golden_digest == kContractDigest;
  doc.paragraph(fmt::format(
      "Golden trace of the paper case (du = 4e-4): {} samples, sha256 `{}`; the contract's "
      "digest is `{}`: {}.",
      v.results.step(4e-4).runs.at(Method::kBufferedDda).trace.samples.size(), v.golden_digest,
      kContractDigest,
      digest_ok ? "Identical" : "DIFFERS (or other settings than the contract's)"));
  if (!have_paths) {
    doc.paragraph("No other implementation is built into this `bdda`.");
    return;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : v.checks) rows.push_back({c.path, du_tag(c.du), c.verdict(), c.notes});
  doc.table({"path", "du", "verdict", "notes"}, rows, 2);
}

// What a person sees opening each waves file with its save file (README.md, "Using the CLI"); when
// no picture could be taken the report says why, never silently leaves them out.
void add_screenshots(Document& doc, const Screenshots& s) {
  doc.heading(3, "The waves in GTKWave");
  if (!s.not_taken.empty()) {
    doc.paragraph(fmt::format("*GTKWave screenshots {}.*", s.not_taken));
    return;
  }
  if (s.shots.empty()) doc.paragraph("*No waves file has a GTKWave save file to show it with.*");
  for (const auto& shot : s.shots) {
    if (shot.png.empty())
      doc.paragraph(fmt::format("*GTKWave screenshot of {} MISSING: {}*", shot.path, shot.error));
    else
      doc.image(shot.png, fmt::format("{} in GTKWave with its save file (Xvfb)", shot.path));
  }
}

void add_waves(Document& doc, const PaperOptions& o, const Verified& v) {
  if (o.waves_program.empty()) return;
  doc.heading(2, "Waves");
  if (v.waves.empty()) {
    doc.paragraph("No path that writes waves is built into this `bdda`.");
    return;
  }
  const std::string program = std::filesystem::path(o.waves_program).filename().string();
  std::vector<std::string> items;
  for (const auto& w : v.waves)
    items.push_back(w.error.empty() ? fmt::format("{}: [`{}`]({}) of `{}`; {}", w.path, w.file,
                                                  w.file, program, w.hint)
                                    : fmt::format("{}: no waves: {}", w.path, w.error));
  doc.list(items);
  add_screenshots(doc, v.screens);
}

Document render(const PaperOptions& o, const Verified& v, const std::vector<Figure>& figures) {
  const PaperResults& r = v.results;
  Document doc("bdda: the paper reproduced");
  doc.paragraph(fmt::format(
      "Chang, *Generating Commands for Parametric Curve Motion Using Buffered DDA*, JSME Int. J. "
      "C 48(4), 2005. The figure-eight NURBS of Sec. 5, F = {} mm/min = {} BLU per {} ms tick, "
      "{}-tap feed filter, BLU = 1 um.",
      r.feed_mm_min, r.feed, r.dt_ms, r.taps));
  add_outcome(doc, v);
  doc.heading(2, "The paper's figures next to ours");
  doc.paragraph(
      "Each verdict is computed from our number and the paper's value with the row's "
      "tolerance: Identical (exact), Agrees (within the tolerance), Differs in detail (the "
      "row's weaker condition holds), DIFFERS.");
  doc.table(comparison_header(), comparison_cells(v.rows), kComparisonVerdict);
  add_runs(doc, r);
  add_paths(doc, v, !o.paths.empty());
  add_waves(doc, o, v);
  doc.heading(2, "Figures");
  for (const auto& f : figures) {
    if (f.error.empty())
      doc.image(f.png, f.title);
    else
      doc.paragraph(fmt::format("*{} not drawn: {}*", f.title, f.error));
  }
  return doc;
}

}  // namespace

std::string built_gtkw_save_dir() {
  return BDDA_GTKW_SAVE_DIR;
}
std::string built_gtkw_filter_dir() {
  return BDDA_GTKW_FILTER_DIR;
}
std::string built_gtkw_shot() {
  return BDDA_GTKW_SHOT;
}

PaperOutcome reproduce_paper(const PaperOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  const Verified v = compute_and_verify(o);
  const std::vector<Figure> figures = write_figures(o.out_dir, v.results);
  const Document doc = render(o, v, figures);
  PaperOutcome out;
  out.markdown = o.out_dir + "/index.md";
  out.html = o.out_dir + "/index.html";
  out.failures = v.failures;
  write_markdown(doc, out.markdown);
  write_html(doc, o.out_dir, out.html);
  if (!o.docs_table.empty()) {
    Document table("Reproduction of the paper");
    table.paragraph(
        "Written by `bdda paper --update-docs` (the full report with figures is "
        "`build/report/index.md`, and as one page `build/report/index.html`). Each verdict is "
        "computed from our number and the paper's value with the row's tolerance.");
    table.table(comparison_header(), comparison_cells(v.rows), kComparisonVerdict);
    write_markdown(table, o.docs_table);
  }
  return out;
}

}  // namespace bdda::report
