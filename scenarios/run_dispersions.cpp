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

DispersedMission disperse(const DispersionSet& set, const vehicle::LaunchSpec& nominal, std::uint64_t seed,
                          std::uint64_t run) {
  DispersedMission out;
  if (!set.keys.empty()) {
    std::vector<std::pair<std::string, double>> values;
    for (const auto& k : set.keys) {
      const double v = dispersions::apply(k.dispersion, k.nominal, seed, run).value;
      values.emplace_back(k.dispersion.key_path, v);
      out.values.push_back(v);
    }
    out.spec = set.rebuild(values);
  } else {
    out.spec = nominal;
  }
  for (const auto& t : set.thrust) {
    dispersions::ThrustPerturbation p;
    const std::string base = "thrust." + t.motor;
    if (t.scale) out.values.push_back(p.scale = draw(*t.scale, seed, run, base + ".scale"));
    if (t.stretch) out.values.push_back(p.stretch = draw(*t.stretch, seed, run, base + ".stretch"));
    auto& curve = out.spec.vehicle.motors[static_cast<std::size_t>(t.motor_index)].spec.vacuum_thrust;
    p.noise = noise(t.noise, curve.end_time() * p.stretch, seed, run, base + ".noise");
    curve = dispersions::perturbed(curve, p);
  }
  if (set.wind) {
    const WindDispersion& w = *set.wind;
    dispersions::WindPerturbation p;
    p.top = w.top;
    if (w.scale) out.values.push_back(p.scale = draw(*w.scale, seed, run, "wind.scale"));
    if (w.rotation) out.values.push_back(p.rotation = draw(*w.rotation, seed, run, "wind.rotation"));
    if (!(p.scale >= 0.0)) throw std::invalid_argument("wind scale must be >= 0, drew " + std::to_string(p.scale));
    const dispersions::GaussMarkov process{w.sigma, w.correlation_length, w.step};
    p.east = noise(process, w.top, seed, run, "wind.east");
    p.north = noise(process, w.top, seed, run, "wind.north");
    auto& profile = out.spec.mission.environment.wind;
    profile = dispersions::perturbed(profile, p);
  }
  return out;
}

}  // namespace fp::scenarios
