// Rational B-spline curves of any degree (The NURBS Book, Piegl & Tiller, 2nd ed.).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace bdda {

class NurbsCurve {
 public:
  // Validates: degree >= 1, knots.size() == points + degree + 1, knots non-decreasing and
  // clamped (first and last degree+1 knots equal), weights > 0 and as many as points.
  // Throws ValidationError naming the broken rule.
  NurbsCurve(int degree, std::vector<Eigen::Vector3d> points, std::vector<double> weights,
             std::vector<double> knots);

  // The paper's test curve (contract §1), in mm: the figure eight.
  static NurbsCurve paper_case();

  int degree() const { return degree_; }
  const std::vector<Eigen::Vector3d>& control_points() const { return points_; }
  const std::vector<double>& weights() const { return weights_; }
  const std::vector<double>& knots() const { return knots_; }
  double u_min() const { return knots_.front(); }
  double u_max() const { return knots_.back(); }

  // A2.1 FindSpan; at u = u_max the last non-empty span.
  int find_span(double u) const;
  // A2.2 BasisFuns: the degree+1 non-zero basis functions at u in span.
  void basis_funs(int span, double u, double* out) const;
  // A2.3 DersBasisFuns: ders[k][j] = k-th derivative of N_{span-p+j}, k = 0..n.
  std::vector<std::vector<double>> ders_basis_funs(int span, double u, int n) const;

  // Rational CurvePoint (A4.1).
  Eigen::Vector3d point(double u) const;
  // A4.2 RatCurveDerivs: C^(k)(u) for k = 0..d.
  std::vector<Eigen::Vector3d> derivatives(double u, int d) const;

 private:
  int degree_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> weights_;
  std::vector<double> knots_;
};

}  // namespace bdda
