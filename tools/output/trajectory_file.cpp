#include "output/trajectory_file.hpp"

#include <numbers>
#include <stdexcept>

#include "mission/derived.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "time/epoch.hpp"

namespace fp::output {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;


void write_history(H5::Group& g, const mission::Simulation& sim, const mission::RunResult& run) {
  const std::size_t n = run.history.size();
  std::vector<double> t, lat, lon, alt, mach, q, alpha, beta, talpha, speed, fpa, heading;
  std::vector<double> ri, rg, vi, vg, quat, euler, rate;
  for (const auto& s : run.history) {
    const mission::Derived d = mission::derive(sim, s.t, s.x);
    t.push_back(d.t);
    lat.push_back(d.geodetic.latitude * kDeg);
    lon.push_back(d.geodetic.longitude * kDeg);
    alt.push_back(d.geodetic.altitude);
    mach.push_back(d.mach);
    q.push_back(d.dynamic_pressure);
    alpha.push_back(d.alpha * kDeg);
    beta.push_back(d.sideslip * kDeg);
    talpha.push_back(d.total_alpha * kDeg);
    speed.push_back(d.speed_g);
    fpa.push_back(d.flight_path_angle * kDeg);
    heading.push_back(d.heading * kDeg);
    ri.insert(ri.end(), d.r_i.data(), d.r_i.data() + 3);
    rg.insert(rg.end(), d.r_g.data(), d.r_g.data() + 3);
    vi.insert(vi.end(), d.v_i.data(), d.v_i.data() + 3);
    vg.insert(vg.end(), d.v_g.data(), d.v_g.data() + 3);
    quat.insert(quat.end(), d.q.data(), d.q.data() + 4);
    euler.insert(euler.end(), {d.euler.yaw * kDeg, d.euler.pitch * kDeg, d.euler.bank * kDeg});
    rate.insert(rate.end(), d.body_rate.data(), d.body_rate.data() + 3);
  }
  write_matrix(g, "time", t, n, 1, "s", "time from the epoch");
  write_matrix(g, "position_i", ri, n, 3, "m", "CM position in the inertial frame I (GCRS)");
  write_matrix(g, "position_g", rg, n, 3, "m", "CM position in the Earth-fixed frame G (ITRF/ECEF)");
  write_matrix(g, "latitude", lat, n, 1, "deg", "geodetic latitude");
  write_matrix(g, "longitude", lon, n, 1, "deg", "longitude");
  write_matrix(g, "altitude", alt, n, 1, "m", "height above the Earth surface (ellipsoid or sphere)");
  write_matrix(g, "velocity_i", vi, n, 3, "m/s", "inertial velocity in I");
  write_matrix(g, "velocity_g", vg, n, 3, "m/s", "Earth-relative velocity in G");
  write_matrix(g, "quaternion", quat, n, 4, "1", "q0..q3 (scalar first) of B relative to V");
  write_matrix(g, "euler", euler, n, 3, "deg", "3-2-1 Euler angles yaw, pitch, bank from V to B");
  write_matrix(g, "body_rate", rate, n, 3, "rad/s", "angular velocity of B, in B");
  write_matrix(g, "mach", mach, n, 1, "1", "Mach number of the air-relative velocity");
  write_matrix(g, "dynamic_pressure", q, n, 1, "Pa", "0.5 rho v_air^2");
  write_matrix(g, "alpha", alpha, n, 1, "deg", "angle of attack atan2(w, u) of the air velocity in B");
  write_matrix(g, "sideslip", beta, n, 1, "deg", "sideslip asin(v / V) of the air velocity in B");
  write_matrix(g, "total_alpha", talpha, n, 1, "deg", "angle between body X and the air velocity");
  write_matrix(g, "speed_g", speed, n, 1, "m/s", "Earth-relative speed");
  write_matrix(g, "flight_path_angle", fpa, n, 1, "deg", "Earth-relative flight-path angle");
  write_matrix(g, "heading", heading, n, 1, "deg", "Earth-relative heading from north");
}

void write_events(H5::Group& g, const mission::Simulation& sim, const mission::RunResult& run) {
  const std::size_t n = run.events.size();
  std::vector<double> t, lat, lon, alt, speed, fpa, rg;
  std::vector<std::string> names;
  for (const auto& e : run.events) {
    const mission::Derived d = mission::derive(sim, e.t, e.x);
    names.push_back(e.name);
    t.push_back(e.t);
    lat.push_back(d.geodetic.latitude * kDeg);
    lon.push_back(d.geodetic.longitude * kDeg);
    alt.push_back(d.geodetic.altitude);
    speed.push_back(d.speed_g);
    fpa.push_back(d.flight_path_angle * kDeg);
    rg.insert(rg.end(), d.r_g.data(), d.r_g.data() + 3);
  }
  write_strings(g, "name", names, "event name: start, apogee, impact, end, or a failure status");
  write_matrix(g, "time", t, n, 1, "s", "event time from the epoch");
  write_matrix(g, "latitude", lat, n, 1, "deg", "geodetic latitude");
  write_matrix(g, "longitude", lon, n, 1, "deg", "longitude");
  write_matrix(g, "altitude", alt, n, 1, "m", "height above the surface");
  write_matrix(g, "speed_g", speed, n, 1, "m/s", "Earth-relative speed");
  write_matrix(g, "flight_path_angle", fpa, n, 1, "deg", "Earth-relative flight-path angle");
  write_matrix(g, "position_g", rg, n, 3, "m", "ECEF position");
}

}  // namespace

void write_trajectory(const std::string& path, const mission::Simulation& sim,
                      const mission::RunResult& run, const std::string& mission_name,
                      const std::string& config_text, const std::string& overrides) {
  output::quiet_hdf5();
  try {
    H5::H5File f(path, H5F_ACC_TRUNC);
    write_flight_header(f, {mission_name, propagation::to_string(run.status), run.reason, config_text, overrides,
                            static_cast<double>(run.steps), static_cast<double>(run.rhs_evaluations)});
    H5::Group root = f.openGroup("/");
    write_attribute(root, "epoch_utc", time::format_utc(sim.environment->epoch));
    H5::Group h = f.createGroup("/history");
    write_history(h, sim, run);
    H5::Group e = f.createGroup("/events");
    write_events(e, sim, run);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot write HDF5 file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace fp::output
