// Probability grids. Hand case: impacts at known cell centres, exact per-cell weights, counts,
// total and the binomial standard error sqrt(q (1 - q) / N) for equal weights. Smoothed grid:
// it carries all the weight when the footprint lies inside its bounds (the KDE is mass
// conserving), and the four quadrants about the centre of a correlated normal (sigma 2 km east,
// 1 km north, rho = 0.6) hold 1/4 +- asin(rho) / (2 pi) (Sheppard's orthant formula; the
// kernel H = h^2 Sigma keeps rho), raw and smoothed, within 5 binomial standard errors.
#include <catch2/catch.hpp>

#include "analysis/probability_grid.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

TEST_CASE("raw probability grid: hand case") {
  const LatLonGrid grid = LatLonGrid::covering(0, 10 * deg, 2 * deg, 13 * deg, 1 * deg);
  REQUIRE(grid.rows == 2);
  REQUIRE(grid.cols == 3);
  const std::vector<GeoPoint> impacts{grid.centre(0, 0), grid.centre(0, 0), grid.centre(1, 2),
                                      {1.2 * deg, 11.7 * deg}, {5 * deg, 11 * deg}};
  const auto g = raw_probability_grid(grid, impacts, {0.1, 0.2, 0.3, 0.15, 0.25});
  CHECK(g.total_weight == Approx(1.0));
  CHECK(g.sum() == Approx(0.75));
  CHECK(g.probability[0] == Approx(0.3));
  CHECK(g.probability[1 * 3 + 2] == Approx(0.3));
  CHECK(g.probability[1 * 3 + 1] == Approx(0.15));
  CHECK(g.count[0] == 2);
  CHECK(g.count[1] == 0);
  CHECK(g.probability[1] == 0);

  const auto equal = raw_probability_grid(grid, impacts);  // each 1/5
  CHECK(equal.probability[0] == Approx(0.4));
  CHECK(equal.standard_error[0] == Approx(std::sqrt(0.4 * 0.6 / 5)));
  CHECK(equal.standard_error[1] == 0);
}

TEST_CASE("lat/lon grid indexing: edges, antimeridian") {
  const LatLonGrid g = LatLonGrid::covering(-1 * deg, 179 * deg, 1 * deg, -179 * deg, 0.5 * deg);
  CHECK(g.rows == 4);
  CHECK(g.cols == 4);
  CHECK(g.index({0.1 * deg, -179.2 * deg}) == std::optional<std::size_t>(2 * 4 + 3));
  CHECK(g.index({1 * deg, 179 * deg}) == std::optional<std::size_t>(3 * 4 + 0));  // north edge: last row
  CHECK_FALSE(g.index({0, 178.9 * deg}));
  CHECK_FALSE(g.index({1.01 * deg, 179.5 * deg}));
  CHECK_THROWS_AS(LatLonGrid::covering(0, 0, 1, 1, 0), std::invalid_argument);
}

TEST_CASE("smoothed probability grid: total weight and normal quadrants") {
  constexpr std::size_t n = 20000;
  const GeoPoint origin{28.5 * deg, -80.5 * deg};
  std::mt19937_64 rng(11);
  std::vector<Eigen::Vector2d> x(n);
  for (auto& p : x) {
    const auto [a, b] = test::box_muller(rng);
    p = {2000 * a, 1000 * (0.6 * a + 0.8 * b)};
  }
  const auto impacts = test::from_plane(origin, x);
  const std::vector<double> w(n, 2e-3 / n);  // a failure probability of 2e-3 spread over the runs

  const LatLonGrid fine = LatLonGrid::covering(origin.latitude - 0.3 * deg, origin.longitude - 0.3 * deg,
                                               origin.latitude + 0.3 * deg, origin.longitude + 0.3 * deg,
                                               0.005 * deg);
  const auto smooth = smoothed_probability_grid(fine, impacts, w);
  CHECK(smooth.sum() == Approx(2e-3).epsilon(1e-9));
  CHECK(raw_probability_grid(fine, impacts, w).sum() == Approx(2e-3).epsilon(1e-12));

  const LatLonGrid quadrants = LatLonGrid::covering(origin.latitude - 1 * deg, origin.longitude - 1 * deg,
                                                    origin.latitude + 1 * deg, origin.longitude + 1 * deg, 1 * deg);
  const double same = 0.25 + std::asin(0.6) / (2 * std::numbers::pi);  // south-west and north-east
  const double tolerance = 5 * std::sqrt(same * (1 - same) / n);
  for (const auto& g : {raw_probability_grid(quadrants, impacts), smoothed_probability_grid(quadrants, impacts)}) {
    CHECK(g.sum() == Approx(1.0).epsilon(1e-9));
    CHECK(g.probability[0] == Approx(same).margin(tolerance));
    CHECK(g.probability[3] == Approx(same).margin(tolerance));
    CHECK(g.probability[1] == Approx(0.5 - same).margin(tolerance));
    CHECK(g.probability[2] == Approx(0.5 - same).margin(tolerance));
  }
}
