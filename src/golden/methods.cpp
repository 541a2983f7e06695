// The three interpolators of the paper, as trace generators.
#include "bdda/golden/methods.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bdda/error.h"
#include "bdda/golden/blocks.h"
#include "bdda/golden/cam.h"
#include "bdda/golden/dda.h"
#include "bdda/golden/feed_filter.h"

namespace bdda {

Method parse_method(const std::string& name) {
  if (name == "bdda") return Method::kBufferedDda;
  if (name == "refword") return Method::kRefWord;
  if (name == "taylor") return Method::kTaylor;
  throw ValidationError(fmt::format("unknown method '{}'; expected bdda, refword or taylor", name));
}

std::string method_name(Method m) {
  switch (m) {
    case Method::kBufferedDda:
      return "bdda";
    case Method::kRefWord:
      return "refword";
    case Method::kTaylor:
      return "taylor";
  }
  return "?";
}

BlockPlan plan_blocks(const Program& program) {
  if (program.points.empty()) throw ValidationError("the program has no start point");
  BlockPlan plan;
  plan.start = program.points[0];
  plan.segment_end.push_back(0);
  Point a = plan.start;
  for (std::size_t m = 1; m < program.points.size(); ++m) {
    for (const Point& end : split_move(program.points[m - 1], program.points[m])) {
      const BlockGeometry g = block_geometry(a, end);
      plan.blocks.push_back(end);
      plan.lengths.push_back(g.length);
      plan.total += g.length;
      if (g.length == 0) ++plan.zero_length_blocks;
      a = end;
    }
    plan.segment_end.push_back(plan.total);
  }
  return plan;
}

namespace {

// `ticks`: an upper estimate of the trace's length, known before it is made.
void check_trace_length(double ticks, std::int32_t feed) {
  if (ticks > static_cast<double>(kMaxTraceTicks))
    throw ValidationError(fmt::format(
        "at F = {} BLU/tick the program takes about {:.0f} ticks, about {:.3g} GB of trace; bdda "
        "takes at most {} ticks (raise the feed or shorten the program)",
        feed, ticks, ticks * (sizeof(Sample) + sizeof(double)) / 1e9, kMaxTraceTicks));
}

// Maps a non-decreasing buffer index to the program position m-1+f (for the chord analysis).
class EntryPosition {
 public:
  explicit EntryPosition(const std::vector<std::int64_t>& segment_end) : end_(segment_end) {}
  double at(std::int64_t r) {
    if (r <= 0) return 0.0;
    while (m_ + 1 < end_.size() && end_[m_] < r) ++m_;  // smallest m with N_m >= r
    const std::int64_t lo = end_[m_ - 1], hi = end_[m_];
    return static_cast<double>(m_ - 1) + static_cast<double>(r - lo) / static_cast<double>(hi - lo);
  }

 private:
  const std::vector<std::int64_t>& end_;
  std::size_t m_ = 1;
};

}  // namespace

Trace run_buffered_dda(const Program& program, std::int32_t feed, int taps) {
  const BlockPlan plan = plan_blocks(program);
  Trace trace;
  if (plan.total == 0) return trace;
  FeedFilter filter(feed, taps);
  check_trace_length(static_cast<double>(plan.total) / feed + 2.0 * taps + 2, feed);
  Dda dda(plan.start);
  std::size_t next_block = 0;
  std::int64_t at = 0;  // entry index of dda.position()
  EntryPosition position(plan.segment_end);
  trace.samples.reserve(static_cast<std::size_t>(plan.total / feed + 2 * taps + 2));
  for (std::int64_t t = 1; !filter.finished(plan.total); ++t) {
    // MAIN is infinitely fast here: every entry is written and E is known from the start.
    const FeedFilter::Tick tick = filter.tick(plan.total, true, plan.total);
    while (at < tick.r) {
      if (dda.remaining() == 0) {
        dda.load(plan.blocks[next_block++]);
        continue;
      }
      const auto k =
          static_cast<std::uint32_t>(std::min<std::int64_t>(dda.remaining(), tick.r - at));
      dda.skip(k);
      at += k;
    }
    trace.samples.push_back({t, dda.position(), tick.v});
    trace.position.push_back(position.at(tick.r));
  }
  return trace;
}

Trace golden_of_blocks(const Point& start, const std::vector<Point>& blocks, std::int32_t feed,
                       int taps) {
  Program program;
  program.points.push_back(start);
  program.points.insert(program.points.end(), blocks.begin(), blocks.end());
  return run_buffered_dda(program, feed, taps);
}

Trace run_refword(const Program& program, std::int32_t feed) {
  double ticks = 0;
  for (std::size_t m = 1; m < program.points.size(); ++m) {
    double l2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double d = static_cast<double>(program.points[m][i]) - program.points[m - 1][i];
      l2 += d * d;
    }
    ticks += std::ceil(std::sqrt(l2) / feed);
  }
  check_trace_length(ticks, feed);
  Trace trace;
  std::int64_t t = 0;
  for (std::size_t m = 1; m < program.points.size(); ++m) {
    const Point& p = program.points[m - 1];
    const Point& q = program.points[m];
    std::array<double, 3> d{};
    for (int i = 0; i < 3; ++i) d[i] = static_cast<double>(q[i]) - p[i];
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (l == 0.0) continue;  // no motion: the segment takes no tick
    // Eqs. 6-8: a(t) = a(t-1) + f_r l_axis / l, and the last tick of a segment stops at its end.
    for (double s = feed;; s += feed) {
      const double done = std::min(s, l);
      Point r = q;
      if (done < l)
        for (int i = 0; i < 3; ++i)
          r[i] = p[i] + static_cast<std::int32_t>(std::round(d[i] * done / l));
      trace.samples.push_back({++t, r, feed});
      trace.position.push_back(static_cast<double>(m - 1) + done / l);
      if (done >= l) break;
    }
  }
  return trace;
}

namespace {

// Program position of parameter u on a curve span (the du grid of its points).
double curve_position(const CurveSpan& span, double u, std::size_t& m) {
  const auto& us = span.params;
  while (m + 1 < us.size() && us[m] < u) ++m;  // smallest m with u_m >= u
  if (m == 0) return static_cast<double>(span.first_point);
  const double f = (u - us[m - 1]) / (us[m] - us[m - 1]);
  return static_cast<double>(span.first_point + m - 1) + std::clamp(f, 0.0, 1.0);
}

}  // namespace

Trace run_taylor(const Program& program, std::int32_t feed) {
  if (program.curves.size() != 1 || program.curves[0].first_point != 0 ||
      program.curves[0].params.size() != program.points.size())
    throw ValidationError(
        "--method taylor needs a program that is exactly one NURBS curve (the paper case or one "
        "G06.2 block group)");
  const CurveSpan& span = program.curves[0];
  const NurbsCurve& curve = *span.curve;
  // The curve is about as long as its polygon of du points (a little longer).
  double length = 0;
  for (std::size_t m = 1; m < program.exact.size(); ++m)
    length += (program.exact[m] - program.exact[m - 1]).norm();
  check_trace_length(1.01 * length / feed + 2, feed);
  Trace trace;
  const double f = feed;
  double u = curve.u_min();
  std::size_t grid = 0;
  Eigen::Vector3d prev_exact = curve.point(u) * 1000.0;
  for (std::int64_t t = 1;; ++t) {
    // Eq. 23 with derivatives in BLU per unit u, evaluated at u(t-1).
    const auto c = curve.derivatives(u, 2);
    const Eigen::Vector3d d1 = c[1] * 1000.0, d2 = c[2] * 1000.0;
    const double n2 = d1.squaredNorm();
    const double du = f / std::sqrt(n2) - f * f * d1.dot(d2) / (2.0 * n2 * n2);
    u += du;
    std::int32_t v = feed;
    if (u >= curve.u_max()) {
      u = curve.u_max();
      // The final tick only reaches the end: its commanded speed is the rest of the way.
      const Eigen::Vector3d end = curve.point(u) * 1000.0;
      v = static_cast<std::int32_t>(std::round((end - prev_exact).norm()));
    }
    const Eigen::Vector3d exact = curve.point(u) * 1000.0;
    trace.samples.push_back(
        {t, {round_blu(exact.x()), round_blu(exact.y()), round_blu(exact.z())}, v});
    trace.position.push_back(curve_position(span, u, grid));
    prev_exact = exact;
    if (u >= curve.u_max()) break;
  }
  return trace;
}

Trace run_method(Method method, const Program& program, std::int32_t feed, int taps) {
  switch (method) {
    case Method::kBufferedDda:
      return run_buffered_dda(program, feed, taps);
    case Method::kRefWord:
      return run_refword(program, feed);
    case Method::kTaylor:
      return run_taylor(program, feed);
  }
  throw ValidationError("unknown method");
}

}  // namespace bdda
