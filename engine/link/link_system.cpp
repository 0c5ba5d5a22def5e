#include "link/link_system.hpp"

#include <utility>

namespace fp::link {

namespace {

/// The far end of link k at t: its ECEF position, and the station (nullptr: a relay).
std::pair<Eigen::Vector3d, const GroundStation*> far_end_of(const LinkSystem& s, std::size_t k, double t) {
  const LinkDefinition& l = s.links[k];
  if (l.station >= 0) {
    const GroundStation& g = s.stations[static_cast<std::size_t>(l.station)];
    return {g.position, &g};
  }
  return {s.relays[static_cast<std::size_t>(l.relay)].position(t), nullptr};
}

}  // namespace

LinkSample LinkSystem::evaluate(std::size_t k, double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg, bool plume_on,
                                const std::vector<const AntennaPattern*>& patterns) const {
  const auto [far, station] = far_end_of(*this, k, t);
  return link::evaluate(links[k].budget, far, station, patterns, r_g, c_bg, plume_on, shape);
}

double LinkSystem::margin_db(std::size_t k, double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg,
                             bool plume_on, const std::vector<const AntennaPattern*>& patterns) const {
  const auto [far, station] = far_end_of(*this, k, t);
  return link::margin_db(links[k].budget, far, station, patterns, r_g, c_bg, plume_on, shape);
}

std::vector<const AntennaPattern*> LinkSystem::patterns(std::size_t k) const {
  std::vector<const AntennaPattern*> out;
  for (int a : links[k].antennas) out.push_back(&antennas[static_cast<std::size_t>(a)]);
  return out;
}

double LinkSystem::coverage_gain(std::size_t k, double fraction) const {
  const std::vector<const AntennaPattern*> p = patterns(k);
  const Combining how = links[k].budget.combining;
  return sphere_coverage_gain([&](double t, double f) { return combined_gain_dbi(p, how, t, f); }, fraction);
}

const std::string& LinkSystem::far_end(std::size_t k) const {
  const LinkDefinition& l = links[k];
  return l.station >= 0 ? stations[static_cast<std::size_t>(l.station)].name : relays[static_cast<std::size_t>(l.relay)].name;
}

}  // namespace fp::link
