#include "analysis/ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace fp::analysis {

PlaneMoments weighted_moments(const std::vector<PlanePoint>& points,
                              const std::vector<double>& weights) {
  const auto w = detail::weights_or_ones(points.size(), weights);
  PlaneMoments m;
  double v2 = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    m.mean += w[i] * points[i];
    m.total_weight += w[i];
    v2 += w[i] * w[i];
  }
  m.mean /= m.total_weight;
  m.effective_count = m.total_weight * m.total_weight / v2;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PlanePoint d = points[i] - m.mean;
    m.covariance += w[i] * d * d.transpose();
  }
  const double denominator = m.total_weight - v2 / m.total_weight;
  // One effective point (or one point carrying all the weight) has no spread to estimate.
  m.covariance = denominator > 1e-12 * m.total_weight ? Eigen::Matrix2d(m.covariance / denominator)
                                                      : Eigen::Matrix2d::Zero();
  return m;
}

double normal_containment(double k) { return -std::expm1(-0.5 * k * k); }

SigmaEllipse sigma_ellipse(const Eigen::Matrix2d& covariance, double k) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);  // eigenvalues ascend
  SigmaEllipse e;
  e.k = k;
  e.semi_major = k * std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
  e.semi_minor = k * std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  // An axis has no direction: fold the azimuth atan2(east, north) into [0, pi).
  double azimuth = std::atan2(major.x(), major.y());
  if (azimuth < 0) azimuth += std::numbers::pi;
  if (azimuth >= std::numbers::pi) azimuth -= std::numbers::pi;
  e.azimuth = azimuth;
  e.containment = normal_containment(k);
  return e;
}

Ring ellipse_ring(const PlanePoint& centre, const SigmaEllipse& ellipse, int vertices) {
  // Unit vectors (east, north) of the major and minor axes; minor = major turned 90 deg
  // counter-clockwise, so increasing t runs counter-clockwise.
  const PlanePoint u(std::sin(ellipse.azimuth), std::cos(ellipse.azimuth));
  const PlanePoint v(-u.y(), u.x());
  Ring ring;
  ring.reserve(static_cast<std::size_t>(std::max(vertices, 3)));
  for (int i = 0; i < std::max(vertices, 3); ++i) {
    const double t = 2 * std::numbers::pi * i / std::max(vertices, 3);
    ring.push_back(centre + ellipse.semi_major * std::cos(t) * u +
                   ellipse.semi_minor * std::sin(t) * v);
  }
  return ring;
}

std::vector<GeoPoint> ellipse_polygon(const TangentPlane& plane, const PlanePoint& centre,
                                      const SigmaEllipse& ellipse, int vertices) {
  return plane.to_geodetic(ellipse_ring(centre, ellipse, vertices));
}

}  // namespace fp::analysis
