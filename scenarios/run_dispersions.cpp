#include "scenarios/run_dispersions.hpp"

#include <cstdio>

#include "dispersions/thrust_perturbation.hpp"
#include "dispersions/wind_perturbation.hpp"

namespace fp::scenarios {
namespace {

double draw(const dispersions::Distribution& d, std::uint64_t seed, std::uint64_t run, const std::string& name) {
  dispersions::Stream s(seed, run, dispersions::substream_id(name));
  return dispersions::sample(d, s);
}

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

std::vector<double> draw_values(const DispersionSet& set, std::uint64_t seed, std::uint64_t run) {
  std::vector<double> v;
  for (const auto& k : set.keys) v.push_back(dispersions::apply(k.dispersion, k.nominal, seed, run).value);
  for (const auto& t : set.thrust) {
    if (t.scale) v.push_back(draw(*t.scale, seed, run, "thrust." + t.motor + ".scale"));
    if (t.stretch) v.push_back(draw(*t.stretch, seed, run, "thrust." + t.motor + ".stretch"));
  }
  if (set.wind && set.wind->scale) v.push_back(draw(*set.wind->scale, seed, run, "wind.scale"));
  if (set.wind && set.wind->rotation) v.push_back(draw(*set.wind->rotation, seed, run, "wind.rotation"));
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
