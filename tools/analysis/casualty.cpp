#include "analysis/casualty.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "analysis/kde_quadrature.hpp"

namespace fp::analysis {

namespace {

/// Counted impacts as points and weights w A_c.
void counted(const std::vector<Impact>& impacts, const CasualtyOptions& options,
             std::vector<GeoPoint>& points, std::vector<double>& weights) {
  for (const auto& i : impacts) {
    if (i.kinetic_energy < options.min_kinetic_energy) continue;
    points.push_back(i.point);
    weights.push_back(i.probability * i.casualty_area);
  }
}

bool positive_total(const std::vector<double>& weights) {
  double total = 0;
  for (double w : weights) total += w;
  return total > 0;
}

void finish(CasualtyExpectation& e) {
  std::sort(e.cells.begin(), e.cells.end(),
            [](const CellContribution& a, const CellContribution& b) { return a.casualties > b.casualties; });
  e.total = 0;
  for (const auto& c : e.cells) e.total += c.casualties;
}

}  // namespace

double casualty_area(double fragment_area, double person_area) {
  const double r = std::sqrt(fragment_area) + std::sqrt(person_area);
  return r * r;
}

CasualtyExpectation casualty_expectation(const std::vector<Impact>& impacts, const PopulationLayers& population,
                                         const CasualtyOptions& options) {
  CasualtyExpectation e;
  std::map<std::uint64_t, CellContribution> cells;
  for (const auto& i : impacts) {
    if (i.kinetic_energy < options.min_kinetic_energy) {
      ++e.skipped;
      continue;
    }
    ++e.counted;
    const auto found = population.find(i.point);
    if (!found || found->density <= 0) continue;
    const std::uint64_t key = PopulationLayers::key(*found);
    CellContribution& c = cells[key];
    c.cell = key;
    c.centre = population.centre(key);
    c.density = found->density;
    c.probability += i.probability;
    c.casualties += i.probability * i.casualty_area * found->density;
  }
  for (auto& [k, c] : cells) e.cells.push_back(c);
  finish(e);
  return e;
}

CasualtyExpectation casualty_expectation(const ProbabilityGrid& probability, double casualty_area,
                                         const PopulationLayers& population) {
  CasualtyExpectation e;
  const LatLonGrid& grid = probability.grid;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (probability.probability[k] <= 0) continue;
    const GeoPoint centre = grid.centre(static_cast<int>(k / grid.cols), static_cast<int>(k % grid.cols));
    const double density = population.density(centre);
    if (density <= 0) continue;
    e.cells.push_back({k, centre, probability.probability[k], density,
                       probability.probability[k] * casualty_area * density});
  }
  finish(e);
  return e;
}

CasualtyExpectation smoothed_casualty_expectation(const std::vector<Impact>& impacts,
                                                  const PopulationLayers& population, const LatLonGrid& grid,
                                                  const CasualtyOptions& options, const KdeOptions& kde) {
  return smoothed_casualty_terms(impacts, population, grid, options, kde).expectation;
}

SmoothedCasualtyTerms smoothed_casualty_terms(const std::vector<Impact>& impacts, const PopulationLayers& population,
                                              const LatLonGrid& grid, const CasualtyOptions& options,
                                              const KdeOptions& kde_options) {
  SmoothedCasualtyTerms out{{}, std::vector<double>(impacts.size(), 0.0), 0};
  std::vector<GeoPoint> points;
  std::vector<double> weights;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < impacts.size(); ++i)
    if (impacts[i].kinetic_energy >= options.min_kinetic_energy) {
      points.push_back(impacts[i].point);
      weights.push_back(impacts[i].probability * impacts[i].casualty_area);
      index.push_back(i);
    }
  out.expectation.counted = points.size();
  out.expectation.skipped = impacts.size() - points.size();
  if (!positive_total(weights)) return out;
  // The kernel density of smoothed_probability_grid, integrated over the cells by the same
  // quadrature, with the density of the population cell holding each sub-cell's centre.
  // Forwards: the mass of each population cell. Backwards: the density of people against each
  // node's bilinear hat, for sample_integrals.
  const TangentPlane plane(mean_impact_point(points, weights));
  const KernelDensity kde(plane.to_plane(points), weights, kde_options);
  const int nx = kde.nx();
  std::vector<double> field(static_cast<std::size_t>(nx) * kde.ny(), 0.0);
  std::map<std::uint64_t, std::pair<double, double>> mass;  // key -> (mass, density)
  for_each_kde_subcell(
      kde, plane, grid,
      [&](int i, int j, double fx, double fy, double area, std::size_t, const GeoPoint& c) {
        const auto found = population.find(c);
        if (!found || found->density <= 0) return;
        const double d = found->density;
        const std::size_t n = static_cast<std::size_t>(j) * nx + i;
        auto& m = mass[PopulationLayers::key(*found)];
        m.first += ((1 - fy) * ((1 - fx) * kde.node_density(i, j) + fx * kde.node_density(i + 1, j)) +
                    fy * ((1 - fx) * kde.node_density(i, j + 1) + fx * kde.node_density(i + 1, j + 1))) * area;
        m.second = d;
        const double q = d * area;
        field[n] += (1 - fx) * (1 - fy) * q;
        field[n + 1] += fx * (1 - fy) * q;
        field[n + nx] += (1 - fx) * fy * q;
        field[n + nx + 1] += fx * fy * q;
      },
      population.finest_cell_size(),
      // Where no layer has people, no sub-cell adds anything: such KDE cells are skipped whole.
      [&](double s, double w, double n, double e) { return population.may_have_people(s, w, n, e); });
  for (const auto& [key, m] : mass) out.expectation.cells.push_back({key, population.centre(key), m.first, m.second, m.first * m.second});
  finish(out.expectation);
  const std::vector<double> a = kde.sample_integrals(field);
  for (std::size_t k = 0; k < index.size(); ++k) out.casualties[index[k]] = impacts[index[k]].casualty_area * a[k];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(kde.kernel_covariance());
  out.reach = 4 * std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
  return out;
}

std::vector<double> individual_risk(const std::vector<Impact>& impacts, const std::vector<GeoPoint>& at,
                                    const CasualtyOptions& options, const KdeOptions& kde) {
  std::vector<GeoPoint> points;
  std::vector<double> weights;
  counted(impacts, options, points, weights);
  std::vector<double> risk(at.size(), 0.0);
  if (!positive_total(weights)) return risk;
  const TangentPlane plane(mean_impact_point(points, weights));
  const KernelDensity density(plane.to_plane(points), weights, kde);
  for (std::size_t k = 0; k < at.size(); ++k) risk[k] = density.density(plane.to_plane(at[k]));
  return risk;
}

double exposed_fraction(const Sheltering& s, double density, double kinetic_energy, double open_threshold) {
  const ShelterCategory* c = nullptr;
  for (const ShelterCategory& k : s.categories)
    if (density >= k.min_density) c = &k;
  if (!c) return kinetic_energy >= open_threshold ? 1.0 : 0.0;
  return (kinetic_energy >= open_threshold ? c->open : 0.0) + (kinetic_energy >= s.light_roof_energy ? c->light : 0.0) +
         (kinetic_energy >= s.heavy_roof_energy ? c->heavy : 0.0);
}

std::vector<std::vector<double>> individual_risk_terms(const std::vector<Impact>& impacts, const std::vector<GeoPoint>& at,
                                                       const CasualtyOptions& options, const KdeOptions& kde) {
  std::vector<std::vector<double>> terms(at.size(), std::vector<double>(impacts.size(), 0.0));
  std::vector<GeoPoint> points;
  std::vector<double> weights;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < impacts.size(); ++i)
    if (impacts[i].kinetic_energy >= options.min_kinetic_energy && impacts[i].probability > 0) {
      points.push_back(impacts[i].point);
      weights.push_back(impacts[i].probability * impacts[i].casualty_area);
      index.push_back(i);
    }
  if (!positive_total(weights)) return terms;
  const TangentPlane plane(mean_impact_point(points, weights));
  const std::vector<PlanePoint> xy = plane.to_plane(points);
  const KernelDensity density(xy, weights, kde);
  const Eigen::Matrix2d h = density.kernel_covariance();
  const Eigen::Matrix2d h_inv = h.inverse();
  const double norm = 1.0 / (2 * std::numbers::pi * std::sqrt(h.determinant()));
  for (std::size_t k = 0; k < at.size(); ++k) {
    const PlanePoint x = plane.to_plane(at[k]);
    for (std::size_t j = 0; j < xy.size(); ++j) {
      const Eigen::Vector2d d = x - xy[j];
      terms[k][index[j]] = impacts[index[j]].casualty_area * norm * std::exp(-0.5 * d.dot(h_inv * d));
    }
  }
  return terms;
}

}  // namespace fp::analysis
