#include "scenarios/run_dispersions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dispersions/gaussian.hpp"

#include "dispersions/thrust_perturbation.hpp"
#include "dispersions/wind_perturbation.hpp"

namespace fp::scenarios {
namespace {

dispersions::NoiseProfile noise(const dispersions::GaussMarkov& process, double duration, std::uint64_t seed,
                                std::uint64_t run, const std::string& name) {
  if (!(process.sigma > 0.0)) return {};
  dispersions::Stream s(seed, run, dispersions::substream_id(name));
  return dispersions::generate(process, duration, s);
}

}  // namespace

std::vector<std::string> DispersionSet::columns() const {
  std::vector<std::string> c;
  for (const auto& k : keys) c.push_back(k.dispersion.key_path);
  for (const auto& t : thrust) {
    if (t.scale) c.push_back("thrust." + t.motor + ".scale");
    if (t.stretch) c.push_back("thrust." + t.motor + ".stretch");
  }
  if (wind && wind->scale) c.push_back("wind.scale");
  if (wind && wind->rotation) c.push_back("wind.rotation");
  return c;
}

namespace {

/// One recorded value: its distribution, how it applies, its nominal and its stream's name.
struct Column {
  const dispersions::Distribution* distribution;
  dispersions::Mode mode;
  double nominal;
  std::string name;
};

std::vector<Column> column_specs(const DispersionSet& set) {
  std::vector<Column> c;
  for (const auto& k : set.keys) c.push_back({&k.dispersion.distribution, k.dispersion.mode, k.nominal, k.dispersion.key_path});
  for (const auto& t : set.thrust) {
    if (t.scale) c.push_back({&*t.scale, dispersions::Mode::value, 0.0, "thrust." + t.motor + ".scale"});
    if (t.stretch) c.push_back({&*t.stretch, dispersions::Mode::value, 0.0, "thrust." + t.motor + ".stretch"});
  }
  if (set.wind && set.wind->scale) c.push_back({&*set.wind->scale, dispersions::Mode::value, 0.0, "wind.scale"});
  if (set.wind && set.wind->rotation) c.push_back({&*set.wind->rotation, dispersions::Mode::value, 0.0, "wind.rotation"});
  return c;
}

}  // namespace

CorrelationGroup correlation_group(std::vector<std::size_t> columns, const std::vector<std::vector<double>>& r) {
  const std::size_t n = columns.size();
  if (n < 2) throw std::invalid_argument("a correlation group needs at least two values");
  if (r.size() != n) throw std::invalid_argument("the correlation matrix has " + std::to_string(r.size()) + " rows for " +
                                                 std::to_string(n) + " values");
  for (std::size_t i = 0; i < n; ++i) {
    if (r[i].size() != n)
      throw std::invalid_argument("row " + std::to_string(i) + " of the correlation matrix has " + std::to_string(r[i].size()) +
                                  " entries, not " + std::to_string(n));
    if (r[i][i] != 1.0) throw std::invalid_argument("the correlation matrix's diagonal must be 1 (row " + std::to_string(i) + ")");
    for (std::size_t j = 0; j < n; ++j) {
      if (!(std::abs(r[i][j]) <= 1.0))
        throw std::invalid_argument("correlation [" + std::to_string(i) + "][" + std::to_string(j) + "] lies outside [-1, 1]");
      if (r[i][j] != r[j][i]) throw std::invalid_argument("the correlation matrix is not symmetric");
    }
  }
  CorrelationGroup g{std::move(columns), std::vector<double>(n * n, 0.0)};
  for (std::size_t i = 0; i < n; ++i)  // Cholesky-Banachiewicz
    for (std::size_t j = 0; j <= i; ++j) {
      double sum = r[i][j];
      for (std::size_t k = 0; k < j; ++k) sum -= g.cholesky[i * n + k] * g.cholesky[j * n + k];
      if (i == j) {
        if (!(sum > 1e-12))
          throw std::invalid_argument("the correlation matrix is not positive definite (its leading " + std::to_string(i + 1) +
                                      " x " + std::to_string(i + 1) + " minor)");
        g.cholesky[i * n + i] = std::sqrt(sum);
      } else {
        g.cholesky[i * n + j] = sum / g.cholesky[j * n + j];
      }
    }
  return g;
}

std::vector<double> draw_values(const DispersionSet& set, std::uint64_t seed, std::uint64_t run) {
  const std::vector<Column> cols = column_specs(set);
  std::vector<double> u(cols.size());
  for (std::size_t k = 0; k < cols.size(); ++k) {
    dispersions::Stream s(seed, run, dispersions::substream_id(cols[k].name));
    u[k] = dispersions::uniform_of(*cols[k].distribution, s);
  }
  for (const CorrelationGroup& g : set.correlations) {
    const std::size_t n = g.columns.size();
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; ++i) z[i] = dispersions::normal_quantile(std::clamp(u[g.columns[i]], 1e-300, 1.0 - 1e-16));
    for (std::size_t i = 0; i < n; ++i) {
      double mixed = 0;
      for (std::size_t j = 0; j <= i; ++j) mixed += g.cholesky[i * n + j] * z[j];
      // The first column's own word (L_00 = 1) is kept as drawn: bit for bit as without the group.
      if (i > 0) u[g.columns[i]] = std::clamp(dispersions::normal_cdf(mixed), 1e-300, 1.0 - 1e-16);
    }
  }
  std::vector<double> v;
  for (std::size_t k = 0; k < cols.size(); ++k)
    v.push_back(dispersions::perturb(cols[k].nominal, dispersions::quantile(*cols[k].distribution, u[k]), cols[k].mode));
  return v;
}

vehicle::LaunchSpec dispersed_mission(const DispersionSet& set, const vehicle::LaunchSpec& nominal,
                                      const std::vector<double>& values, std::uint64_t seed, std::uint64_t run) {
  std::size_t next = 0;
  vehicle::LaunchSpec spec;
  if (!set.keys.empty()) {
    std::vector<std::pair<std::string, double>> keyed;
    for (const auto& k : set.keys) keyed.emplace_back(k.dispersion.key_path, values[next++]);
    spec = set.rebuild(keyed);
  } else {
    spec = nominal;
  }
  for (const auto& t : set.thrust) {
    dispersions::ThrustPerturbation p;
    if (t.scale) p.scale = values[next++];
    if (t.stretch) p.stretch = values[next++];
    auto& curve = spec.vehicle.motors[static_cast<std::size_t>(t.motor_index)].spec.vacuum_thrust;
    p.noise = noise(t.noise, curve.end_time() * p.stretch, seed, run, "thrust." + t.motor + ".noise");
    curve = dispersions::perturbed(curve, p);
  }
  if (set.wind) {
    const WindDispersion& w = *set.wind;
    dispersions::WindPerturbation p;
    p.top = w.top;
    if (w.scale) p.scale = values[next++];
    if (w.rotation) p.rotation = values[next++];
    if (!(p.scale >= 0.0)) throw std::invalid_argument("wind scale must be >= 0, drew " + std::to_string(p.scale));
    const dispersions::GaussMarkov process{w.sigma, w.correlation_length, w.step};
    p.east = noise(process, w.top, seed, run, "wind.east");
    p.north = noise(process, w.top, seed, run, "wind.north");
    auto& profile = spec.mission.environment.wind;
    profile = dispersions::perturbed(profile, p);
  }
  return spec;
}

DispersedMission disperse(const DispersionSet& set, const vehicle::LaunchSpec& nominal, std::uint64_t seed,
                          std::uint64_t run) {
  DispersedMission out;
  out.values = draw_values(set, seed, run);
  out.spec = dispersed_mission(set, nominal, out.values, seed, run);
  return out;
}

}  // namespace fp::scenarios
