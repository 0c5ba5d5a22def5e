// Perturbed thrust curves and wind profiles against hand results: stretched knots, the scaled
// and noisy thrust at every knot, the impulse scaling scale * stretch without noise; the wind
// turned and scaled, its noise with the stated standard deviation and zero above the top.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "dispersions/thrust_perturbation.hpp"
#include "dispersions/wind_perturbation.hpp"

using namespace fp;
using namespace fp::dispersions;

TEST_CASE("a perturbed thrust curve: stretched knots, scaled values, impulse scale * stretch") {
  const propulsion::ThrustCurve nominal({0.0, 10.0, 50.0}, {1000.0, 2000.0, 500.0});
  ThrustPerturbation p;
  p.scale = 1.05;
  p.stretch = 1.2;
  const propulsion::ThrustCurve c = perturbed(nominal, p);
  REQUIRE(c.knots() == std::vector<double>{0.0, 12.0, 60.0});
  CHECK(c(0.0) == Approx(1050.0).epsilon(1e-15));
  CHECK(c(12.0) == Approx(2100.0).epsilon(1e-15));
  CHECK(c(60.0) == Approx(525.0).epsilon(1e-15));
  CHECK(c(36.0) == Approx(1.05 * nominal(30.0)).epsilon(1e-14));  // linear pieces map onto linear pieces
  CHECK(c.total_impulse() == Approx(1.05 * 1.2 * nominal.total_impulse()).epsilon(1e-14));
}

TEST_CASE("thrust noise adds a knot per grid point inside the burn, exact there") {
  const propulsion::ThrustCurve nominal = propulsion::ThrustCurve::constant(1e5, 10.0);
  ThrustPerturbation p;
  p.noise = NoiseProfile{2.0, {0.01, -0.02, 0.03, 0.0, -0.01, 0.02, 0.5}};  // grid 0, 2, ... 12 s
  const propulsion::ThrustCurve c = perturbed(nominal, p);
  REQUIRE(c.knots() == std::vector<double>{0.0, 2.0, 4.0, 6.0, 8.0, 10.0});
  for (std::size_t k = 0; k < c.knots().size(); ++k)
    CHECK(c(c.knots()[k]) == Approx(1e5 * (1.0 + p.noise.values[k])).epsilon(1e-15));
  CHECK(c(3.0) == Approx(1e5 * (1.0 + 0.005)).epsilon(1e-14));
  CHECK(c(10.5) == 0.0);  // the burn still ends at the (unstretched) end
}

TEST_CASE("a non-positive thrust scale or stretch is refused") {
  const propulsion::ThrustCurve nominal = propulsion::ThrustCurve::constant(1e5, 10.0);
  ThrustPerturbation p;
  p.scale = -0.1;
  CHECK_THROWS_WITH(perturbed(nominal, p), Catch::Contains("scale"));
  p.scale = 1.0;
  p.stretch = 0.0;
  CHECK_THROWS_WITH(perturbed(nominal, p), Catch::Contains("stretch"));
}

TEST_CASE("a wind profile turned by 90 degrees and scaled") {
  const std::vector<mission::WindPoint> nominal{{0.0, 0.0, 10.0}, {10000.0, 20.0, 0.0}};
  WindPerturbation p;
  p.scale = 2.0;
  p.rotation = std::numbers::pi / 2;  // a wind towards north now blows towards east
  const auto w = perturbed(nominal, p);
  REQUIRE(w.size() == 2);
  CHECK(w[0].east == Approx(20.0).epsilon(1e-14));
  CHECK(w[0].north == Approx(0.0).margin(1e-14));
  CHECK(w[1].east == Approx(0.0).margin(1e-13));
  CHECK(w[1].north == Approx(-40.0).epsilon(1e-14));  // towards east -> towards south
}

TEST_CASE("wind noise: rows every step below the top, the stated sigma, nominal above the top") {
  const std::vector<mission::WindPoint> nominal{{0.0, 5.0, 0.0}, {30000.0, 5.0, 0.0}};
  const GaussMarkov process{3.0, 2000.0, 500.0};
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::uint64_t run = 0; run < 400; ++run) {
    Stream se(7, run, substream_id("wind.east")), sn(7, run, substream_id("wind.north"));
    WindPerturbation p;
    p.top = 20000.0;
    p.east = generate(process, p.top, se);
    p.north = generate(process, p.top, sn);
    const auto w = perturbed(nominal, p);
    REQUIRE(w.size() == 42);  // 0, 500 ... 19500, the top, 30000
    CHECK(w[40].altitude == 20000.0);
    CHECK(w[40].east == 5.0);
    CHECK(w[40].north == 0.0);
    CHECK(w[41].east == 5.0);
    for (int k = 0; k < 40; k += 8) {  // nearly independent rows (4 km apart, correlation e^-2)
      sum += w[static_cast<std::size_t>(k)].north;
      sum2 += w[static_cast<std::size_t>(k)].north * w[static_cast<std::size_t>(k)].north;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 4 * 3.0 / std::sqrt(n / 2.0));  // n/2: the rows are not independent
  CHECK(sd == Approx(3.0).epsilon(0.1));
}
