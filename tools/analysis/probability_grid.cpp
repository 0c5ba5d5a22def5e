#include "analysis/probability_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace fp::analysis {

double ProbabilityGrid::sum() const { return std::accumulate(probability.begin(), probability.end(), 0.0); }

ProbabilityGrid raw_probability_grid(const LatLonGrid& grid, const std::vector<GeoPoint>& impacts,
                                     const std::vector<double>& weights) {
  std::vector<double> w = detail::weights_or_ones(impacts.size(), weights);
  if (weights.empty())
    for (double& x : w) x = 1.0 / static_cast<double>(impacts.size());
  ProbabilityGrid g{grid, std::vector<double>(grid.size(), 0.0),
                    std::vector<std::uint32_t>(grid.size(), 0), std::vector<double>(grid.size(), 0.0), 0};
  std::vector<double> w2_in(grid.size(), 0.0);
  double w2_total = 0;
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    g.total_weight += w[i];
    w2_total += w[i] * w[i];
    if (const auto k = grid.index(impacts[i])) {
      g.probability[*k] += w[i];
      g.count[*k] += 1;
      w2_in[*k] += w[i] * w[i];
    }
  }
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (g.count[k] == 0) continue;
    const double q = g.probability[k] / g.total_weight;
    g.standard_error[k] = std::sqrt(w2_in[k] * (1 - q) * (1 - q) + (w2_total - w2_in[k]) * q * q);
  }
  return g;
}

ProbabilityGrid smoothed_probability_grid(const LatLonGrid& grid, const std::vector<GeoPoint>& impacts,
                                          const std::vector<double>& weights, const KdeOptions& options) {
  ProbabilityGrid g = raw_probability_grid(grid, impacts, weights);
  std::fill(g.probability.begin(), g.probability.end(), 0.0);
  std::vector<double> w = detail::weights_or_ones(impacts.size(), weights);
  if (weights.empty())
    for (double& x : w) x = 1.0 / static_cast<double>(impacts.size());
  const TangentPlane plane(mean_impact_point(impacts, w));
  const KernelDensity kde(plane.to_plane(impacts), w, options);
  const int nx = kde.nx(), ny = kde.ny();
  const auto active = [&](int i, int j) {
    return kde.node_density(i, j) > 0 || kde.node_density(i + 1, j) > 0 ||
           kde.node_density(i, j + 1) > 0 || kde.node_density(i + 1, j + 1) > 0;
  };
  std::size_t active_cells = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) active_cells += active(i, j);
  // Sub-cell count: a KDE cell's largest plane extent against a lower bound of the smallest
  // lat/lon cell side (6 335 439 m = a (1 - e^2), the smallest WGS84 radius of curvature).
  const PlanePoint d1 = kde.node_position(1, 0) - kde.node_position(0, 0);
  const PlanePoint d2 = kde.node_position(0, 1) - kde.node_position(0, 0);
  const double extent = d1.norm() + d2.norm();
  const double max_abs_lat = std::max(std::abs(grid.south), std::abs(grid.north()));
  const double smallest_side = grid.cell_size * 6335439.0 * std::max(std::cos(max_abs_lat), 1e-3);
  int s = std::clamp(static_cast<int>(std::ceil(2 * extent / smallest_side)), 1, 32);
  while (s > 1 && active_cells * static_cast<std::size_t>(s * s) > 4'000'000) --s;
  // Geodetic position of the nodes, computed once; sub-cell centres interpolate them (the map
  // is smooth on the scale of a KDE cell), longitudes unwrapped about the plane's origin.
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<GeoPoint> node(static_cast<std::size_t>(nx) * ny, GeoPoint{nan, nan});
  const auto geodetic = [&](int i, int j) -> const GeoPoint& {
    GeoPoint& p = node[static_cast<std::size_t>(j) * nx + i];
    if (std::isnan(p.latitude)) {
      p = plane.to_geodetic(kde.node_position(i, j));
      p.longitude = plane.origin().longitude +
                    std::remainder(p.longitude - plane.origin().longitude, 2 * std::numbers::pi);
    }
    return p;
  };
  const double sub_area = kde.cell_area() / (s * s);
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      if (!active(i, j)) continue;
      const double v00 = kde.node_density(i, j), v10 = kde.node_density(i + 1, j);
      const double v01 = kde.node_density(i, j + 1), v11 = kde.node_density(i + 1, j + 1);
      const GeoPoint p00 = geodetic(i, j), p10 = geodetic(i + 1, j);
      const GeoPoint p01 = geodetic(i, j + 1), p11 = geodetic(i + 1, j + 1);
      for (int b = 0; b < s; ++b) {
        const double fy = (b + 0.5) / s;
        for (int a = 0; a < s; ++a) {
          const double fx = (a + 0.5) / s;
          const auto bilinear = [&](double q00, double q10, double q01, double q11) {
            return (1 - fy) * ((1 - fx) * q00 + fx * q10) + fy * ((1 - fx) * q01 + fx * q11);
          };
          const double mass = bilinear(v00, v10, v01, v11) * sub_area;
          if (mass <= 0) continue;
          const GeoPoint c{bilinear(p00.latitude, p10.latitude, p01.latitude, p11.latitude),
                           bilinear(p00.longitude, p10.longitude, p01.longitude, p11.longitude)};
          if (const auto k = grid.index(c)) g.probability[*k] += mass;
        }
      }
    }
  }
  return g;
}

}  // namespace fp::analysis
