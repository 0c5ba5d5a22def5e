#include "aero/normal_force.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fp::aero {
namespace {

// Jorgensen NASA TR R-474 Fig. 2, eta vs L/d, read off the digitised curve (AeroSandbox
// studies/JorgensenEtaFitting/fineness-vs-eta.csv, rounded to 3 digits).
constexpr std::array<double, 9> kEtaFineness = {1.5,  2.5,  5.0,  10.0, 15.0,
                                                20.0, 25.0, 30.0, 40.0};
constexpr std::array<double, 9> kEta = {0.558, 0.580, 0.625, 0.682, 0.724, 0.752, 0.776, 0.792,
                                        0.814};

}  // namespace

double crossflow_eta(double fineness_ratio) noexcept {
  if (!(fineness_ratio > kEtaFineness.front())) return kEta.front();
  if (fineness_ratio >= kEtaFineness.back()) return kEta.back();
  std::size_t i = 1;
  while (kEtaFineness[i] < fineness_ratio) ++i;
  const double t =
      (fineness_ratio - kEtaFineness[i - 1]) / (kEtaFineness[i] - kEtaFineness[i - 1]);
  return kEta[i - 1] + t * (kEta[i] - kEta[i - 1]);
}

BodyAerodynamics::BodyAerodynamics(const BodyGeometry& geometry, double crossflow_drag)
    : geometry_(geometry),
      barrowman_(fp::aero::barrowman(geometry)),
      eta_(crossflow_eta(geometry.fineness_ratio())),
      crossflow_drag_(crossflow_drag) {
  if (!(std::isfinite(crossflow_drag) && crossflow_drag > 0.0)) {
    throw std::invalid_argument(
        "aero::BodyAerodynamics: crossflow drag coefficient must be finite and > 0 (got " +
        std::to_string(crossflow_drag) + ")");
  }
}

Incidence incidence(double total_alpha) noexcept {
  Incidence i;
  const double angle = std::fmin(std::fmax(total_alpha, 0.0), std::numbers::pi);
  i.sin = std::sin(angle);
  i.cos = std::cos(angle);
  i.cos_half = std::cos(0.5 * angle);
  return i;
}

Incidence incidence(const Eigen::Vector3d& air_velocity_b, double airspeed) noexcept {
  Incidence i;
  if (!(airspeed > 0.0)) return i;
  const Eigen::Vector3d& v = air_velocity_b;
  i.cos = std::clamp(v.x() / airspeed, -1.0, 1.0);
  i.sin = std::fmin(std::sqrt(v.y() * v.y() + v.z() * v.z()) / airspeed, 1.0);
  // (1 + cos)^2 + sin^2 = 4 cos^2(alpha_t / 2).
  i.cos_half = 0.5 * std::sqrt((1.0 + i.cos) * (1.0 + i.cos) + i.sin * i.sin);
  return i;
}

AeroCoefficients aero_coefficients(const BodyAerodynamics& body, double total_alpha,
                                   double mach, double dynamic_pressure, bool powered,
                                   const CpOption& cp, double cm_station) noexcept {
  return aero_coefficients(body, incidence(total_alpha), mach, dynamic_pressure, powered, cp, cm_station);
}

AeroCoefficients aero_coefficients(const BodyAerodynamics& body, const Incidence& incidence,
                                   double mach, double dynamic_pressure, bool powered,
                                   const CpOption& cp, double cm_station) noexcept {
  const BodyGeometry& g = body.geometry();
  const double sa = incidence.sin, ca = incidence.cos;

  AeroCoefficients c;
  // Jorgensen Eq. 1: potential and viscous-crossflow normal force.
  c.normal_potential = body.barrowman().total.cn_alpha * sa * ca * incidence.cos_half;
  c.normal_viscous =
      body.eta() * body.crossflow_drag() * (g.planform_area() / g.reference_area()) * sa * sa;
  c.normal = c.normal_potential + c.normal_viscous;

  // Axial force: C_D0 cos^2(alpha), nose-first or tail-first zero-lift drag.
  c.tail_first = ca < 0.0;  // alpha_t > 90 deg
  c.zero_lift = c.tail_first ? tail_first_drag(g, mach, dynamic_pressure)
                             : zero_lift_drag(g, mach, dynamic_pressure, powered);
  c.axial = (c.tail_first ? -1.0 : 1.0) * c.zero_lift.total() * ca * ca;

  if (cp.method == CpMethod::one_calibre) {
    const double calibre = cp.calibre > 0.0 ? cp.calibre : g.reference_diameter();
    c.potential_station = cm_station + calibre;
    c.viscous_station = c.potential_station;
  } else {
    c.potential_station = body.barrowman().total.station;
    c.viscous_station = g.planform_centroid_station();
  }
  if (std::fabs(c.normal) >= 1e-12) {
    c.cp_station =
        (c.normal_potential * c.potential_station + c.normal_viscous * c.viscous_station) /
        c.normal;
  } else if (!c.tail_first) {
    c.cp_station = c.potential_station;  // limit alpha -> 0: both parts ~ alpha, alpha^2
  } else {
    // Limit alpha -> pi: potential ~ -CN_alpha eps^2/2, viscous ~ k eps^2 (eps = pi - alpha).
    const double pot = -0.5 * body.barrowman().total.cn_alpha;
    const double visc =
        body.eta() * body.crossflow_drag() * g.planform_area() / g.reference_area();
    c.cp_station = std::fabs(pot + visc) > 1e-12
                       ? (pot * c.potential_station + visc * c.viscous_station) / (pot + visc)
                       : c.viscous_station;
  }
  return c;
}

}  // namespace fp::aero
