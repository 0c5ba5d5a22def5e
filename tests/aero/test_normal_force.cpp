// Normal and axial force through 180 deg (Jorgensen NASA TR R-474 Eq. 1 with Barrowman's
// CN_alpha; axial C_D0 cos^2 alpha). References are the formulas' closed-form properties:
// zeros at 0 and pi, slope CN_alpha at 0, the second-order behaviour at pi, symmetries about
// 90 deg, continuity, and the CP moving from Barrowman's x_cp to the planform centroid.
//
// Delta-II-like core: CN_alpha = 2 (cone + cylinder), A_p/S_ref = 87.0104/4.675946506
// = 18.60808285, L/d = 15.6148 -> eta = 0.724 + (0.6148/5)(0.752 - 0.724) = 0.7274426,
// k = eta C_dc A_p/S_ref = 0.7274426 x 1.2 x 18.60808285 = 16.24357512.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "aero/normal_force.hpp"
#include "aero_fixtures.hpp"

using namespace fp::aero;

namespace {
constexpr double kPi = std::numbers::pi;
const CpOption kBarrowman{};

AeroCoefficients at(const BodyAerodynamics& body, double alpha) {
  return aero_coefficients(body, alpha, 0.8, 3e4, false, kBarrowman, 15.0);
}
}  // namespace

TEST_CASE("Crossflow eta follows Jorgensen's curve", "[aero][normal]") {
  CHECK(crossflow_eta(1.0) == Approx(0.558));
  CHECK(crossflow_eta(10.0) == Approx(0.682));
  CHECK(crossflow_eta(12.5) == Approx(0.5 * (0.682 + 0.724)));
  CHECK(crossflow_eta(100.0) == Approx(0.814));
  CHECK_THROWS(BodyAerodynamics(BodyGeometry(test::delta_core_shape()), 0.0));
}

TEST_CASE("C_N is zero nose-first and tail-first, slope CN_alpha", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  REQUIRE(core.barrowman().total.cn_alpha == 2.0);
  REQUIRE(core.eta() == Approx(0.7274426229).epsilon(1e-9));
  CHECK(at(core, 0.0).normal == 0.0);
  CHECK(std::fabs(at(core, kPi).normal) < 1e-12);
  // Small alpha: C_N/alpha -> CN_alpha (the crossflow term is O(alpha^2)); 1e-6 relative.
  const double h = 1e-7;
  CHECK(at(core, h).normal / h == Approx(2.0).epsilon(1e-5));
  // Near pi: potential ~ -CN_alpha eps^2/2 (cos(alpha/2) ~ eps/2), viscous ~ k eps^2.
  const double k = 0.7274426229 * 1.2 * 87.0104 / core.geometry().reference_area();
  const double eps = 1e-4;
  CHECK(at(core, kPi - eps).normal / (eps * eps) == Approx(k - 1.0).epsilon(1e-6));
  // Broadside: only crossflow, C_N = k.
  CHECK(at(core, 0.5 * kPi).normal == Approx(k).epsilon(1e-9));  // eta rounded to 1e-10
}

TEST_CASE("Potential part reverses past 90 deg; symmetries about 90 deg", "[aero][normal]") {
  const BodyAerodynamics rocket(BodyGeometry(test::model_rocket_shape()));
  for (double a = 0.01; a < 0.5 * kPi; a += 0.01) {
    const AeroCoefficients fwd = at(rocket, a);
    const AeroCoefficients aft = at(rocket, kPi - a);
    INFO("alpha = " << a);
    CHECK(fwd.normal_potential > 0.0);
    CHECK(aft.normal_potential < 0.0);
    // sin a cos a is antisymmetric about 90 deg; Jorgensen's cos(a/2) factor is not.
    CHECK(aft.normal_potential / std::cos(0.5 * (kPi - a)) ==
          Approx(-fwd.normal_potential / std::cos(0.5 * a)).epsilon(1e-12));
    CHECK(aft.normal_viscous == Approx(fwd.normal_viscous).epsilon(1e-12));
    CHECK(fwd.normal_viscous > 0.0);
    // Axial: C_D0 cos^2 nose-first, -C_D0(tail-first) cos^2 tail-first.
    CHECK(fwd.axial > 0.0);
    CHECK(aft.axial < 0.0);
    CHECK_FALSE(fwd.tail_first);
    CHECK(aft.tail_first);
  }
}

TEST_CASE("C_N and C_A are continuous over [0, pi]", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  // |dC_N/da| <= CN_alpha (1 + 1/2) + 2 k and |dC_A/da| <= C_D0: bound the jump per step.
  const double k = core.eta() * 1.2 * core.geometry().planform_area() /
                   core.geometry().reference_area();
  const double step = 1e-4;
  const double cd0 = std::fmax(at(core, 0.0).axial, -at(core, kPi).axial);
  AeroCoefficients prev = at(core, 0.0);
  double worst_n = 0.0, worst_a = 0.0;
  for (int i = 1; i <= static_cast<int>(kPi / step); ++i) {
    const AeroCoefficients c = at(core, i * step);
    worst_n = std::fmax(worst_n, std::fabs(c.normal - prev.normal));
    worst_a = std::fmax(worst_a, std::fabs(c.axial - prev.axial));
    prev = c;
  }
  CHECK(worst_n < (1.5 * 2.0 + 2.0 * k) * step);
  CHECK(worst_a < 1.01 * cd0 * step);
  // At 90 deg the axial force vanishes from both sides.
  CHECK(std::fabs(at(core, 0.5 * kPi - 1e-6).axial) < 1e-11);
  CHECK(std::fabs(at(core, 0.5 * kPi + 1e-6).axial) < 1e-11);
}

TEST_CASE("C_A at 0 and pi are the nose-first and tail-first zero-lift drags", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  const AeroCoefficients c0 = aero_coefficients(core, 0.0, 2.0, 3e4, true, kBarrowman, 15.0);
  CHECK(c0.axial == Approx(zero_lift_drag(core.geometry(), 2.0, 3e4, true).total()));
  CHECK(c0.axial == Approx(0.3827890357).epsilon(1e-9));
  const AeroCoefficients cpi = aero_coefficients(core, kPi, 2.0, 3e4, true, kBarrowman, 15.0);
  CHECK(cpi.axial == Approx(-tail_first_drag(core.geometry(), 2.0, 3e4).total()));
  // Out-of-range angles are clamped.
  CHECK(aero_coefficients(core, -0.1, 2.0, 3e4, true, kBarrowman, 15.0).axial == c0.axial);
}

TEST_CASE("CP moves from Barrowman's x_cp to the planform centroid", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  const double x_b = core.barrowman().total.station;  // 2/3 x 4.88 = 3.2533 m
  const double x_p = core.geometry().planform_centroid_station();  // 20.2422 m
  CHECK(x_b == Approx(2.0 / 3.0 * 4.88));
  CHECK(at(core, 0.0).cp_station == x_b);
  CHECK(at(core, 1e-6).cp_station == Approx(x_b).epsilon(1e-4));
  CHECK(at(core, 0.5 * kPi).cp_station == Approx(x_p).epsilon(1e-12));
  double last = x_b;
  for (double a = 0.05; a < 0.5 * kPi; a += 0.05) {
    const double x = at(core, a).cp_station;
    CHECK(x > last);
    CHECK(x < x_p);
    last = x;
  }
}

TEST_CASE("One-calibre option: everything one calibre aft of the CM", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  const CpOption own{CpMethod::one_calibre, 0.0};
  const AeroCoefficients c = aero_coefficients(core, 0.3, 0.8, 3e4, false, own, 17.5);
  CHECK(c.potential_station == Approx(17.5 + 2.44));
  CHECK(c.viscous_station == Approx(17.5 + 2.44));
  CHECK(c.cp_station == Approx(17.5 + 2.44));
  const CpOption given{CpMethod::one_calibre, 3.0};
  CHECK(aero_coefficients(core, 0.3, 0.8, 3e4, false, given, 17.5).cp_station ==
        Approx(20.5));
}

TEST_CASE("CP station is continuous into alpha = pi", "[aero][normal]") {
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  CHECK(at(core, kPi).cp_station == Approx(at(core, kPi - 1e-3).cp_station).epsilon(1e-6));
  CHECK(at(core, kPi).cp_station > core.geometry().planform_centroid_station());
}

TEST_CASE("The incidence from the air velocity equals the incidence from the angle, tail-first included", "[aero][normal]") {
  // An air velocity at alpha_t in the plane at roll angle phi about body X: the vector form
  // (no trigonometric call) against the angle form's sin, cos and cos(alpha/2).
  const BodyAerodynamics core(BodyGeometry(test::delta_core_shape()));
  for (double alpha : {0.0, 1e-9, 0.01, 0.3, 1.2, kPi / 2, 2.0, 3.0, kPi - 1e-6, kPi - 1e-9, kPi})
    for (double phi : {0.0, 0.7, 2.5, -1.9}) {
      const double speed = 345.6;
      const Eigen::Vector3d v = speed * Eigen::Vector3d(std::cos(alpha), std::sin(alpha) * std::cos(phi),
                                                        std::sin(alpha) * std::sin(phi));
      const Incidence a = incidence(alpha), b = incidence(v, v.norm());
      INFO("alpha " << alpha << " phi " << phi);
      CHECK(std::abs(b.sin - a.sin) < 1e-15);
      CHECK(std::abs(b.cos - a.cos) < 1e-15);
      CHECK(std::abs(b.cos_half - a.cos_half) < 1e-15);
      // Tail-first alike (the zero-lift drag switches there).
      if (std::abs(alpha - kPi / 2) > 1e-12) {
        const AeroCoefficients ca = aero_coefficients(core, a, 0.8, 3e4, false, kBarrowman, 15.0);
        const AeroCoefficients cb = aero_coefficients(core, b, 0.8, 3e4, false, kBarrowman, 15.0);
        CHECK(ca.tail_first == cb.tail_first);
        CHECK(cb.normal == Approx(ca.normal).epsilon(1e-13).margin(1e-15));
        CHECK(cb.axial == Approx(ca.axial).epsilon(1e-13).margin(1e-15));
      }
    }
  // At rest: alpha_t = 0.
  const Incidence rest = incidence(Eigen::Vector3d::Zero(), 0.0);
  CHECK(rest.sin == 0.0);
  CHECK(rest.cos == 1.0);
  CHECK(rest.cos_half == 1.0);
}
