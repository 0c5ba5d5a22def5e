#include "reconstruction/state_inversion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "atmosphere/model.hpp"
#include "reconstruction/mass_recursion.hpp"
#include "vehicle/aero_body.hpp"

namespace fp::reconstruction {
namespace {

using Series = std::array<std::vector<double>, 3>;

Series components(const std::vector<Eigen::Vector3d>& v) {
  Series s;
  for (const Eigen::Vector3d& x : v)
    for (int c = 0; c < 3; ++c) s[static_cast<std::size_t>(c)].push_back(x[c]);
  return s;
}

// The largest cross-validated bandwidth of the three components (one bandwidth for the vector,
// so that its components are smoothed alike).
double bandwidth_of(std::span<const double> t, const Series& y, std::span<const Segment> segments, int degree,
                    double fixed, const StateOptions& o) {
  if (fixed > 0.0) return fixed;
  double h = 0.0;
  for (const auto& comp : y) h = std::max(h, cross_validated_bandwidth(t, comp, segments, degree, o.candidates, o.hole).bandwidth);
  if (!(h > 0.0)) throw std::invalid_argument("too few samples for the smoothing window");
  return h;
}

// Kinks of a vector series: each component's candidates (order 1: of the series; 2: of its
// slope), merged within a bandwidth, the joint jump evaluated where the largest was found; kept
// when its part along `along` (the velocity there) exceeds the minimum and z standard errors.
std::vector<Kink> vector_kinks(std::span<const double> t, const Series& y, Segment s, const KinkOptions& o,
                               const auto& along) {
  KinkOptions per = o;
  per.min_jump = o.min_jump / std::sqrt(3.0);
  per.z = o.z / std::sqrt(3.0);
  std::vector<Kink> candidates;
  for (const auto& comp : y)
    for (const Kink& k : find_kinks(t, comp, s, per)) candidates.push_back(k);
  std::sort(candidates.begin(), candidates.end(), [](const Kink& a, const Kink& b) { return std::abs(a.jump) > std::abs(b.jump); });
  std::vector<Kink> kinks;
  std::vector<double> taken;
  for (const Kink& c : candidates) {
    if (std::any_of(taken.begin(), taken.end(), [&](double x) { return std::abs(x - c.time) < o.bandwidth; })) continue;
    taken.push_back(c.time);
    const auto j = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), c.time) - t.begin());
    if (j == 0) continue;
    const double at = 0.5 * (t[j - 1] + t[j]);
    const Eigen::Vector3d u = along(at);
    Eigen::Vector3d d, sd;
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      const Jump jump = derivative_jump(t, y[static_cast<std::size_t>(k)], s, at, o.bandwidth, o.order, true);
      ok = ok && jump.ok;
      d[k] = jump.value;
      sd[k] = jump.sd;
    }
    if (!ok) continue;
    const double value = d.dot(u), value_sd = sd.cwiseProduct(u).norm();
    if (std::abs(value) >= o.min_jump && std::abs(value) >= o.z * value_sd) kinks.push_back({c.time, value, value_sd});
  }
  std::sort(kinks.begin(), kinks.end(), [](const Kink& a, const Kink& b) { return a.time < b.time; });
  return kinks;
}

Eigen::Quaterniond attitude_at(const StateSeries& s, double t) {
  const auto it = std::lower_bound(s.time.begin(), s.time.end(), t);
  if (it == s.time.begin()) return s.attitude.front();
  if (it == s.time.end()) return s.attitude.back();
  const auto k = static_cast<std::size_t>(it - s.time.begin());
  const double w = (t - s.time[k - 1]) / (s.time[k] - s.time[k - 1]);
  return s.attitude[k - 1].slerp(w, s.attitude[k]);
}

}  // namespace

StateReconstruction reconstruct_state(const StateSeries& track, const MassSchedule& vehicle,
                                      const dynamics::Environment& env, const StateOptions& o) {
  const std::size_t n = track.time.size();
  if (track.position.size() != n || (!track.velocity.empty() && track.velocity.size() != n) ||
      (!track.attitude.empty() && track.attitude.size() != n))
    throw std::invalid_argument("state track: series of unequal lengths");
  if (n < 4) throw std::invalid_argument("too few samples (" + std::to_string(n) + ", need at least 4)");
  const bool with_velocity = !track.velocity.empty();
  StateReconstruction r;
  r.attitude_used = o.use_attitude && !track.attitude.empty();
  const std::span<const double> t(track.time);
  const Series pos = components(track.position);
  const Series vel = with_velocity ? components(track.velocity) : Series{};
  std::vector<double> breaks(track.segment_starts.begin(), track.segment_starts.end());
  breaks.insert(breaks.end(), o.breaks.begin(), o.breaks.end());
  std::vector<Segment> segments = split_at(t, breaks);

  // The rate series (velocity, else the positions' slope) and its bandwidth; the kinks.
  const Series& rate = with_velocity ? vel : pos;
  const int rate_degree = with_velocity ? 2 : 3;
  if (o.find_kinks) {
    KinkOptions k = o.kinks;
    k.order = with_velocity ? 1 : 2;
    if (!(k.bandwidth > 0.0))
      k.bandwidth = bandwidth_of(t, rate, segments, rate_degree, with_velocity ? o.velocity_bandwidth : o.position_bandwidth, o);
    for (const Segment& s : segments) {
      const auto along = [&](double at) {
        Eigen::Vector3d v;
        FitOptions f;
        f.bandwidth = k.bandwidth;
        f.errors = false;
        for (int c = 0; c < 3; ++c) {
          const LocalEstimate e = fit_local_polynomial(t, rate[static_cast<std::size_t>(c)], s.begin, s.end, at, f);
          v[c] = with_velocity ? e.value : e.slope;
        }
        return v.norm() > 0.0 ? Eigen::Vector3d(v.normalized()) : v;
      };
      for (const Kink& kink : vector_kinks(t, rate, s, k, along)) {
        r.kinks.push_back(kink);
        breaks.push_back(kink.time);
      }
    }
    segments = split_at(t, breaks);
  }
  for (std::size_t k = 1; k < segments.size(); ++k) r.breaks.push_back(t[segments[k].begin]);
  r.position_bandwidth = bandwidth_of(t, pos, segments, with_velocity ? 2 : 3, o.position_bandwidth, o);
  r.velocity_bandwidth = with_velocity ? bandwidth_of(t, vel, segments, 2, o.velocity_bandwidth, o) : r.position_bandwidth;

  // r, v, a and a's errors on the grid.
  const std::vector<GridPoint> grid = evaluation_grid(t, segments, o.step);
  std::vector<Eigen::Vector3d> rg(grid.size()), vg(grid.size()), ag(grid.size()), asd(grid.size());
  std::vector<bool> fitted(grid.size(), true);
  for (int c = 0; c < 3; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    FitOptions f;
    f.bandwidth = r.position_bandwidth;
    if (with_velocity) {
      FitOptions fp = f;  // the positions' values alone: no errors, no slope bias correction
      fp.errors = false;
      const SmoothedSeries p = smooth(t, pos[cc], segments, grid, fp, 0.0);
      f.bandwidth = r.velocity_bandwidth;
      const SmoothedSeries v = smooth(t, vel[cc], segments, grid, f);
      for (std::size_t k = 0; k < grid.size(); ++k) {
        fitted[k] = fitted[k] && p.samples[k] > 0 && v.samples[k] > 0;
        rg[k][c] = p.value[k];
        vg[k][c] = v.value[k];
        ag[k][c] = v.slope[k];
        asd[k][c] = v.slope_sd[k];
      }
    } else {
      f.degree = 3;
      for (std::size_t k = 0; k < grid.size(); ++k) {
        const Segment s = segments[grid[k].segment];
        const LocalEstimate e = fit_local_polynomial(t, pos[cc], s.begin, s.end, grid[k].time, f);
        fitted[k] = fitted[k] && e.samples > 0;
        rg[k][c] = e.value;
        vg[k][c] = e.slope;
        ag[k][c] = e.curvature;
        asd[k][c] = e.curvature_sd;
      }
    }
  }

  // The forces but the thrust, point by point (G frame).
  const Eigen::Vector3d w(0.0, 0.0, env.rotation.rate());
  std::vector<ForcePoint> points;
  std::vector<Eigen::Matrix3d> c_gb;
  ThrustProfile& p = r.profile;
  double downrange = 0.0;
  Eigen::Vector3d previous_horizontal = Eigen::Vector3d::Zero();
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!fitted[k]) {
      ++dropped;
      continue;
    }
    const double time = grid[k].time;
    const earth::GeodeticPoint gp = env.earth.locate(rg[k]);
    const Eigen::Matrix3d c_ng = gp.ned_from_ecef();
    const Eigen::Vector3d v_ned = c_ng * vg[k];
    const atmosphere::Sample air = atmosphere::sample(env.atmosphere, gp.altitude);
    const atmosphere::Wind wind = env.wind.sample(gp.altitude);
    const Eigen::Vector3d v_air = vg[k] - c_ng.transpose() * Eigen::Vector3d(wind.north, wind.east, 0.0);
    const double airspeed = v_air.norm();
    const double q = 0.5 * air.density * env.density_scale * airspeed * airspeed;
    const double mach = airspeed / air.speed_of_sound;
    ForcePoint f;
    f.time = time;
    f.specific_force = ag[k] + 2.0 * w.cross(vg[k]) + w.cross(w.cross(rg[k])) - gravity::acceleration(env.gravity, rg[k]);
    f.pressure = air.pressure;
    const Eigen::Vector3d u = airspeed > 0.0 ? Eigen::Vector3d(v_air / airspeed) : Eigen::Vector3d(gp.up());
    double drag = 0.0;
    if (r.attitude_used) {
      const Eigen::Matrix3d cgb = attitude_at(track, time).toRotationMatrix();
      c_gb.push_back(cgb);
      dynamics::FlightConditions fc;
      fc.v_air_b = cgb.transpose() * v_air;
      fc.airspeed = airspeed;
      fc.dynamic_pressure = q;
      fc.mach = mach;
      // The fields aero_body_wrench reads (the air velocity in B, its speed, q, Mach).
      f.aero_force = cgb * aero_force_b(vehicle, time, fc);
      drag = -f.aero_force.dot(u);
      // The error of f along the thrust, taken along the body axis (the thrust's direction but
      // for the gimbal angle).
      f.specific_force_sd = asd[k].cwiseProduct(cgb.col(0)).norm();
    } else {
      drag = zero_lift_drag_force(vehicle, time, mach, q);
      f.aero_force = -drag * u;
      f.direction = u;
      f.specific_force_sd = asd[k].cwiseProduct(u).norm();
    }
    points.push_back(f);
    // The kinematic columns.
    const double speed = vg[k].norm();
    const Eigen::Vector3d horizontal(v_ned.x(), v_ned.y(), 0.0);
    if (!p.time.empty()) downrange += 0.5 * (time - p.time.back()) * (horizontal.norm() + previous_horizontal.norm());
    previous_horizontal = horizontal;
    p.time.push_back(time);
    p.segment.push_back(grid[k].segment);
    p.drag.push_back(drag);
    p.dynamic_pressure.push_back(q);
    p.mach.push_back(mach);
    p.pressure.push_back(air.pressure);
    p.flight_path_angle.push_back(speed > 0.0 ? std::asin(std::clamp(-v_ned.z() / speed, -1.0, 1.0)) : 0.0);
    p.downrange.push_back(downrange);
    p.acceleration.push_back(r.attitude_used ? f.specific_force.dot(c_gb.back().col(0)) : f.specific_force.dot(u));
    SpeedAltitudeSeries& s = r.series;
    s.time.push_back(time);
    s.segment.push_back(grid[k].segment);
    s.speed.push_back(speed);
    s.speed_rate.push_back(speed > 0.0 ? ag[k].dot(vg[k]) / speed : 0.0);
    s.speed_rate_sd.push_back(speed > 0.0 ? asd[k].cwiseProduct(vg[k] / speed).norm() : 0.0);
    s.altitude.push_back(gp.altitude);
    s.climb_rate.push_back(-v_ned.z());
    s.climb_rate_sd.push_back(0.0);
  }
  if (dropped > 0) r.warnings.push_back(std::to_string(dropped) + " grid points without enough samples in their window were left out");
  if (points.size() < 2) throw std::invalid_argument("too few samples for the smoothing window: no two grid points could be fitted");

  const MassHistory h = mass_recursion(points, vehicle, {o.liftoff_mass_sd, o.max_step});
  set_mass_history(p, h);
  r.thrust_vector = h.thrust_vector;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d total = h.mass[k] * points[k].specific_force - points[k].aero_force;
    if (r.attitude_used) {
      const double tn = h.thrust_vector[k].norm();
      r.thrust_angle.push_back(tn > 0.0 ? std::acos(std::clamp(h.thrust_vector[k].dot(c_gb[k].col(0)) / tn, -1.0, 1.0)) : nan);
      r.lateral_force.push_back(0.0);
    } else {
      r.thrust_angle.push_back(nan);
      r.lateral_force.push_back((total - total.dot(points[k].direction) * points[k].direction).norm());
    }
  }
  return r;
}

}  // namespace fp::reconstruction
