// Moments and sigma ellipses. A known bivariate normal (sigma 3000 m along azimuth 30 deg,
// 1000 m across, about 28.5 N 80.5 W), N = 20 000 Box-Muller draws: the estimates must agree
// within 5 standard errors of the sampling distribution: sigma/sqrt(N) for the mean,
// sigma/sqrt(2N) for a standard deviation, sqrt(l1 l2 / (N (l1 - l2)^2)) for the axis angle
// (T. W. Anderson, "An Introduction to Multivariate Statistical Analysis", 3rd ed., thm 13.5.1),
// sqrt(p (1 - p) / N) for a containment fraction. Closed forms of DESIGN.md sect. 5:
// 1 - exp(-k^2/2) = 39.3, 86.5, 98.9 %. Hand cases for the weighting and the orientation.
#include <catch2/catch.hpp>

#include "analysis/ellipse.hpp"
#include "analysis/footprint.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

TEST_CASE("k-sigma containment of DESIGN.md") {
  CHECK(normal_containment(1) == Approx(0.393).margin(5e-4));
  CHECK(normal_containment(2) == Approx(0.865).margin(5e-4));
  CHECK(normal_containment(3) == Approx(0.989).margin(5e-4));
}

TEST_CASE("sigma ellipse of hand covariances") {
  const SigmaEllipse east = sigma_ellipse((Eigen::Matrix2d() << 4, 0, 0, 1).finished(), 2);
  CHECK(east.semi_major == Approx(4));
  CHECK(east.semi_minor == Approx(2));
  CHECK(east.azimuth == Approx(90 * deg));
  CHECK(sigma_ellipse((Eigen::Matrix2d() << 1, 0, 0, 9).finished(), 1).azimuth == Approx(0).margin(1e-12));
  // Eigenvalues 4 along (1, 1)/sqrt 2 (north-east) and 1 along (1, -1)/sqrt 2.
  const SigmaEllipse diagonal = sigma_ellipse((Eigen::Matrix2d() << 2.5, 1.5, 1.5, 2.5).finished(), 1);
  CHECK(diagonal.semi_major == Approx(2));
  CHECK(diagonal.semi_minor == Approx(1));
  CHECK(diagonal.azimuth == Approx(45 * deg));
  CHECK(sigma_ellipse((Eigen::Matrix2d() << 2.5, -1.5, -1.5, 2.5).finished(), 1).azimuth == Approx(135 * deg));
}

TEST_CASE("weighted moments: hand cases") {
  // x = 0 (w 3) and 4 (w 1): mean 1; sum w d^2 = 12 over V1 - V2/V1 = 4 - 10/4 = 1.5.
  const PlaneMoments m = weighted_moments({{0, 0}, {4, 0}}, {3, 1});
  CHECK(m.mean.x() == Approx(1));
  CHECK(m.covariance(0, 0) == Approx(8));
  CHECK(m.effective_count == Approx(1.6));
  // Equal weights: the unbiased sample covariance, any scale of the weights.
  const PlaneMoments e = weighted_moments({{-1, 2}, {1, 0}, {3, 1}}, {0.2, 0.2, 0.2});
  CHECK(e.covariance(0, 0) == Approx(4));
  CHECK(e.covariance(1, 1) == Approx(1));
  CHECK(e.covariance(0, 1) == Approx(-1));
}

TEST_CASE("moments and ellipses of 20 000 draws of a known normal") {
  constexpr std::size_t n = 20000;
  constexpr double s1 = 3000, s2 = 1000, azimuth = 30 * deg;
  const GeoPoint origin{28.5 * deg, -80.5 * deg};
  std::mt19937_64 rng(20240611);
  const auto impacts = test::from_plane(origin, test::normal_plane(rng, n, s1, s2, azimuth));
  const Footprint f = analyse_footprint(impacts, {}, {{1, 2, 3}, {}, {}});

  CHECK(geodesic_distance(f.mean_impact_point, origin) < 5 * s1 / std::sqrt(n));
  CHECK(f.moments.mean.norm() < 1e-3);
  const SigmaEllipse& one = f.ellipses[0];
  CHECK(one.semi_major == Approx(s1).margin(5 * s1 / std::sqrt(2.0 * n)));
  CHECK(one.semi_minor == Approx(s2).margin(5 * s2 / std::sqrt(2.0 * n)));
  const double angle_se = std::sqrt(s1 * s1 * s2 * s2 / (n * std::pow(s1 * s1 - s2 * s2, 2)));
  CHECK(one.azimuth == Approx(azimuth).margin(5 * angle_se));
  CHECK(f.ellipses[2].semi_major == Approx(3 * one.semi_major));

  // Containment of the geodetic ellipse polygons, counted in a plane about the mean.
  for (const SigmaEllipse& e : f.ellipses) {
    const auto polygon = ellipse_polygon(f.plane, f.moments.mean, e, 720);
    const Ring ring = f.plane.to_plane(polygon);
    std::size_t inside = 0;
    for (const auto& p : impacts) inside += inside_rings({ring}, f.plane.to_plane(p));
    const double fraction = static_cast<double>(inside) / n;
    INFO("k = " << e.k << ": " << fraction << " inside vs " << e.containment);
    CHECK(fraction == Approx(e.containment).margin(5 * std::sqrt(e.containment * (1 - e.containment) / n)));
  }
}
