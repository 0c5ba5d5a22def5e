#pragma once
/// \file
/// Weighted moments of impacts in the tangent plane and the k-sigma ellipses of the footprint
/// (DESIGN.md sect. 5: a bivariate normal lies inside its k-sigma ellipse with probability
/// 1 - exp(-k^2/2)).
#include <vector>

#include <Eigen/Core>

#include "analysis/geo.hpp"

namespace fp::analysis {

/// Weighted first and second moments of plane points.
struct PlaneMoments {
  PlanePoint mean = PlanePoint::Zero();                  ///< (east, north) m
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< m^2, (east, north)
  double total_weight = 0;
  double effective_count = 0;  ///< Kish: (sum w)^2 / sum w^2; N for equal weights
};

/// Weighted mean and covariance. The covariance divides by V1 - V2/V1 (V1 = sum w,
/// V2 = sum w^2), the unbiased form for reliability weights, which is N - 1 for equal weights.
/// `weights` empty means equal weights; fewer than two effective points give a zero covariance.
PlaneMoments weighted_moments(const std::vector<PlanePoint>& points,
                              const std::vector<double>& weights = {});

/// A k-sigma ellipse of a 2x2 covariance.
struct SigmaEllipse {
  double k = 0;           ///< scale in standard deviations
  double semi_major = 0;  ///< m: k sqrt(largest eigenvalue)
  double semi_minor = 0;  ///< m: k sqrt(smallest eigenvalue)
  double azimuth = 0;     ///< rad: of the major axis, clockwise from north, in [0, pi)
  double containment = 0; ///< 1 - exp(-k^2/2), the bivariate-normal probability inside
};

/// Probability that a bivariate normal lies inside its k-sigma ellipse: 1 - exp(-k^2/2)
/// (the Mahalanobis radius squared is chi-square with 2 degrees of freedom).
double normal_containment(double k);

/// The k-sigma ellipse of `covariance` (m^2, east/north).
SigmaEllipse sigma_ellipse(const Eigen::Matrix2d& covariance, double k);

/// The ellipse as a ring of `vertices` plane points about `centre`, counter-clockwise.
Ring ellipse_ring(const PlanePoint& centre, const SigmaEllipse& ellipse, int vertices = 72);

/// The ellipse as a geodetic polygon: the ring mapped back through `plane`.
std::vector<GeoPoint> ellipse_polygon(const TangentPlane& plane, const PlanePoint& centre,
                                      const SigmaEllipse& ellipse, int vertices = 72);

}  // namespace fp::analysis
