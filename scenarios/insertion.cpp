#include "scenarios/insertion.hpp"

#include <algorithm>
#include <cmath>

namespace fp::scenarios {

void InsertionStats::add(const RunRecord& r) {
  if (r.failure.kind == vehicle::Failure::Kind::none) add_nominal(r.orbit);
}

void InsertionStats::add_nominal(const std::array<double, 3>& orbit) {
  ++nominal;
  if (!std::isfinite(orbit[0])) return;
  ++in_orbit;
  for (std::size_t k = 0; k < 3; ++k) {
    // Shifted by the first orbit's value: the sums of squares keep their precision.
    if (in_orbit == 1) mean[k] = orbit[k];
    const double d = orbit[k] - mean[k];
    sum_[k] += d;
    sum2_[k] += d * d;
  }
}

void InsertionStats::finish() {
  const double n = static_cast<double>(in_orbit);
  for (std::size_t k = 0; k < 3; ++k) {
    const double shift = mean[k];
    mean[k] = in_orbit ? shift + sum_[k] / n : NAN;
    sd[k] = in_orbit > 1 ? std::sqrt(std::max(0.0, (sum2_[k] - sum_[k] * sum_[k] / n) / (n - 1))) : NAN;
  }
}

}  // namespace fp::scenarios
