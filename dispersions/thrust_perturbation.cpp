#include "dispersions/thrust_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fp::dispersions {

propulsion::ThrustCurve perturbed(const propulsion::ThrustCurve& nominal, const ThrustPerturbation& p) {
  if (!(std::isfinite(p.scale) && p.scale > 0.0))
    throw std::invalid_argument("thrust scale must be finite and > 0, got " + std::to_string(p.scale));
  if (!(std::isfinite(p.stretch) && p.stretch > 0.0))
    throw std::invalid_argument("burn-time stretch must be finite and > 0, got " + std::to_string(p.stretch));
  std::vector<double> time;
  for (double t : nominal.knots()) time.push_back(t * p.stretch);
  const double start = time.front(), end = time.back();
  for (std::size_t k = 0; k < p.noise.values.size(); ++k) {
    const double t = static_cast<double>(k) * p.noise.dt;
    if (t > start && t < end) time.push_back(t);
  }
  std::sort(time.begin(), time.end());
  // Drop noise points that fall within a microsecond of a knot (they would make a needless sliver).
  std::vector<double> knots;
  for (double t : time)
    if (knots.empty() || t - knots.back() > 1e-6) knots.push_back(t);
    else if (t == end) knots.back() = end;
  std::vector<double> thrust;
  thrust.reserve(knots.size());
  for (double t : knots) {
    // The nominal curve evaluated on its own knots: the end knot maps exactly onto its end time.
    const double tn = t == end ? nominal.end_time() : t == start ? nominal.knots().front() : p.nominal_time(t);
    thrust.push_back(std::max(0.0, p.thrust_factor(t) * nominal(tn)));
  }
  return propulsion::ThrustCurve(std::move(knots), std::move(thrust));
}

}  // namespace fp::dispersions
