#include "tracking/reconstruct.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <stdexcept>

#include "frames/earth_rotation.hpp"
#include "reconstruction/state_inversion.hpp"

namespace fp::tracking {
namespace {

// BurnWindow's scale and stretch of motor k's reconstructed vacuum thrust against its nominal.
void fit_scale_stretch(const Reconstruction& r, std::size_t k, BurnWindow& b) {
  const reconstruction::ScheduledMotor& m = r.schedule.motors[k];
  const double nominal_length = b.nominal_burnout - b.nominal_ignition;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  b.scale = b.stretch = b.shape_residual = nan;  // the burn is not in the data
  if (!(nominal_length > 0.0) || !(b.burnout > b.ignition)) return;
  const double stretch = (b.burnout - b.ignition) / nominal_length;
  double sfx = 0, sff = 0;
  std::vector<std::pair<double, double>> pairs;  // (reconstructed, nominal stretched)
  for (std::size_t i = 0; i < r.profile.time.size(); ++i) {
    const double t = r.profile.time[i];
    if (!m.burning(t)) continue;
    const double f = m.vacuum_thrust.burning((t - m.ignition) / stretch);
    const double x = r.profile.vacuum_thrust[i] * r.schedule.thrust_share(k, t);
    sfx += f * x;
    sff += f * f;
    pairs.emplace_back(x, f);
  }
  if (!(sff > 0.0)) return;
  b.stretch = stretch;
  b.scale = sfx / sff;
  double ss = 0, mean = 0;
  for (const auto& [x, f] : pairs) {
    ss += (x - b.scale * f) * (x - b.scale * f);
    mean += b.scale * f;
  }
  mean /= static_cast<double>(pairs.size());
  b.shape_residual = mean > 0.0 ? std::sqrt(ss / static_cast<double>(pairs.size())) / mean : 0.0;
}

// The vehicle's schedule, checked, with a BurnWindow per motor.
void start(Reconstruction& r, const vehicle::VehicleModel& model) {
  if (model.motors.empty())
    throw std::invalid_argument("the vehicle '" + model.name + "' has no motor: the reconstruction needs each motor's Isp and burn");
  r.schedule = reconstruction::nominal_schedule(model);
  for (const reconstruction::ScheduledMotor& m : r.schedule.motors) {
    if (!(m.isp_vacuum > 0.0)) throw std::invalid_argument("motor '" + m.name + "' has no Isp");
    r.burns.push_back({m.name, m.ignition, m.burnout, 0, 0, false, false, m.propellant, 0, 0, 0, 0});
  }
}

// The flight's own events: each motor's ignition (after liftoff) moves to the kink of rising
// acceleration nearest it, its burnout to the one of falling acceleration, within the window;
// motors in the order they light, so that a stage's events move those after it first.
void move_to_events(Reconstruction& r, const std::vector<reconstruction::Kink>& kinks, double window) {
  if (!(window > 0.0)) return;
  const auto nearest = [&](double nominal, bool rising, double after) {
    const reconstruction::Kink* best = nullptr;
    for (const reconstruction::Kink& kink : kinks)
      if ((kink.jump > 0.0) == rising && kink.time > after && std::abs(kink.time - nominal) <= window &&
          (!best || std::abs(kink.time - nominal) < std::abs(best->time - nominal)))
        best = &kink;
    return best;
  };
  std::vector<std::size_t> order(r.schedule.motors.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return r.schedule.motors[a].ignition < r.schedule.motors[b].ignition;
  });
  for (std::size_t k : order) {
    const reconstruction::ScheduledMotor& m = r.schedule.motors[k];
    if (m.ignition > 0.0)
      if (const reconstruction::Kink* lit = nearest(m.ignition, true, 0.0)) {
        r.schedule.set_ignition(k, lit->time);
        r.burns[k].ignition_from_data = true;
      }
    if (const reconstruction::Kink* cut = nearest(m.burnout, false, m.ignition)) {
      r.schedule.set_burnout(k, cut->time);
      r.burns[k].burnout_from_data = true;
    }
  }
}

// The burns as used, their fits against the file's curves, and the warnings.
void finish(Reconstruction& r) {
  for (std::size_t k = 0; k < r.burns.size(); ++k) {
    BurnWindow& b = r.burns[k];
    b.ignition = r.schedule.motors[k].ignition;
    b.burnout = r.schedule.motors[k].burnout;
    b.consumed = r.profile.consumed[k];
    fit_scale_stretch(r, k, b);
  }
  // Thrust where the vehicle file has no burn (a restart it does not model): said, since its
  // propellant is not counted.
  double peak = 0.0;
  for (std::size_t k = 0; k < r.profile.time.size(); ++k)
    for (const auto& m : r.schedule.motors)
      if (m.burning(r.profile.time[k])) peak = std::max(peak, r.profile.vacuum_thrust[k]);
  for (std::size_t k = 0; k < r.profile.time.size();) {
    const auto off = [&](std::size_t i) {
      return r.profile.vacuum_thrust[i] > 0.05 * peak &&
             std::none_of(r.schedule.motors.begin(), r.schedule.motors.end(),
                          [&](const auto& m) { return m.burning(r.profile.time[i]); });
    };
    if (!off(k)) {
      ++k;
      continue;
    }
    std::size_t e = k;
    double most = 0.0;
    while (e < r.profile.time.size() && off(e)) most = std::max(most, r.profile.vacuum_thrust[e++]);
    if (r.profile.time[e - 1] - r.profile.time[k] >= 3.0)
      r.warnings.push_back("thrust of up to " + std::to_string(static_cast<long>(most / 1e3)) + " kN from " +
                           std::to_string(r.profile.time[k]) + " s to " + std::to_string(r.profile.time[e - 1]) +
                           " s, outside every burn of the vehicle file: a burn it does not have (its propellant is not counted)");
    k = e;
  }
  r.warnings.insert(r.warnings.end(), r.profile.warnings.begin(), r.profile.warnings.end());
}

std::size_t motor_index(const Reconstruction& r, const std::string& name) {
  for (std::size_t k = 0; k < r.schedule.motors.size(); ++k)
    if (r.schedule.motors[k].name == name) return k;
  std::string known;
  for (const auto& m : r.schedule.motors) known += (known.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument("no motor '" + name + "' in the vehicle (its motors: " + known + ")");
}

// The joint estimate: the liftoff mass or a motor's Isp for which `invert` (the inversion with a
// schedule) makes the motor burn the target, by the secant method on a bracket (the propellant
// burnt grows with the mass and falls with the Isp, monotonically).
void fit_jointly(Reconstruction& r, const ReconstructOptions& o,
                 const std::function<reconstruction::ThrustProfile(const reconstruction::MassSchedule&)>& invert) {
  if (o.fit == ReconstructOptions::Fit::none) return;
  const std::size_t k = motor_index(r, o.fit_motor);
  FittedValue f;
  const bool mass = o.fit == ReconstructOptions::Fit::liftoff_mass;
  f.what = mass ? "liftoff_mass" : "isp:" + o.fit_motor;
  f.nominal = mass ? r.schedule.liftoff_mass() : r.schedule.motors[k].isp_vacuum;
  f.target = o.fit_propellant >= 0.0 ? o.fit_propellant : r.schedule.motors[k].propellant;
  const double core0 = r.schedule.core_dry_mass;
  const auto with = [&](double x) {
    reconstruction::MassSchedule s = r.schedule;
    if (mass) s.core_dry_mass = core0 + (x - f.nominal);
    else s.motors[k].isp_vacuum = x;
    return s;
  };
  reconstruction::ThrustProfile last;
  const auto miss = [&](double x) {
    last = invert(with(x));
    ++f.evaluations;
    return last.consumed[k] - f.target;
  };
  double x0 = f.nominal, f0 = miss(x0);
  double x1 = f.nominal * (mass == (f0 < 0.0) ? 1.02 : 0.98), f1 = miss(x1);
  for (int i = 0; i < 40 && std::abs(f1) > 1e-7 * f.target; ++i) {
    if (!(std::abs(f1 - f0) > 0.0)) break;
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    if (!(x2 > 0.0) || !std::isfinite(x2)) throw std::invalid_argument("the joint estimate of " + f.what + " diverged");
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = miss(x1);
  }
  if (std::abs(f1) > 1e-4 * f.target)
    throw std::invalid_argument("the joint estimate of " + f.what + " did not converge: " + o.fit_motor + " burns " +
                                std::to_string(last.consumed[k]) + " kg, not " + std::to_string(f.target));
  f.value = x1;
  const double slope = (f1 - f0) / (x1 - x0);  // kg burnt per unit of the estimate
  f.sd = std::abs(slope) > 0.0 ? last.consumed_sd[k] / std::abs(slope) : 0.0;
  r.schedule = with(x1);
  r.profile = last;
  r.fitted = f;
}

const char* kMassAssumption =
    "mass by thesis Eq. 4-5 with the vacuum thrust T + p_a A_e and each motor's vacuum Isp; several motors burning share "
    "the thrust as their nominal curves do";
const char* kEventAssumption =
    "ignitions, cutoffs and stagings at the vehicle file's times, each ignition and cutoff moved to the kink of the track "
    "nearest it within the event window (and the stagings after it with it)";

}  // namespace

Reconstruction reconstruct(const SpeedAltitudeTrack& track, const std::string& name, const vehicle::LaunchSpec& launch,
                           const vehicle::PreparedLaunch& prepared, const ReconstructOptions& o) {
  Reconstruction r;
  r.kind = "planar (speed and altitude)";
  std::vector<double> starts;
  for (const Gap& g : track.gaps) starts.push_back(g.end);
  try {
    r.smoothing = reconstruction::smooth_speed_altitude(track.time, track.speed, track.altitude, starts, o.smoothing);
  } catch (const std::invalid_argument& e) {
    throw TrackError(name + ": " + e.what());
  }
  start(r, *prepared.vehicle);
  move_to_events(r, r.smoothing.kinks, o.event_window);
  reconstruction::PlanarOptions po;
  po.site_latitude = launch.site.latitude;
  po.site_longitude = launch.site.longitude;
  r.azimuth = o.azimuth >= 0.0 ? o.azimuth : launch.attitude.yaw;
  po.azimuth = r.azimuth;
  po.vertical_below = o.vertical_below;
  po.liftoff_mass_sd = r.liftoff_mass_sd = o.liftoff_mass_sd;
  r.profile = reconstruction::invert_planar(r.smoothing.series, r.schedule, *prepared.environment, po);
  fit_jointly(r, o, [&](const reconstruction::MassSchedule& s) {
    return reconstruction::invert_planar(r.smoothing.series, s, *prepared.environment, po);
  });
  r.warnings = r.smoothing.warnings;
  finish(r);
  r.assumptions = {
      "thrust along the Earth-relative velocity: zero angle of attack, no wind (speed/altitude data carry no attitude)",
      "lift neglected; drag from the vehicle file's bodies at zero angle of attack (thesis drag model)",
      "planar flight: the ground track is the geodesic from the pad along the launch azimuth; downrange = integral of V cos(gamma)",
      "flight-path angle from sin(gamma) = (dh/dt)/V; vertical flight below the stated speed",
      "the Coriolis force is normal to the Earth-relative velocity and does no work along it; the centrifugal term is kept",
      "altitude taken as height above the WGS84 ellipsoid (the webcast does not state its datum)", kMassAssumption,
      kEventAssumption};
  return r;
}

Reconstruction reconstruct(const StateTrack& input, const std::string& name,
                           const vehicle::LaunchSpec& /* the site and azimuth serve speed/altitude tracks only */,
                           const vehicle::PreparedLaunch& prepared, const ReconstructOptions& o) {
  Reconstruction r;
  // The track in G: an ECI one turned with the Earth at its own epoch (time 0 = liftoff).
  reconstruction::StateSeries track;
  track.time = input.time;
  if (input.frame == TrackFrame::eci) {
    const frames::EarthRotation earth(*input.epoch, true);
    for (std::size_t k = 0; k < input.time.size(); ++k) {
      const Eigen::Matrix3d c_gi = earth.c_gi(input.time[k]);
      track.position.push_back(c_gi * input.position[k]);
      if (!input.velocity.empty()) track.velocity.push_back(earth.velocity_to_g(input.position[k], input.velocity[k], input.time[k]));
      if (!input.attitude.empty()) track.attitude.push_back(Eigen::Quaterniond(c_gi * input.attitude[k].toRotationMatrix()));
    }
  } else {
    track.position = input.position;
    track.velocity = input.velocity;
    track.attitude = input.attitude;
  }
  for (const Gap& g : input.gaps) track.segment_starts.push_back(g.end);
  reconstruction::StateOptions so;
  so.step = o.smoothing.step;
  so.position_bandwidth = so.velocity_bandwidth = o.smoothing.speed_bandwidth;
  so.candidates = o.smoothing.candidates;
  so.hole = o.smoothing.hole;
  so.find_kinks = o.smoothing.find_kinks;
  so.kinks = o.smoothing.kinks;
  so.breaks = o.smoothing.breaks;
  so.use_attitude = o.use_attitude;
  so.liftoff_mass_sd = r.liftoff_mass_sd = o.liftoff_mass_sd;
  start(r, *prepared.vehicle);
  reconstruction::StateReconstruction s;
  std::vector<reconstruction::Kink> kinks;
  try {
    // Once for the kinks (the schedule moves to them), then with them as given breaks.
    s = reconstruction::reconstruct_state(track, r.schedule, *prepared.environment, so);
    move_to_events(r, s.kinks, o.event_window);
    kinks = s.kinks;
    so.find_kinks = false;
    for (const auto& k : kinks) so.breaks.push_back(k.time);
    // A jettison moves the tracked centre of mass of what flies on (a step of the position):
    // the stagings are breaks too.
    for (const auto& e : r.schedule.elements)
      if (std::isfinite(e.jettison) && e.jettison > track.time.front() && e.jettison < track.time.back()) so.breaks.push_back(e.jettison);
    so.position_bandwidth = s.position_bandwidth;
    so.velocity_bandwidth = s.velocity_bandwidth;
    s = reconstruction::reconstruct_state(track, r.schedule, *prepared.environment, so);
    fit_jointly(r, o, [&](const reconstruction::MassSchedule& schedule) {
      s = reconstruction::reconstruct_state(track, schedule, *prepared.environment, so);
      return s.profile;
    });
  } catch (const std::invalid_argument& e) {
    throw TrackError(name + ": " + e.what());
  }
  r.kind = s.attitude_used ? "3-D with attitude" : "3-D, zero angle of attack";
  r.profile = s.profile;
  r.smoothing.series = s.series;
  r.smoothing.kinks = kinks;  // the first pass's: the later ones take them as breaks
  r.smoothing.breaks = s.breaks;
  r.smoothing.speed.bandwidth = s.velocity_bandwidth;
  r.smoothing.altitude.bandwidth = s.position_bandwidth;
  r.thrust_vector = s.thrust_vector;
  r.thrust_angle = s.thrust_angle;
  r.lateral_force = s.lateral_force;
  r.warnings = s.warnings;
  finish(r);
  r.assumptions = {
      s.attitude_used ? "the attitude of the track, interpolated by slerp; aerodynamic force at its total angle of attack "
                        "(axial and normal force); the thrust is the vector the track's acceleration leaves"
                      : "no attitude used: thrust along the air-relative velocity (zero angle of attack), drag against it, "
                        "lift neglected; the lateral force it leaves is reported",
      "air-relative velocity = Earth-relative velocity minus the vehicle file's wind",
      "forces in the Earth-fixed frame with the Coriolis and centrifugal terms; gravity from the vehicle file's model",
      "the track is the centre of mass of what flies; the stagings (which move it) are breaks",
      kMassAssumption, kEventAssumption};
  if (input.frame == TrackFrame::eci) r.assumptions.push_back("ECI (GCRS) turned to ECEF with ERFA's Earth rotation at the track's epoch");
  return r;
}

std::vector<std::pair<double, double>> thrust_curve_of(const Reconstruction& r, std::size_t k, double step) {
  const reconstruction::ScheduledMotor& m = r.schedule.motors[k];
  const reconstruction::ThrustProfile& p = r.profile;
  std::vector<std::pair<double, double>> curve;
  double next = m.ignition;
  for (std::size_t i = 0; i < p.time.size(); ++i) {
    const double t = p.time[i];
    if (t < m.ignition || t >= m.burnout) continue;
    const bool last = i + 1 == p.time.size() || p.time[i + 1] >= m.burnout;
    if (t + 1e-9 < next && !last) continue;
    const double value = std::max(0.0, p.vacuum_thrust[i] * r.schedule.thrust_share(k, t));
    if (std::isfinite(value) && (curve.empty() || t - m.ignition > curve.back().first)) curve.emplace_back(t - m.ignition, value);
    next = t + step;
  }
  // The burn lasts to its cutoff (the kink, a sample after the segment's last point): a curve
  // ending at the last point would lose that interval's impulse.
  const double end = m.burnout - m.ignition;
  if (!curve.empty() && std::isfinite(end) && end > curve.back().first && m.burnout <= p.time.back())
    curve.emplace_back(end, curve.back().second);
  return curve;
}

}  // namespace fp::tracking
