#pragma once
/// Conic (two-body) state extrapolation with the universal variable chi (Battin 1987 sect. 4.5;
/// Vallado 2013 Algorithm 8): one formulation for ellipses, parabolas and hyperbolas, used by the
/// powered-flight guidance to predict gravity's share of a burn. Allocates nothing.
#include <Eigen/Core>

namespace fp::guidance {

struct ConicState {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< m/s
  bool converged = false;                       ///< Kepler's equation solved to tolerance
};

/// The state dt seconds after (r, v) on the conic about a point mass mu (m^3/s^2). dt may be
/// negative. converged is false (and the state the last iterate) if Newton's method on the
/// universal Kepler equation did not converge in 50 iterations.
ConicState propagate_conic(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double dt, double mu);

/// Stumpff functions C(z) = (1 - cos sqrt z) / z and S(z) = (sqrt z - sin sqrt z) / sqrt(z)^3,
/// continued to z <= 0 (hyperbolic) and by their series near 0.
double stumpff_c(double z);
double stumpff_s(double z);

}  // namespace fp::guidance
