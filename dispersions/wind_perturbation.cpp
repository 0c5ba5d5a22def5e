#include "dispersions/wind_perturbation.hpp"

#include <algorithm>
#include <cmath>

#include "atmosphere/wind_profile.hpp"

namespace fp::dispersions {

std::vector<mission::WindPoint> perturbed(const std::vector<mission::WindPoint>& nominal, const WindPerturbation& p) {
  std::vector<atmosphere::WindPoint> rows;
  for (const auto& w : nominal) rows.push_back({w.altitude, w.east, w.north});
  const atmosphere::WindProfile base(rows);
  std::vector<double> altitudes;
  for (const auto& w : nominal) altitudes.push_back(w.altitude);
  const bool noisy = !p.east.values.empty() || !p.north.values.empty();
  if (noisy) {
    const double step = !p.east.values.empty() ? p.east.dt : p.north.dt;
    const std::size_t n = std::max(p.east.values.size(), p.north.values.size());
    for (std::size_t k = 0; k < n && static_cast<double>(k) * step < p.top; ++k)
      altitudes.push_back(static_cast<double>(k) * step);
    altitudes.push_back(p.top);
  }
  std::sort(altitudes.begin(), altitudes.end());
  altitudes.erase(std::unique(altitudes.begin(), altitudes.end()), altitudes.end());
  const double c = std::cos(p.rotation), s = std::sin(p.rotation);
  std::vector<mission::WindPoint> out;
  out.reserve(altitudes.size());
  for (double h : altitudes) {
    const atmosphere::Wind w = base.sample(h);
    mission::WindPoint q{h, p.scale * (c * w.east + s * w.north), p.scale * (-s * w.east + c * w.north)};
    if (noisy && h < p.top && h >= 0.0) {
      q.east += p.east.at(h);
      q.north += p.north.at(h);
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace fp::dispersions
