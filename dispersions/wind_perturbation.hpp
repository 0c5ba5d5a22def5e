#pragma once
/// \file
/// Perturbation of the wind profile of a mission: the nominal profile scaled and turned, plus
/// an additive, altitude-correlated noise on each horizontal component (a Gauss-Markov process
/// in altitude, e.g. sigma 3 m/s over a 2 km correlation length), faded to zero at a top
/// altitude so the upper atmosphere keeps the nominal wind.
#include <vector>

#include "dispersions/noise_profile.hpp"
#include "mission/mission_spec.hpp"

namespace fp::dispersions {

struct WindPerturbation {
  double scale = 1.0;     ///< multiplies the nominal wind speed (>= 0)
  double rotation = 0.0;  ///< rad: turns the nominal wind's direction from north towards east
  NoiseProfile east, north;  ///< m/s added, on the altitude axis (NoiseProfile::dt is a step in m)
  double top = 0.0;          ///< m: the noise is zero from this altitude up
};

/// The perturbed profile: rows at the nominal altitudes and at the noise grid points below
/// `top`, plus a row at `top`; linear between rows, as the engine's WindProfile interpolates.
/// An unperturbed call (scale 1, rotation 0, no noise) returns the nominal rows.
std::vector<mission::WindPoint> perturbed(const std::vector<mission::WindPoint>& nominal, const WindPerturbation& p);

}  // namespace fp::dispersions
