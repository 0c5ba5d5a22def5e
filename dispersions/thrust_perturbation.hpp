#pragma once
/// \file
/// Perturbation of a nominal thrust history: a scale factor, a burn-time stretch and a
/// time-correlated relative noise profile.
///
/// With F(t) the nominal thrust at time t from ignition and T the nominal burn time, the
/// perturbed engine delivers
///   F'(t) = scale * (1 + noise.at(t)) * F(t / stretch),   burn time T' = stretch * T.
/// The stretch alone changes the total impulse by the factor `stretch`; an impulse-preserving
/// stretch is obtained by dispersing scale = 1 / stretch, a choice left to the campaign. The
/// noise is relative (dimensionless), e.g. a GaussMarkov profile with sigma = 0.005 for 0.5 %.
/// The propellant loaded is not changed: the mass flow follows the thrust (F / (g0 Isp)), so an
/// engine that burns more than it carries cuts off at depletion.
#include "dispersions/noise_profile.hpp"
#include "propulsion/motor.hpp"

namespace fp::dispersions {

struct ThrustPerturbation {
  double scale = 1.0;    ///< thrust multiplier (> 0)
  double stretch = 1.0;  ///< burn-time multiplier (> 0)
  NoiseProfile noise;    ///< relative thrust noise on the perturbed time axis

  /// Time on the nominal profile corresponding to perturbed time t [s].
  double nominal_time(double t) const { return t / stretch; }

  /// Multiplier of the nominal thrust at perturbed time t [s]: scale * (1 + noise.at(t)).
  double thrust_factor(double t) const { return scale * (1.0 + noise.at(t)); }
};

/// The perturbed curve, piecewise linear through the stretched knots of `nominal` and the noise
/// grid points inside the burn; exact (F' above) at every knot. Thrust is clamped at 0 where the
/// noise would make it negative.
/// \throws std::invalid_argument for scale or stretch not finite and > 0.
propulsion::ThrustCurve perturbed(const propulsion::ThrustCurve& nominal, const ThrustPerturbation& p);

}  // namespace fp::dispersions
