#pragma once
/// The mass moments of a propellant load as polynomials of its propellant mass m_p.
///
/// Every propellant model of propellant.hpp is a polynomial in m_p: the mass is m_p, the first
/// moment m_p r_c(m_p) and the second moment about the frame origin I_c(m_p) + m_p P(r_c(m_p)),
/// of degree 1 (uniform-density liquid), 2 (solid grain: r_i^2 is affine in m_p) or 3 (settled
/// liquid: its CM is affine in m_p). A rigid placement is linear in the moments, so the placed
/// loads of an assembly, and their sum over the primitives one tank drives, stay cubics in that
/// tank's m_p. Evaluating the cubics is the model itself, not an approximation; what it saves at
/// every derivative is forming each primitive's CM, tensor and sensitivities and placing them.
#include <array>
#include <cstddef>

#include "mass/mass_properties.hpp"
#include "mass/propellant.hpp"

namespace fp::mass {

struct MomentPolynomial {
  static constexpr int kTerms = 4;  ///< coefficients of m_p^0 .. m_p^3
  std::size_t tank = 0;             ///< the PropellantState that drives it
  std::array<double, kTerms> mass{};
  std::array<Eigen::Vector3d, kTerms> first;   ///< kg m / kg^k
  std::array<Eigen::Matrix3d, kTerms> inertia;  ///< kg m^2 / kg^k, about the frame origin

  MomentPolynomial();
  /// Coefficient k as MassMoments (mass, first, inertia; rates zero), and back.
  MassMoments coefficient(int k) const;
  void set_coefficient(int k, const MassMoments& m);
  /// Adds the coefficients of another polynomial of the same tank.
  MomentPolynomial& operator+=(const MomentPolynomial& o);
  /// Adds the moments at the tank's state and their time derivatives to `total` (chain rule:
  /// d/dt = m_p' d/dm_p, d2/dt2 = m_p'^2 d2/dm_p2 + m_p'' d/dm_p, as mass::moments does).
  void add_to(MassMoments& total, const PropellantState& s) const;
};

/// The primitive's moments about its parent frame's origin, coefficient by coefficient equal to
/// mass::moments(p.evaluate(m_p), s) expanded in m_p.
MomentPolynomial moment_polynomial(const LiquidPropellant& p);
MomentPolynomial moment_polynomial(const SolidGrain& g);

}  // namespace fp::mass
