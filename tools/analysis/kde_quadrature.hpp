#pragma once
/// \file
/// The quadrature that carries a KernelDensity's tangent-plane grid onto a lat/lon grid: the
/// bilinear density of each KDE grid cell is integrated by the midpoint rule on s x s sub-cells
/// (exact for a bilinear function), each sub-cell assigned to the lat/lon cell of its centre,
/// with s chosen so that a sub-cell is at most half the smallest lat/lon cell (up to 32, and
/// 4e6 sub-cells in all; past that, cells much smaller than the KDE grid alias). The smoothed
/// probability grid sums the density over it; the smoothed casualties of one impact use it
/// backwards, through KernelDensity::sample_integrals.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "analysis/geo.hpp"
#include "analysis/kernel_density.hpp"
#include "analysis/lat_lon_grid.hpp"

namespace fp::analysis {

/// Calls visit(i, j, fx, fy, area, cell, centre) for every sub-cell of every KDE grid cell (i, j)
/// that carries density, whose centre lies in `grid` cell `cell`: (fx, fy) in (0, 1) the centre's
/// place in the KDE cell, `area` its plane area (m^2), `centre` its geodetic position. The
/// sub-cell's density is the bilinear
/// (1-fy)((1-fx) D(i,j) + fx D(i+1,j)) + fy((1-fx) D(i,j+1) + fx D(i+1,j+1)).
/// Sub-cells are at most half a cell of `grid`, or of `finest_cell` (rad) when it is smaller
/// (finer data read inside the grid's cells, such as a fine population layer). With `matters`,
/// a KDE cell is left out when matters(south, west, north, east) is false for the box of its
/// corners (which holds its sub-cells' centres: bilinear in latitude and longitude): a caller
/// that does nothing where, say, no one lives skips the cell whole, with the same result.
template <class Visit, class Matters = std::nullptr_t>
void for_each_kde_subcell(const KernelDensity& kde, const TangentPlane& plane, const LatLonGrid& grid, Visit&& visit,
                          double finest_cell = 0, Matters matters = nullptr) {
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
  const double cell = finest_cell > 0 ? std::min(finest_cell, grid.cell_size) : grid.cell_size;
  const double smallest_side = cell * 6335439.0 * std::max(std::cos(max_abs_lat), 1e-3);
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
      const GeoPoint p00 = geodetic(i, j), p10 = geodetic(i + 1, j);
      const GeoPoint p01 = geodetic(i, j + 1), p11 = geodetic(i + 1, j + 1);
      if constexpr (!std::is_same_v<Matters, std::nullptr_t>) {
        if (!matters(std::min({p00.latitude, p10.latitude, p01.latitude, p11.latitude}),
                     std::min({p00.longitude, p10.longitude, p01.longitude, p11.longitude}),
                     std::max({p00.latitude, p10.latitude, p01.latitude, p11.latitude}),
                     std::max({p00.longitude, p10.longitude, p01.longitude, p11.longitude})))
          continue;
      }
      for (int b = 0; b < s; ++b) {
        const double fy = (b + 0.5) / s;
        for (int a = 0; a < s; ++a) {
          const double fx = (a + 0.5) / s;
          const auto bilinear = [&](double q00, double q10, double q01, double q11) {
            return (1 - fy) * ((1 - fx) * q00 + fx * q10) + fy * ((1 - fx) * q01 + fx * q11);
          };
          const GeoPoint c{bilinear(p00.latitude, p10.latitude, p01.latitude, p11.latitude),
                           bilinear(p00.longitude, p10.longitude, p01.longitude, p11.longitude)};
          if (const auto k = grid.index(c)) visit(i, j, fx, fy, sub_area, *k, c);
        }
      }
    }
  }
}

}  // namespace fp::analysis
