#include "bdda/golden/nurbs.h"

#include <gtest/gtest.h>

#include <random>

#include "bdda/error.h"

using bdda::NurbsCurve;
using bdda::ValidationError;

namespace {
NurbsCurve line_curve() {
  return NurbsCurve(1, {{0, 0, 0}, {10, 0, 0}, {10, 5, 0}}, {1, 1, 1}, {0, 0, 0.5, 1, 1});
}
}  // namespace

// Hand derivation: at the simple knot u = u3 = 1/4 only N1 and N2 are non-zero,
// N1 = (u4 - u3) / (u4 - u2) = 1/2 and N2 = (u3 - u2) / (u4 - u2) = 1/2, both weights are 25, so
// C(1/4) = (P1 + P2) / 2 = (-150, 0) mm.
TEST(Nurbs, PaperCurveAtQuarterIsMinus150Zero) {
  const auto c = NurbsCurve::paper_case();
  const auto p = c.point(0.25);
  EXPECT_NEAR(p.x(), -150.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

// At u = 1/2 the knot has multiplicity 2 = degree, so the curve passes through P3 = (0, 0). From
// the right (span [1/2, 3/4), the one FindSpan picks), C' = p / (u6 - u5) * (w4 / w3) * (P4 - P3)
// = 2 / (1/4) * 25 * (150, -150) = (30000, -30000) mm per unit u.
TEST(Nurbs, PaperCurveAtHalfIsOriginWithDerivative) {
  const auto c = NurbsCurve::paper_case();
  const auto d = c.derivatives(0.5, 1);
  EXPECT_NEAR(d[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(d[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(d[1].x(), 30000.0, 1e-6);
  EXPECT_NEAR(d[1].y(), -30000.0, 1e-6);
}

TEST(Nurbs, PaperCurveEndsAndStartDerivative) {
  const auto c = NurbsCurve::paper_case();
  EXPECT_NEAR(c.point(0).norm(), 0, 1e-12);
  EXPECT_NEAR(c.point(1).norm(), 0, 1e-12);
  const auto d = c.derivatives(0.0, 1);
  // p / (u3 - u2) * (w1 / w0) * (P1 - P0) = 2 / (1/4) * 25 * (-150, -150) = (-30000, -30000)
  EXPECT_NEAR(d[1].x(), -30000.0, 1e-6);
  EXPECT_NEAR(d[1].y(), -30000.0, 1e-6);
}

TEST(Nurbs, FindSpanUsesLastNonEmptySpanAtEnd) {
  const auto c = NurbsCurve::paper_case();
  EXPECT_EQ(c.find_span(1.0), 6);
  EXPECT_EQ(c.find_span(0.0), 2);
  EXPECT_EQ(c.find_span(0.5), 5);  // [1/2, 3/4) is span 5; span 4 [1/2,1/2) is empty
  EXPECT_EQ(c.find_span(0.49), 3);
}

TEST(Nurbs, DegreeOneIsThePolyline) {
  const auto c = line_curve();
  EXPECT_NEAR((c.point(0.25) - Eigen::Vector3d(5, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((c.point(0.75) - Eigen::Vector3d(10, 2.5, 0)).norm(), 0, 1e-12);
}

// Non-rational cubic Bezier (knots 0000 1111): C(1/2) = (P0 + 3P1 + 3P2 + P3) / 8.
TEST(Nurbs, CubicBezierMidpoint) {
  NurbsCurve c(3, {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 0}}, {1, 1, 1, 1},
               {0, 0, 0, 0, 1, 1, 1, 1});
  const Eigen::Vector3d expect = (Eigen::Vector3d(0, 0, 0) + 3 * Eigen::Vector3d(1, 2, 0) +
                                  3 * Eigen::Vector3d(3, 2, 1) + Eigen::Vector3d(4, 0, 0)) /
                                 8;
  EXPECT_NEAR((c.point(0.5) - expect).norm(), 0, 1e-12);
  // C'(0) = 3 (P1 - P0), C''(0) = 6 (P2 - 2P1 + P0)
  const auto d = c.derivatives(0.0, 2);
  EXPECT_NEAR((d[1] - Eigen::Vector3d(3, 6, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((d[2] - Eigen::Vector3d(6, -12, 6)).norm(), 0, 1e-12);
}

// A rational quadratic with middle weight cos(45deg) is an exact quarter circle.
TEST(Nurbs, RationalQuarterCircleStaysOnTheCircle) {
  NurbsCurve c(2, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1, std::sqrt(0.5), 1}, {0, 0, 0, 1, 1, 1});
  for (double u = 0; u <= 1.0; u += 0.01) EXPECT_NEAR(c.point(u).norm(), 1.0, 1e-14);
}

TEST(Nurbs, DerivativesMatchFiniteDifferences) {
  const auto c = NurbsCurve::paper_case();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pick(0.01, 0.99);
  for (int i = 0; i < 200; ++i) {
    const double u = pick(rng);
    if (std::fabs(u - 0.25) < 1e-3 || std::fabs(u - 0.5) < 1e-3 || std::fabs(u - 0.75) < 1e-3)
      continue;
    const double h = 1e-6;
    const auto d = c.derivatives(u, 2);
    const Eigen::Vector3d fd1 = (c.point(u + h) - c.point(u - h)) / (2 * h);
    EXPECT_NEAR((d[0] - c.point(u)).norm(), 0, 1e-9);
    EXPECT_NEAR((d[1] - fd1).norm() / d[1].norm(), 0, 1e-6) << "u=" << u;
    const auto dp = c.derivatives(u + h, 1), dm = c.derivatives(u - h, 1);
    const Eigen::Vector3d fd2 = (dp[1] - dm[1]) / (2 * h);
    EXPECT_NEAR((d[2] - fd2).norm() / (1 + d[2].norm()), 0, 1e-5) << "u=" << u;
  }
}

TEST(NurbsValidation, RejectsDegreeZero) {
  EXPECT_THROW(NurbsCurve(0, {{0, 0, 0}}, {1}, {0, 1}), ValidationError);
}
TEST(NurbsValidation, RejectsWrongKnotCount) {
  try {
    NurbsCurve(2, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {1, 1, 1}, {0, 0, 0, 1, 1});
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("points + degree + 1"), std::string::npos) << e.what();
  }
}
TEST(NurbsValidation, RejectsDecreasingKnots) {
  EXPECT_THROW(NurbsCurve(1, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {1, 1, 1}, {0, 0, 0.7, 0.3, 1}),
               ValidationError);
}
TEST(NurbsValidation, RejectsUnclampedKnots) {
  try {
    NurbsCurve(2, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {1, 1, 1}, {0, 0, 0.1, 1, 1, 1});
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("clamped"), std::string::npos) << e.what();
  }
}
TEST(NurbsValidation, RejectsNonPositiveWeight) {
  EXPECT_THROW(NurbsCurve(1, {{0, 0, 0}, {1, 0, 0}}, {1, 0}, {0, 0, 1, 1}), ValidationError);
  EXPECT_THROW(NurbsCurve(1, {{0, 0, 0}, {1, 0, 0}}, {1, -2}, {0, 0, 1, 1}), ValidationError);
}
TEST(NurbsValidation, RejectsWeightCountMismatch) {
  EXPECT_THROW(NurbsCurve(1, {{0, 0, 0}, {1, 0, 0}}, {1}, {0, 0, 1, 1}), ValidationError);
}
TEST(NurbsValidation, RejectsEmptyRange) {
  EXPECT_THROW(NurbsCurve(1, {{0, 0, 0}, {1, 0, 0}}, {1, 1}, {0, 0, 0, 0}), ValidationError);
}
