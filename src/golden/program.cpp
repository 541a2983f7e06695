// A part (moves in mm) becomes a program (points in BLU plus the exact geometry): contract §1, §1b.
#include "bdda/golden/program.h"

#include <fmt/format.h>

#include "bdda/error.h"
#include "bdda/golden/cam.h"

namespace bdda {

namespace {

struct Builder {
  Program& prog;

  void add_point(const Eigen::Vector3d& exact_um, const Eigen::Vector3d& mid_um, double chord_um) {
    prog.points.push_back(
        {round_blu(exact_um.x()), round_blu(exact_um.y()), round_blu(exact_um.z())});
    prog.exact.push_back(exact_um);
    prog.exact_mid.push_back(mid_um);
    prog.segment_chord_um.push_back(chord_um);
  }
};

}  // namespace

Program segment_part(const Part& part, double du) {
  Program prog;
  prog.name = part.name;
  prog.feed_mm_min = part.feed_mm_min;
  // Count the curves first so CurveSpan::curve pointers into owned_curves stay valid.
  std::size_t ncurves = 0;
  for (const auto& move : part.moves) ncurves += std::holds_alternative<NurbsMove>(move) ? 1 : 0;
  prog.owned_curves.reserve(ncurves);

  Builder b{prog};
  const Eigen::Vector3d start_um = part.start_mm * 1000.0;
  b.add_point(start_um, start_um, 0.0);
  for (const auto& move : part.moves) {
    if (const auto* line = std::get_if<LineMove>(&move)) {
      const Eigen::Vector3d end_um = line->end_mm * 1000.0;
      b.add_point(end_um, 0.5 * (prog.exact.back() + end_um), 0.0);
      continue;
    }
    const auto& nurbs = std::get<NurbsMove>(move);
    prog.owned_curves.push_back(nurbs.curve);
    const NurbsCurve& curve = prog.owned_curves.back();
    CurveSpan span;
    span.first_point = prog.points.size() - 1;
    span.curve = &curve;
    span.params = cam_parameters(curve, du);
    Eigen::Vector3d prev = curve.point(span.params[0]) * 1000.0;
    for (std::size_t m = 1; m < span.params.size(); ++m) {
      const Eigen::Vector3d cur = curve.point(span.params[m]) * 1000.0;
      const Eigen::Vector3d mid = curve.point(0.5 * (span.params[m - 1] + span.params[m])) * 1000.0;
      b.add_point(cur, mid, distance_to_line(mid, prev, cur));
      prev = cur;
    }
    prog.curves.push_back(std::move(span));
  }
  return prog;
}

Part paper_part() {
  Part part;
  part.name = "paper";
  part.start_mm = Eigen::Vector3d::Zero();
  part.moves.emplace_back(NurbsMove{NurbsCurve::paper_case(), 0});
  return part;
}

}  // namespace bdda
