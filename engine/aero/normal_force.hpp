#pragma once

/// @file
/// Body-axis force coefficients of one body at any total angle of attack alpha_t in [0, pi]
/// (a tumbling vehicle), beyond the thesis (which had drag only, DESIGN.md section 2).
///
/// Normal force (L. H. Jorgensen, "Prediction of Static Aerodynamic Characteristics for
/// Slender Bodies Alone and with Lifting Surfaces to Very High Angles of Attack", NASA TR
/// R-474, 1977, Eq. 1; viscous crossflow after H. J. Allen and E. W. Perkins, NACA Report
/// 1048, 1951):
///   C_N = CN_alpha sin(a) cos(a) cos(a/2)  +  eta C_dc (A_p/S_ref) sin^2(a)
/// - the first term is the slender-body (potential) part, Jorgensen's (A_b/S_ref) sin 2a
///   cos(a/2) with his 2 A_b/S_ref replaced by Barrowman's CN_alpha (fins included; for the
///   body alone they are equal, Barrowman Eq. 10). Its slope at a = 0 is CN_alpha; it changes
///   sign at 90 deg (reversed for a body flying backwards) and cos(a/2) makes it vanish to
///   second order at 180 deg (a flat base leading gives a pressure force along the axis);
/// - the second term is the crossflow drag of the body planform A_p, eta(L/d) the
///   finite-length factor (Jorgensen Fig. 2), C_dc the crossflow drag coefficient of a circular
///   cylinder (default 1.2, subcritical and subsonic crossflow; no Mach dependence modelled).
/// Axial force (library model, crossflow principle: axial dynamic pressure q cos^2 a):
///   C_A = C_D0,nose-first cos^2(a) for a <= 90 deg,  -C_D0,tail-first cos^2(a) beyond,
/// so C_A(0) = C_D0 (zero_lift_drag), C_A(pi) = -tail_first_drag, continuous with zero slope
/// at 90 deg.
/// Centre of pressure: the potential part acts at the Barrowman x_cp, the viscous part at the
/// planform centroid, so the CP moves from x_cp to the centroid as alpha grows (Jorgensen's
/// moment build-up). Fins enter the potential part only.
///
/// Sign conventions (B frame, X to the nose): C_A > 0 pushes towards -X; C_N > 0 pushes
/// against the lateral component of the body's air-relative velocity (see aero_wrench).

#include <Eigen/Core>

#include "aero/barrowman.hpp"
#include "aero/body_geometry.hpp"
#include "aero/zero_lift_drag.hpp"

namespace fp::aero {

/// Jorgensen's eta, ratio of the crossflow drag of a finite cylinder to that of an infinite
/// one, vs fineness ratio L/d: linear interpolation of NASA TR R-474 Fig. 2 (digitised:
/// 0.558 at L/d = 1.5 to 0.814 at 40), held constant outside [1.5, 40].
double crossflow_eta(double fineness_ratio) noexcept;

/// Default crossflow drag coefficient of a circular cylinder (Allen and Perkins; Jorgensen).
inline constexpr double kDefaultCrossflowDrag = 1.2;

/// One body's aerodynamic model: geometry plus what is derived from it once (Barrowman CP,
/// eta). A value type; shared read-only between runs.
class BodyAerodynamics {
 public:
  /// @param crossflow_drag C_dc, finite and > 0
  /// @throws std::invalid_argument for a bad crossflow_drag
  explicit BodyAerodynamics(const BodyGeometry& geometry,
                            double crossflow_drag = kDefaultCrossflowDrag);

  const BodyGeometry& geometry() const noexcept { return geometry_; }
  const Barrowman& barrowman() const noexcept { return barrowman_; }
  double eta() const noexcept { return eta_; }
  double crossflow_drag() const noexcept { return crossflow_drag_; }

 private:
  BodyGeometry geometry_;
  Barrowman barrowman_;
  double eta_;
  double crossflow_drag_;
};

/// Body-axis coefficients at one flight condition, referred to the body's reference area.
struct AeroCoefficients {
  double axial = 0.0;              ///< C_A (+ towards -X)
  double normal = 0.0;             ///< C_N = normal_potential + normal_viscous
  double normal_potential = 0.0;   ///< slender-body part
  double normal_viscous = 0.0;     ///< crossflow part, >= 0
  double potential_station = 0.0;  ///< m, where the potential part acts
  double viscous_station = 0.0;    ///< m, where the viscous part acts
  /// m, station of the resultant normal force. Where |C_N| < 1e-12 its limit: the potential
  /// station as alpha -> 0, the eps^2-weighted mean of the two stations as alpha -> pi. The
  /// resultant is a pure couple where the two parts cancel at other angles (possible with
  /// large fins tail-first): use the two parts for moments, as aero_wrench does.
  double cp_station = 0.0;
  bool tail_first = false;  ///< alpha_t > 90 deg: zero_lift is the tail-first drag
  ZeroLiftDrag zero_lift;   ///< the zero-lift drag that scales C_A
};

/// The sine, cosine and half-angle cosine of the total angle of attack alpha_t in [0, pi] that
/// the coefficients use: formed once per flight condition and shared by every body of a
/// vehicle, which all see the same relative wind.
struct Incidence {
  double sin = 0.0, cos = 1.0, cos_half = 1.0;
};
/// From the angle (rad, clamped to [0, pi]).
Incidence incidence(double total_alpha) noexcept;
/// From the air velocity in B and its norm (m/s), without a trigonometric call: cos = u / V,
/// sin = sqrt(v^2 + w^2) / V, cos(alpha_t / 2) = |(1, 0, 0) + v_air / V| / 2, which keeps its
/// precision tail-first. At rest: alpha_t = 0.
Incidence incidence(const Eigen::Vector3d& air_velocity_b, double airspeed) noexcept;

/// Coefficients at total angle of attack alpha_t [rad, clamped to [0, pi]], Mach number,
/// dynamic pressure [Pa] and motor state.
/// @param cm_station m, the instantaneous CM station (used by CpMethod::one_calibre only:
///   both parts then act at cm_station + calibre)
AeroCoefficients aero_coefficients(const BodyAerodynamics& body, double total_alpha,
                                   double mach, double dynamic_pressure, bool powered,
                                   const CpOption& cp, double cm_station) noexcept;
/// The same at an incidence formed by incidence().
AeroCoefficients aero_coefficients(const BodyAerodynamics& body, const Incidence& incidence,
                                   double mach, double dynamic_pressure, bool powered,
                                   const CpOption& cp, double cm_station) noexcept;

}  // namespace fp::aero
