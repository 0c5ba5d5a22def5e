#pragma once
/// Value types of the mass-properties library and the two pieces of calculus every primitive
/// shares: the chain rule from propellant mass to time, and the conversion of mass moments about
/// a reference point into mass, centre of mass and inertia about the centre of mass with their
/// time derivatives (thesis "Inertia Model", Eqs. 3-61, 3-66, 3-85..3-91, 3-96, 3-101, 3-106;
/// Appendix B "Instantaneous center of mass of the rocket").
///
/// Conventions (DESIGN.md section 1): body frame B, X towards the nose; positions in B relative
/// to the core's nose tip, so a point at station s (m aft of the nose tip) has x = -s. Inertia
/// tensors are the full tensor I = integral of (|r|^2 1 - r r^T) dm, so the off-diagonal
/// element I(0,1) is -integral(x y dm) (the negative of the product of inertia). SI units.
#include <Eigen/Core>

namespace fp::mass {

/// Mass, centre of mass and inertia tensor of a rigid body.
struct MassProperties {
  double mass = 0.0;                                       ///< kg
  Eigen::Vector3d cm = Eigen::Vector3d::Zero();            ///< m, B, from the core nose tip
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< kg m^2, about cm, B axes
};

/// Derivatives of a primitive's MassProperties with respect to its propellant mass m_p (kg).
/// The mass is affine in m_p for every primitive (d2 mass / dm_p^2 = 0).
struct PropellantSensitivity {
  double dmass = 0.0;                                      ///< d mass / d m_p (1 or 0)
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();           ///< d cm / d m_p, m/kg
  Eigen::Vector3d d2cm = Eigen::Vector3d::Zero();          ///< d2 cm / d m_p^2, m/kg^2
  Eigen::Matrix3d dinertia = Eigen::Matrix3d::Zero();      ///< d I_cm / d m_p, m^2
};

/// A primitive evaluated at one propellant mass: its properties and their m_p-derivatives.
struct PrimitiveEvaluation {
  MassProperties value;
  PropellantSensitivity sensitivity;
};

/// State of one propellant load ("tank"), as integrated by the equations of motion.
struct PropellantState {
  double mass = 0.0;       ///< kg, propellant remaining m_p
  double rate = 0.0;       ///< kg/s, dm_p/dt (negative while burning)
  double rate_rate = 0.0;  ///< kg/s^2, d2m_p/dt2 (zero for a constant mass flow)
};

/// Mass moments about the origin of some frame and their time derivatives. Additive over the
/// parts of a body, and transformed by a rigid placement without reference to the centre of
/// mass; this is what an Assembly sums.
struct MassMoments {
  double mass = 0.0;                                       ///< kg
  double mass_rate = 0.0;                                  ///< kg/s
  double mass_accel = 0.0;                                 ///< kg/s^2
  Eigen::Vector3d first = Eigen::Vector3d::Zero();         ///< kg m: integral of r dm
  Eigen::Vector3d first_rate = Eigen::Vector3d::Zero();    ///< kg m/s
  Eigen::Vector3d first_accel = Eigen::Vector3d::Zero();   ///< kg m/s^2
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< kg m^2 about the origin
  Eigen::Matrix3d inertia_rate = Eigen::Matrix3d::Zero();  ///< kg m^2/s

  MassMoments& operator+=(const MassMoments& o);
};

/// Instantaneous mass properties of a vehicle and their time derivatives, in B relative to the
/// core nose tip. Rates are those of a body whose mass distribution changes only through its
/// propellant states (no rigid motion of parts relative to B).
struct MassState {
  double mass = 0.0;                                       ///< kg
  double mass_rate = 0.0;                                  ///< kg/s (negative while burning)
  Eigen::Vector3d cm = Eigen::Vector3d::Zero();            ///< m, r_c
  Eigen::Vector3d cm_rate = Eigen::Vector3d::Zero();       ///< m/s, dr_c/dt in B
  Eigen::Vector3d cm_accel = Eigen::Vector3d::Zero();      ///< m/s^2, d2r_c/dt2 in B
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< kg m^2, about r_c, B axes
  Eigen::Matrix3d inertia_rate = Eigen::Matrix3d::Zero();  ///< kg m^2/s, d/dt of the above
};

/// Parallel-axis term m (|d|^2 1 - d d^T) (kg m^2) of a mass m (kg) whose centre of mass is at d
/// (m) from the reference point: I_ref = I_cm + point_mass_inertia(m, d) (thesis Eq. 3-61).
Eigen::Matrix3d point_mass_inertia(double mass, const Eigen::Vector3d& d);
/// P(d) = |d|^2 1 - d d^T (m^2): point_mass_inertia(m, d) = m P(d), for a d fixed once.
Eigen::Matrix3d parallel_axis_tensor(const Eigen::Vector3d& d);

/// Moments about the frame origin of a body with no propellant (all rates zero).
MassMoments moments(const MassProperties& p);

/// The chain rule, in one place: moments about the frame origin of a primitive evaluated at
/// m_p = state.mass, and their time derivatives for dm_p/dt = state.rate and
/// d2m_p/dt2 = state.rate_rate. With q = m c and J = I + m (|c|^2 1 - c c^T):
/// q' = m' c + m c', q'' = 2 m' c' + m c'', J' = I' + m' P(c) + m dP(c)[c'];
/// qdot = q' mdot, qddot = q'' mdot^2 + q' mddot, Jdot = J' mdot.
MassMoments moments(const PrimitiveEvaluation& e, const PropellantState& state);

/// Mass, centre of mass and inertia about it, with rates, from moments about the core nose tip:
/// r_c = q / m; dr_c/dt = (qdot - mdot r_c) / m; d2r_c/dt2 = (qddot - mddot r_c - 2 mdot
/// dr_c/dt) / m; I_c = J - m P(r_c) (thesis Eq. 3-91 read backwards); dI_c/dt = Jdot - mdot
/// P(r_c) - m dP(r_c)[dr_c/dt]. Throws std::domain_error if the mass is not positive.
MassState mass_state(const MassMoments& m);

}  // namespace fp::mass
