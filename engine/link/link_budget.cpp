#include "link/link_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "link/free_space.hpp"
#include "link/geometry.hpp"

namespace fp::link {
namespace {

/// Linear interpolation in a table of ascending x, held at the ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  const double u = (at - x[k]) / (x[k + 1] - x[k]);
  return (1 - u) * y[k] + u * y[k + 1];
}

}  // namespace

GroundStation GroundStation::at(std::string name, const earth::Geodetic& where, const earth::Ellipsoid& shape,
                                double min_elevation) {
  GroundStation s;
  s.name = std::move(name);
  s.position = shape.to_ecef(where);
  s.ned_from_ecef = earth::Ellipsoid::ned_from_ecef(where.latitude, where.longitude);
  s.up = -s.ned_from_ecef.row(2).transpose();
  s.min_elevation = min_elevation;
  return s;
}

double GroundStation::mask_elevation(double azimuth) const {
  if (mask.empty()) return min_elevation;
  constexpr double two_pi = 2 * std::numbers::pi;
  azimuth = std::fmod(azimuth, two_pi);
  if (azimuth < 0) azimuth += two_pi;
  // The segment holding the azimuth, periodic: before the first point it runs from the last.
  std::size_t k = mask.size() - 1;
  for (std::size_t j = 0; j < mask.size() && mask[j].first <= azimuth; ++j) k = j;
  const std::size_t next = (k + 1) % mask.size();
  double span = mask[next].first - mask[k].first, off = azimuth - mask[k].first;
  if (span <= 0) span += two_pi;
  if (off < 0) off += two_pi;
  const double e = mask[k].second + (mask[next].second - mask[k].second) * off / span;
  return std::max(min_elevation, e);
}

double combined_gain_dbi(const std::vector<const AntennaPattern*>& antennas, Combining how, double theta, double phi) {
  if (antennas.empty()) return 0;
  if (how == Combining::best) {
    double g = -std::numeric_limits<double>::infinity();
    for (const AntennaPattern* a : antennas) g = std::max(g, a->gain_dbi(theta, phi));
    return g;
  }
  double sum = 0;
  for (const AntennaPattern* a : antennas) sum += std::pow(10.0, a->gain_dbi(theta, phi) / 10);
  return 10 * std::log10(sum);
}

double PlumeTable::at(double angle_from_aft) const {
  return empty() ? 0.0 : interpolate(angle, attenuation_db, angle_from_aft);
}

namespace {

/// Whether the far end sees the vehicle (the Earth, the station's mask); its elevation (NaN for a relay).
bool in_view(const LinkBudget& b, const Eigen::Vector3d& far, const GroundStation* station, const Eigen::Vector3d& vehicle,
             const earth::Ellipsoid& shape, double& elevation_at_station) {
  elevation_at_station = std::numeric_limits<double>::quiet_NaN();
  bool visible = !earth_blocks(far, vehicle, shape, b.grazing_height);
  if (station) {
    elevation_at_station = elevation(station->position, station->up, vehicle);
    visible = visible &&
              elevation_at_station >= station->mask_elevation(azimuth(station->position, station->ned_from_ecef, vehicle));
  }
  return visible;
}

/// The sample's gain, path loss, plume and margin along the line of sight `to_far` (body axes).
void fill_budget(const LinkBudget& b, const std::vector<const AntennaPattern*>& antennas, const Eigen::Vector3d& to_far_b,
                 bool plume_on, LinkSample& s) {
  const LookAngles look = look_angles(to_far_b);
  s.theta = look.theta;
  s.phi = look.phi;
  s.gain_dbi = combined_gain_dbi(antennas, b.combining, look.theta, look.phi);
  s.path_loss_db = free_space_path_loss_db(b.frequency_hz, s.range_m);
  s.plume_db = plume_on ? b.plume.at(std::numbers::pi - look.theta) : 0.0;
  const double received = b.eirp_dbw + s.gain_dbi - s.path_loss_db - b.losses_db - s.plume_db;  // dBW before the receiver
  s.margin_db = b.by_cn0 ? received + b.g_over_t_dbk - kBoltzmannDb - b.required_cn0_dbhz
                         : received + kDbwToDbm + b.far_gain_dbi - b.threshold_dbm;
}

}  // namespace

LinkSample evaluate(const LinkBudget& b, const Eigen::Vector3d& far, const GroundStation* station,
                    const std::vector<const AntennaPattern*>& antennas, const Eigen::Vector3d& vehicle,
                    const Eigen::Matrix3d& c_bg, bool plume_on, const earth::Ellipsoid& shape) {
  LinkSample s;
  const Eigen::Vector3d to_far = far - vehicle;
  s.range_m = to_far.norm();
  s.visible = in_view(b, far, station, vehicle, shape, s.elevation);
  fill_budget(b, antennas, c_bg * to_far, plume_on, s);
  if (!s.visible) s.margin_db = -std::numeric_limits<double>::infinity();
  return s;
}

double margin_db(const LinkBudget& b, const Eigen::Vector3d& far, const GroundStation* station,
                 const std::vector<const AntennaPattern*>& antennas, const Eigen::Vector3d& vehicle,
                 const Eigen::Matrix3d& c_bg, bool plume_on, const earth::Ellipsoid& shape) {
  double elevation_at_station;
  if (!in_view(b, far, station, vehicle, shape, elevation_at_station)) return -std::numeric_limits<double>::infinity();
  LinkSample s;
  const Eigen::Vector3d to_far = far - vehicle;
  s.range_m = to_far.norm();
  fill_budget(b, antennas, c_bg * to_far, plume_on, s);
  return s.margin_db;
}

}  // namespace fp::link
