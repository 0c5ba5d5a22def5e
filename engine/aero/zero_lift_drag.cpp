#include "aero/zero_lift_drag.hpp"

#include <algorithm>
#include <cmath>

namespace fp::aero {
namespace {

// Jerger's turbulent-friction factor [M/(q L)]^0.2 with q in psf and L in ft (thesis lines
// 3599-3611); 0 where it is undefined (no flow).
double jerger_factor(double mach, double dynamic_pressure, double length) noexcept {
  if (!(mach > 0.0) || !(dynamic_pressure > 0.0)) return 0.0;
  const double q_psf = dynamic_pressure / kPascalPerPsf;
  const double l_ft = length / kMetrePerFoot;
  return std::pow(mach / (q_psf * l_ft), 0.2);
}

// Transonic onset of a wave-drag term (beyond the thesis, whose wave drag jumps from 0 at M = 1):
// the M = 1 value is faded in over [kTransonicStart, 1] with a smoothstep, so the drag is
// continuous. A jump in drag at a Mach number makes a decelerating body chatter across it
// (each crossing changes the sign of the Mach rate), which no stepper can pass.
constexpr double kTransonicStart = 0.8;
double transonic_fade(double mach) noexcept {
  if (mach >= 1.0) return 1.0;
  if (mach <= kTransonicStart) return 0.0;
  const double s = (mach - kTransonicStart) / (1.0 - kTransonicStart);
  return s * s * (3.0 - 2.0 * s);
}

// Friction and fin terms shared by the nose-first and tail-first cases.
void add_friction_and_fins(const BodyGeometry& body, double mach, double q,
                           ZeroLiftDrag& out) noexcept {
  // Thesis: C_D0,friction = 0.053 (L/d) [M/(q L)]^0.2.
  out.body_friction = 0.053 * body.fineness_ratio() * jerger_factor(mach, q, body.length());
  if (!body.has_fins()) return;
  const FinSet& f = body.fins();
  const double s_ref = body.reference_area();
  // Fleeman surface friction: n 0.0133 [M/(q c_mac)]^0.2 (2 A_fin / S_ref).
  out.fin_friction = f.count * 0.0133 *
                     jerger_factor(mach, q, body.fin_mean_aerodynamic_chord()) *
                     (2.0 * body.fin_area() / s_ref);
  // Fleeman leading-edge wave drag, blunt edge (sin^2 delta_LE = 1), for M_LE > 1.
  const double cos_sweep = body.cos_fin_leading_edge_sweep();
  const double m_le = mach * cos_sweep;
  if (m_le > kTransonicStart && f.thickness > 0.0) {
    out.fin_wave = transonic_fade(m_le) * f.count * stagnation_pressure_coefficient(std::max(m_le, 1.0)) *
                   cos_sweep * f.thickness * f.span / s_ref;
  }
}

}  // namespace

double stagnation_pressure_coefficient(double mach) noexcept {
  constexpr double g = kGammaAir;
  const double m2 = mach * mach;
  if (!(mach > 1e-8)) return 1.0;  // limit; the next term, M^2/4, is below 1e-16
  double p0_over_p_minus_1 = 0.0;
  if (mach <= 1.0) {
    // Isentropic; expm1/log1p keep full precision at small M.
    p0_over_p_minus_1 = std::expm1(g / (g - 1.0) * std::log1p(0.5 * (g - 1.0) * m2));
  } else {
    // Rayleigh pitot formula.
    p0_over_p_minus_1 = std::pow(0.5 * (g + 1.0) * m2, g / (g - 1.0)) *
                            std::pow((g + 1.0) / (2.0 * g * m2 - (g - 1.0)), 1.0 / (g - 1.0)) -
                        1.0;
  }
  return 2.0 / (g * m2) * p0_over_p_minus_1;
}

ZeroLiftDrag zero_lift_drag(const BodyGeometry& body, double mach, double dynamic_pressure,
                            bool powered) noexcept {
  ZeroLiftDrag out;
  const double m = mach > 0.0 ? mach : 0.0;
  const double s_ref = body.reference_area();

  // Wave drag, thesis lines 3541-3557 (Bonney) for M >= 1, faded in below M = 1.
  if (m > kTransonicStart) {
    const double ms = std::max(m, 1.0);
    out.wave = transonic_fade(m) * (1.59 + 1.83 / (ms * ms)) * body.nose_wave_factor();
  }

  // Base drag, thesis lines 3559-3589: 0.25/M (M > 1), 0.12 + 0.13 M^2 (M <= 1), times
  // (1 - A_e/S_ref) when powered; here on the base area (A_base - A_e)/S_ref.
  const double law = m > 1.0 ? 0.25 / m : 0.12 + 0.13 * m * m;
  const double base_area = powered ? body.base_area() - body.nozzle_exit_area()
                                   : body.base_area();
  out.base = law * base_area / s_ref;

  add_friction_and_fins(body, m, dynamic_pressure, out);
  return out;
}

ZeroLiftDrag tail_first_drag(const BodyGeometry& body, double mach,
                             double dynamic_pressure) noexcept {
  ZeroLiftDrag out;
  const double m = mach > 0.0 ? mach : 0.0;
  out.wave = 0.8 * stagnation_pressure_coefficient(m) * body.base_area() /
             body.reference_area();
  out.base = 0.0;
  add_friction_and_fins(body, m, dynamic_pressure, out);
  return out;
}

std::array<double, 4> drag_mach_breakpoints(const BodyGeometry& body) noexcept {
  double fin = 1.0;
  if (body.has_fins() && body.fins().thickness > 0.0) {
    fin = 1.0 / body.cos_fin_leading_edge_sweep();
  }
  return {kTransonicStart, 1.0, kTransonicStart * fin, fin};
}

}  // namespace fp::aero
