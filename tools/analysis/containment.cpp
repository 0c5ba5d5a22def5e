#include "analysis/containment.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace fp::analysis {

double ContainmentRegion::area() const {
  double a = 0;
  for (const auto& r : rings) a += ring_area(r);
  return a;
}

double density_threshold(const KernelDensity& kde, double fraction) {
  if (!(fraction > 0 && fraction <= 1)) throw std::invalid_argument("density_threshold: fraction must be in (0, 1]");
  const auto f = kde.leave_one_out_densities();
  const auto& w = kde.weights();
  std::vector<std::size_t> order(f.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] > f[b]; });
  const double target = fraction * kde.total_weight();
  double held = 0;
  for (std::size_t k : order) {
    held += w[k];
    // A relative slack so that p = 1 or a sum that lands exactly on p W is not missed by rounding.
    if (held >= target * (1 - 1e-12)) return std::max(f[k], std::numeric_limits<double>::min());
  }
  return std::numeric_limits<double>::min();
}

std::vector<Ring> level_rings(const KernelDensity& kde, double threshold) {
  const int nx = kde.nx(), ny = kde.ny();
  if (nx < 2 || ny < 2) return {};
  // Edge ids: horizontal edge (i, j)-(i+1, j) is j (nx-1) + i; vertical (i, j)-(i, j+1) follows.
  const auto horizontal = [&](int i, int j) { return j * (nx - 1) + i; };
  const auto vertical = [&](int i, int j) { return ny * (nx - 1) + j * nx + i; };
  const int edge_count = ny * (nx - 1) + (ny - 1) * nx;
  std::vector<PlanePoint> crossing(static_cast<std::size_t>(edge_count));
  std::vector<int> next(static_cast<std::size_t>(edge_count), -1);  // segment start edge -> end edge
  const auto cross = [&](int id, int ia, int ja, int ib, int jb) {
    const double va = kde.node_density(ia, ja), vb = kde.node_density(ib, jb);
    const double s = (threshold - va) / (vb - va);
    crossing[id] = kde.node_position(ia + s * (ib - ia), ja + s * (jb - ja));
  };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      // Corners and edges counter-clockwise: e0 bottom (00->10), e1 right (10->11),
      // e2 top (11->01), e3 left (01->00).
      const std::array<std::array<int, 2>, 4> corner{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      const std::array<int, 4> edge{horizontal(i, j), vertical(i + 1, j), horizontal(i, j + 1), vertical(i, j)};
      std::array<bool, 4> in{};
      double mean = 0;
      for (int c = 0; c < 4; ++c) {
        const double v = kde.node_density(corner[c][0], corner[c][1]);
        in[c] = v >= threshold;
        mean += 0.25 * v;
      }
      // An exit (inside -> outside going counter-clockwise) starts a segment with the inside on
      // its left; it ends at the entry before it (separate corners) or after it (saddle joined).
      std::array<int, 4> kind{};  // +1 exit, -1 entry, 0 none
      int crossings = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if (in[a] == in[b]) continue;
        kind[e] = in[a] ? 1 : -1;
        ++crossings;
        cross(edge[e], corner[a][0], corner[a][1], corner[b][0], corner[b][1]);
      }
      if (crossings == 0) continue;
      const bool joined = mean >= threshold;
      for (int e = 0; e < 4; ++e) {
        if (kind[e] != 1) continue;
        int f = e;
        if (crossings == 2) {
          do f = (f + 1) % 4; while (kind[f] != -1);
        } else {
          f = joined ? (e + 1) % 4 : (e + 3) % 4;
        }
        next[edge[e]] = edge[f];
      }
    }
  }
  std::vector<Ring> rings;
  for (int start = 0; start < edge_count; ++start) {
    if (next[start] < 0) continue;
    Ring ring;
    for (int e = start; next[e] >= 0;) {
      ring.push_back(crossing[e]);
      const int n = next[e];
      next[e] = -1;
      e = n;
    }
    if (ring.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

ContainmentRegion containment_region(const KernelDensity& kde, double fraction) {
  ContainmentRegion r;
  r.fraction = fraction;
  r.density_threshold = density_threshold(kde, fraction);
  r.rings = level_rings(kde, r.density_threshold);
  return r;
}

}  // namespace fp::analysis
