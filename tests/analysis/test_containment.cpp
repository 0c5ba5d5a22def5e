// Empirical containment contours hold their stated fraction on held-out samples: fit on one
// set of N = 20 000 draws, count an independent set of N. The held-out fraction differs from p
// by the binomial error of the count plus that of the fitted region's true content, about
// sqrt(2 p (1 - p) / N); tolerance 4 of those. Distributions: a correlated normal, a banana
// (x = 3 km u, y = 1 km v + 0.8 km (u^2 - 1)), two clusters 12 km apart and an annulus, none of
// them assumed by the method; plus importance weights (proposal twice as wide as the target, weights
// the density ratio) checked against unweighted draws of the target. For the normal, the
// region's area against the exact normal HDR.
#include <catch2/catch.hpp>

#include <functional>

#include <Eigen/LU>

#include "analysis/containment.hpp"
#include "analysis/footprint.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

namespace {

using Sampler = std::function<Eigen::Vector2d(std::mt19937_64&)>;
const GeoPoint origin{34.6 * deg, -120.6 * deg};

std::vector<GeoPoint> draw(const Sampler& sampler, std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector2d> x(n);
  for (auto& p : x) p = sampler(rng);
  return test::from_plane(origin, x);
}

void check_held_out(const Sampler& sampler, const std::vector<GeoPoint>& fit,
                    const std::vector<double>& weights, std::size_t n_test) {
  const Footprint f = analyse_footprint(fit, weights, {{}, {0.5, 0.9, 0.99}, {}});
  const auto test = draw(sampler, 99, n_test);
  for (const auto& region : f.contours) {
    std::size_t inside = 0;
    for (const auto& p : test) inside += region.contains(f.plane.to_plane(p));
    const double p = region.fraction, held = static_cast<double>(inside) / n_test;
    INFO("p = " << p << ": held-out " << held << ", " << region.rings.size() << " rings, area "
                << region.area() / 1e6 << " km^2");
    CHECK(held == Approx(p).margin(4 * std::sqrt(2 * p * (1 - p) / n_test)));
    CHECK(region.area() > 0);
  }
}

}  // namespace

TEST_CASE("containment contours of a correlated normal hold p on held-out draws") {
  const Sampler normal = [](std::mt19937_64& rng) {
    const auto [a, b] = test::box_muller(rng);
    return Eigen::Vector2d(2000 * a, 1000 * (0.6 * a + 0.8 * b));
  };
  const auto fit = draw(normal, 1, 20000);
  check_held_out(normal, fit, {}, 20000);
  // The smoothed normal's level sets are the ellipses of Sigma, so the region holding p has
  // the area of the exact normal HDR, pi (-2 ln(1 - p)) sqrt(det Sigma); a sampling error of
  // the ellipse's k^2 of 2 sqrt(p (1 - p) / N) / (1 - p) (from dp/dk^2 = (1 - p) / 2).
  const Footprint f = analyse_footprint(fit, {}, {{}, {0.5, 0.9, 0.99}, {}});
  for (const auto& region : f.contours) {
    const double p = region.fraction, k2 = -2 * std::log(1 - p);
    const double k2_se = 2 * std::sqrt(p * (1 - p) / 20000) / (1 - p);
    CHECK(region.area() == Approx(std::numbers::pi * k2 * 2000 * 800).epsilon(5 * k2_se / k2));
  }
}

TEST_CASE("containment contours of a banana hold p on held-out draws") {
  const Sampler banana = [](std::mt19937_64& rng) {
    const auto [u, v] = test::box_muller(rng);
    return Eigen::Vector2d(3000 * u, 1000 * v + 800 * (u * u - 1));
  };
  check_held_out(banana, draw(banana, 2, 20000), {}, 20000);
}

TEST_CASE("containment contours of two clusters hold p on held-out draws, in two rings") {
  const Sampler clusters = [](std::mt19937_64& rng) {
    const auto [a, b] = test::box_muller(rng);
    const bool east = (rng() & 1) != 0;
    return Eigen::Vector2d(1000 * a + (east ? 6000 : -6000), 1000 * b);
  };
  const auto fit = draw(clusters, 3, 20000);
  check_held_out(clusters, fit, {}, 20000);
  const Footprint f = analyse_footprint(fit, {}, {{}, {0.5}, {}});
  CHECK(f.contours[0].rings.size() == 2);
}

TEST_CASE("containment contours of an annulus hold p on held-out draws, with a hole") {
  // Radius 5 km with 1 km radial noise: the 50 % region is a ring with the centre outside. (With
  // a radial spread well below the bandwidth, 690 m here, the band would be so thin that noise
  // along the crest cuts it: the normal-reference bandwidth's limit, see containment.hpp.)
  const Sampler annulus = [](std::mt19937_64& rng) {
    const auto [a, b] = test::box_muller(rng);
    const double angle = std::atan2(b, a), radius = 5000 + 1000 * test::box_muller(rng).first;
    return Eigen::Vector2d(radius * std::cos(angle), radius * std::sin(angle));
  };
  const auto fit = draw(annulus, 5, 20000);
  check_held_out(annulus, fit, {}, 20000);
  const Footprint f = analyse_footprint(fit, {}, {{}, {0.5}, {}});
  const auto& region = f.contours[0];
  REQUIRE(region.rings.size() == 2);
  CHECK(ring_area(region.rings[0]) * ring_area(region.rings[1]) < 0);  // outer ccw, hole cw
  CHECK_FALSE(region.contains(f.plane.to_plane(origin)));
  CHECK(region.contains(f.plane.to_plane(test::from_plane(origin, {0, 5000}))));
}

TEST_CASE("weighted contours: importance-weighted draws hold p of the target") {
  // Target N(0, 1 km^2 I), proposal N(0, 4 km^2 I): weight = ratio of densities.
  const Sampler proposal = [](std::mt19937_64& rng) {
    const auto [a, b] = test::box_muller(rng);
    return Eigen::Vector2d(2000 * a, 2000 * b);
  };
  const Sampler target = [](std::mt19937_64& rng) {
    const auto [a, b] = test::box_muller(rng);
    return Eigen::Vector2d(1000 * a, 1000 * b);
  };
  std::mt19937_64 rng(4);
  std::vector<Eigen::Vector2d> x(40000);
  std::vector<double> w;
  for (auto& p : x) {
    p = proposal(rng);
    w.push_back(std::exp(-0.5 * p.squaredNorm() / 1e6 * (1 - 0.25)));
  }
  check_held_out(target, test::from_plane(origin, x), w, 20000);
}

TEST_CASE("kernel density of three points against the Gaussian sum, with and without self") {
  // f(x) = sum_i w_i N(x - x_i; 0, H), H = h^2 Sigma, h^2 = n^(-1/3), Sigma the unbiased sample
  // covariance: the estimator as documented, evaluated here in closed form. The tabulation
  // (binning, bilinear interpolation) is second order in the grid spacing: 16 nodes per h
  // leaves about 0.1 %.
  const std::vector<PlanePoint> x{{0, 0}, {1000, 0}, {300, 800}};
  const std::vector<double> w{1.0, 2.0, 1.0};
  Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
  PlanePoint mean = (x[0] + 2 * x[1] + x[2]) / 4;
  for (int i = 0; i < 3; ++i) sigma += w[i] * (x[i] - mean) * (x[i] - mean).transpose();
  sigma /= 4 - 6.0 / 4;                                 // V1 - V2 / V1
  const double h2 = std::pow(16.0 / 6.0, -1.0 / 3.0);  // Kish n = 16 / 6
  const Eigen::Matrix2d h = h2 * sigma, h_inv = h.inverse();
  const auto kernel = [&](const PlanePoint& d) {
    return std::exp(-0.5 * d.dot(h_inv * d)) / (2 * std::numbers::pi * std::sqrt(h.determinant()));
  };
  const KernelDensity kde(x, w, {1.0, 16, 2000});
  const auto loo = kde.leave_one_out_densities();
  for (int i = 0; i < 3; ++i) {
    double full = 0, others = 0;
    for (int j = 0; j < 3; ++j) {
      full += w[j] * kernel(x[i] - x[j]);
      if (j != i) others += w[j] * kernel(x[i] - x[j]);
    }
    CHECK(kde.density(x[i]) == Approx(full).epsilon(3e-3));
    CHECK(loo[i] == Approx(others).epsilon(3e-3));
  }
  const PlanePoint between(500, 300);
  double f = 0;
  for (int j = 0; j < 3; ++j) f += w[j] * kernel(between - x[j]);
  CHECK(kde.density(between) == Approx(f).epsilon(3e-3));
  CHECK(kde.density({1e5, 0}) == 0);
}

TEST_CASE("density threshold rejects fractions outside 0 < p <= 1") {
  const KernelDensity kde({{0, 0}, {1, 1}, {2, 0}});
  CHECK_THROWS_AS(density_threshold(kde, 0), std::invalid_argument);
  CHECK_THROWS_AS(density_threshold(kde, 1.5), std::invalid_argument);
  CHECK(containment_region(kde, 1).contains({1, 0.5}));
}
