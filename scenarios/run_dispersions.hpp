#pragma once
/// The dispersions of a campaign and the mission of one run: the base mission with every
/// dispersed value drawn from the run's own streams (a pure function of (seed, run)).
///
/// Three kinds, each recorded as columns of the runs table:
/// - a distribution on any numeric key of the base mission file, addressed by its key path, in
///   the file's own units (`vehicle.elements[first_stage].motor.isp`, relative +-0.5 %);
/// - a thrust-profile perturbation of a motor: scale, burn-time stretch, Gauss-Markov noise;
/// - a wind-profile perturbation: scale, rotation, altitude-correlated noise.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dispersions/dispersion.hpp"
#include "dispersions/noise_profile.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::scenarios {

/// A numeric key of the base mission file with its nominal value there.
struct KeyDispersion {
  dispersions::Dispersion dispersion;  ///< key_path canonical (list items by index)
  double nominal = 0.0;                ///< in the file's units
};

/// The thrust of one motor (dispersions::ThrustPerturbation).
struct ThrustDispersion {
  std::string motor;  ///< motor name
  int motor_index = 0;
  std::optional<dispersions::Distribution> scale;    ///< the draw is the factor (e.g. normal(1, 0.01))
  std::optional<dispersions::Distribution> stretch;  ///< the draw is the factor
  dispersions::GaussMarkov noise;                    ///< relative; sigma 0: none
};

/// The wind profile (dispersions::WindPerturbation).
struct WindDispersion {
  std::optional<dispersions::Distribution> scale;     ///< the draw is the factor
  std::optional<dispersions::Distribution> rotation;  ///< rad
  double sigma = 0.0;                ///< m/s, per horizontal component; 0: no noise
  double correlation_length = 2000;  ///< m
  double step = 500;                 ///< m between profile rows
  double top = 20000;                ///< m: no noise above
};

/// Correlated draws (a Gaussian copula): each column of the group takes its word from its own
/// stream as usual, turned into a normal score z = Phi^-1(u); the scores are mixed by the
/// Cholesky factor L of the group's correlation matrix R (z' = L z) and each column is drawn by
/// its own inverse CDF at Phi(z'). Every marginal keeps its distribution; the normal scores have
/// correlation R (for normal marginals, the values themselves). The first column of a group is
/// drawn exactly as without the group.
struct CorrelationGroup {
  std::vector<std::size_t> columns;  ///< indices into DispersionSet::columns()
  std::vector<double> cholesky;      ///< lower triangle of L, n x n row-major
};

/// The group of `columns` with correlation matrix `matrix` (n x n). Throws std::invalid_argument
/// if the matrix is not n x n, not symmetric, has a diagonal other than 1 or an entry outside
/// [-1, 1], or is not positive definite (naming the leading minor that fails).
CorrelationGroup correlation_group(std::vector<std::size_t> columns, const std::vector<std::vector<double>>& matrix);

/// Values for numeric keys of the base mission -> the validated mission, or ConfigError-like
/// std::exception for a value the mission does not accept. Provided by the config layer.
using MissionRebuilder = std::function<vehicle::LaunchSpec(const std::vector<std::pair<std::string, double>>&)>;

struct DispersionSet {
  std::vector<KeyDispersion> keys;
  std::vector<ThrustDispersion> thrust;
  std::optional<WindDispersion> wind;
  std::vector<CorrelationGroup> correlations;  ///< disjoint groups of columns
  MissionRebuilder rebuild;  ///< required if keys is not empty

  bool empty() const { return keys.empty() && thrust.empty() && !wind; }
  /// Names of the recorded values, in order: the key paths, then thrust.<motor>.scale/.stretch,
  /// then wind.scale and wind.rotation (rad).
  std::vector<std::string> columns() const;
};

struct DispersedMission {
  vehicle::LaunchSpec spec;
  std::vector<double> values;  ///< the applied values, in DispersionSet::columns() order
};

/// The values run `run` applies, in columns() order: a pure function of (seed, run) that does
/// not throw, so a run whose values the mission refuses still records what it drew.
std::vector<double> draw_values(const DispersionSet& set, std::uint64_t seed, std::uint64_t run);

/// The mission with `values` (from draw_values) applied; the noise profiles come from the run's
/// own streams. Throws what `rebuild` throws, or std::invalid_argument for a thrust or wind
/// value out of its domain (a non-positive factor).
vehicle::LaunchSpec dispersed_mission(const DispersionSet& set, const vehicle::LaunchSpec& nominal,
                                      const std::vector<double>& values, std::uint64_t seed, std::uint64_t run);

/// Both: the mission of run `run` and its values.
DispersedMission disperse(const DispersionSet& set, const vehicle::LaunchSpec& nominal, std::uint64_t seed,
                          std::uint64_t run);

}  // namespace fp::scenarios
