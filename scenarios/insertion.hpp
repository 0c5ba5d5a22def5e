#pragma once
/// The insertion dispersion of a campaign's nominal (no-failure) runs: how many reach orbit and
/// the mean and standard deviation of their osculating perigee, apogee and inclination.
#include <array>
#include <cstdint>

#include "scenarios/run_flight.hpp"

namespace fp::scenarios {

struct InsertionStats {
  std::uint64_t nominal = 0;   ///< runs without a failure (kind none)
  std::uint64_t in_orbit = 0;  ///< of those, the runs ending in orbit
  std::array<double, 3> mean{}, sd{};  ///< perigee, apogee (m), inclination (rad)
  /// Adds a run (failure runs are not counted).
  void add(const RunRecord& r);
  /// Adds a nominal run with its orbit (perigee, apogee m, inclination rad; NaN: not in orbit).
  void add_nominal(const std::array<double, 3>& orbit);
  /// Turns the sums into means and standard deviations (n - 1).
  void finish();

 private:
  std::array<double, 3> sum_{}, sum2_{};
};

}  // namespace fp::scenarios
