// The propellant loads' moment polynomials (mass/moment_polynomial.hpp) against the second
// formulation they expand: each primitive's evaluate() (CM, tensor and m_p-sensitivities, thesis
// Eqs. 3-57..3-60, 3-92..3-100) turned into moments by mass::moments, and an assembly's moments
// against the same primitives placed and summed part by part, recursively (the path Assembly
// took before the polynomials). Masses inside and outside [0, m_p0] (a trial step past burnout),
// burning rates and their rates. Agreement to 1e-13 of each quantity's scale: rounding.
#include <catch2/catch.hpp>

#include <algorithm>
#include <type_traits>

#include "mass/moment_polynomial.hpp"
#include "vehicle.hpp"

using namespace fp::mass;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

double scale(const Vector3d& v) { return std::max(v.cwiseAbs().maxCoeff(), 1e-300); }
double scale(const Matrix3d& m) { return std::max(m.cwiseAbs().maxCoeff(), 1e-300); }

void check_same(const MassMoments& got, const MassMoments& want, double tol) {
  const double ms = std::max({std::abs(want.mass), std::abs(want.mass_rate), std::abs(want.mass_accel), 1.0});
  CHECK(std::abs(got.mass - want.mass) <= tol * ms);
  CHECK(std::abs(got.mass_rate - want.mass_rate) <= tol * ms);
  CHECK(std::abs(got.mass_accel - want.mass_accel) <= tol * ms);
  const double qs = std::max({scale(want.first), scale(want.first_rate), scale(want.first_accel)});
  CHECK((got.first - want.first).cwiseAbs().maxCoeff() <= tol * qs);
  CHECK((got.first_rate - want.first_rate).cwiseAbs().maxCoeff() <= tol * qs);
  CHECK((got.first_accel - want.first_accel).cwiseAbs().maxCoeff() <= tol * qs);
  const double js = std::max(scale(want.inertia), scale(want.inertia_rate));
  CHECK((got.inertia - want.inertia).cwiseAbs().maxCoeff() <= tol * js);
  CHECK((got.inertia_rate - want.inertia_rate).cwiseAbs().maxCoeff() <= tol * js);
}

template <class Load>
void check_primitive(const Load& load, double m0) {
  for (double f : {-0.05, 0.0, 0.013, 0.3, 0.77, 1.0, 1.1}) {
    const PropellantState s{f * m0, -0.004 * m0, 2e-5 * m0};
    MassMoments got;
    moment_polynomial(load).add_to(got, s);
    INFO("fraction " << f);
    check_same(got, moments(load.evaluate(s.mass), s), 1e-13);
  }
}

/// The assembly's moments summed part by part, each primitive evaluated and placed.
MassMoments reference(const Assembly& a, std::span<const PropellantState> tanks) {
  MassMoments total;
  for (const Component& c : a.components()) {
    if (!c.attached) continue;
    const MassMoments own = std::visit(
        [&](const auto& b) -> MassMoments {
          using T = std::decay_t<decltype(b)>;
          if constexpr (std::is_same_v<T, Assembly>) {
            return reference(b, tanks);
          } else if constexpr (requires { b.tank; }) {
            return moments(b.evaluate(tanks[b.tank].mass), tanks[b.tank]);
          } else {
            return moments(b.properties());
          }
        },
        c.body);
    total += place(own, PlacementFrame(c.placement));
  }
  return total;
}

}  // namespace

TEST_CASE("a load's moment polynomial equals its primitive's moments, inside and outside [0, m_p0]") {
  SECTION("uniform-density liquid (the thesis model)") {
    LiquidPropellant p{12.0, 26.0, 1.2, 96000.0, 0, LiquidModel::uniform_density};
    check_primitive(p, p.initial_mass);
  }
  SECTION("settled liquid (a CM moving aft)") {
    LiquidPropellant p{6.0, 6.0, 1.2, 6000.0, 1, LiquidModel::settled};
    check_primitive(p, p.initial_mass);
  }
  SECTION("solid grain (a burning inner radius)") {
    SolidGrain g{4.0, 2.0, 0.62, 0.2, 1800.0, 2};
    check_primitive(g, g.initial_mass());
  }
}

TEST_CASE("an assembly's moments equal its parts placed and summed one by one (rotated strap-ons, shared tanks)") {
  const fpt::TestVehicle v;
  Assembly a = v.assembly();
  std::array<PropellantState, fpt::TestVehicle::kTanks> s{};
  for (std::size_t k = 0; k < s.size(); ++k)
    s[k] = {(0.2 + 0.1 * static_cast<double>(k)) * v.m0(k), -0.01 * v.m0(k), 1e-4 * v.m0(k)};
  check_same(a.moments(s), reference(a, s), 1e-13);
  // One strap-on gone, and back (the loads and the fixed parts are gathered again).
  std::size_t strap_on = a.components().size();
  for (std::size_t i = 0; i < a.components().size(); ++i)
    if (std::holds_alternative<Assembly>(a.components()[i].body)) strap_on = i;
  REQUIRE(strap_on < a.components().size());
  a.set_attached(strap_on, false);
  check_same(a.moments(s), reference(a, s), 1e-13);
  a.set_attached(strap_on, true);
  check_same(a.moments(s), reference(a, s), 1e-13);
  // Two primitives on one tank: one polynomial holds both.
  Assembly shared;
  shared.add({"forward", LiquidPropellant{2.0, 3.0, 1.0, 3000.0, 0, LiquidModel::settled}});
  shared.add({"aft", LiquidPropellant{5.5, 4.0, 1.0, 3000.0, 0, LiquidModel::settled}, Placement{0.0, 0.1, 0.3}});
  const std::array<PropellantState, 1> one{PropellantState{1800.0, -20.0, 0.1}};
  check_same(shared.moments(one), reference(shared, one), 1e-13);
}
