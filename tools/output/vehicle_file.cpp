#include "output/vehicle_file.hpp"

#include <Eigen/Geometry>

#include "vehicle/vehicle_system.hpp"

#include <numbers>
#include <stdexcept>

#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"

namespace fp::output {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

template <int N, class V>
void append(std::vector<double>& out, const V& v) {
  for (int i = 0; i < N; ++i) out.push_back(v[i]);
}

}  // namespace

void write_vehicle_flight(H5::Group& f, const dynamics::Environment& env, const vehicle::VehicleRunResult& run,
                          bool with_vehicle, bool with_debris) {
  if (with_vehicle) {
    // The vehicle's history, with what the equations of motion computed at each sample.
    const auto& hist = run.history;
    const std::size_t n = hist.size();
    std::vector<double> t, lat, lon, alt, mach, q, alpha, talpha, speed, fpa, massv, flow, vac;
    std::vector<double> ri, rg, vi, vg, quat, quat_g, euler, rate, cm, inertia, thrust, aerof, gimbal, prop;
    for (const auto& s : hist) {
      const vehicle::VehicleDiagnostics& d = s.diagnostics;
      t.push_back(s.t);
      lat.push_back(d.fc.geodetic.latitude() * kDeg);
      lon.push_back(d.fc.geodetic.longitude() * kDeg);
      alt.push_back(d.fc.geodetic.altitude);
      mach.push_back(d.fc.mach);
      q.push_back(d.fc.dynamic_pressure);
      alpha.push_back(dynamics::angle_of_attack(d.fc) * kDeg);
      talpha.push_back(dynamics::total_alpha(d.fc) * kDeg);
      const Eigen::Vector3d v_ned =
          d.fc.geodetic.ned_from_ecef() * d.fc.v_g;
      speed.push_back(v_ned.norm());
      fpa.push_back(v_ned.norm() > 0 ? std::asin(-v_ned.z() / v_ned.norm()) * kDeg : 0.0);
      massv.push_back(d.mass.mass);
      flow.push_back(d.mass_flow);
      vac.push_back(d.vacuum_thrust);
      append<3>(ri, d.fc.r_i);
      append<3>(rg, d.fc.r_g);
      append<3>(vi, d.fc.v_i);
      append<3>(vg, d.fc.v_g);
      const frames::Quaternion qq = s.x.segment<4>(dynamics::idx::quaternion).normalized();
      append<4>(quat, qq);
      // The attitude in G as a tracking table gives it (the rotation taking body components to
      // G's), for reconstructing the flight from this file (tools/tracking).
      const Eigen::Quaterniond q_gb(Eigen::Matrix3d(env.rotation.c_gi(s.t) * vehicle::c_ib(env, s.x)));
      quat_g.insert(quat_g.end(), {q_gb.w(), q_gb.x(), q_gb.y(), q_gb.z()});
      const frames::EulerAngles e = frames::euler_from_dcm(frames::dcm_from_quaternion(qq));
      euler.insert(euler.end(), {e.yaw * kDeg, e.pitch * kDeg, e.bank * kDeg});
      append<3>(rate, s.x.segment<3>(dynamics::idx::rate));
      append<3>(cm, d.mass.cm);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) inertia.push_back(d.mass.inertia(i, j));
      append<3>(thrust, d.thrust_b);
      append<3>(aerof, d.aero_force_b);
      gimbal.insert(gimbal.end(), {s.x[vehicle::kGimbal] * kDeg, s.x[vehicle::kGimbal + 1] * kDeg});
      append<vehicle::kMaxTanks>(prop, s.x.segment<vehicle::kMaxTanks>(vehicle::kPropellant));
    }
    H5::Group g = f.createGroup("vehicle");
    write_matrix(g, "time", t, n, 1, "s", "time from liftoff (the epoch)");
    write_matrix(g, "position_i", ri, n, 3, "m", "CM position in I (GCRS)");
    write_matrix(g, "position_g", rg, n, 3, "m", "CM position in G (ITRF/ECEF)");
    write_matrix(g, "latitude", lat, n, 1, "deg", "geodetic latitude");
    write_matrix(g, "longitude", lon, n, 1, "deg", "longitude");
    write_matrix(g, "altitude", alt, n, 1, "m", "height above the ellipsoid");
    write_matrix(g, "velocity_i", vi, n, 3, "m/s", "inertial velocity in I");
    write_matrix(g, "velocity_g", vg, n, 3, "m/s", "Earth-relative velocity in G");
    write_matrix(g, "quaternion", quat, n, 4, "1", "q0..q3 of B relative to V");
    write_matrix(g, "attitude_g", quat_g, n, 4, "1",
                 "w, x, y, z of the rotation taking B components to G (ECEF) components");
    write_matrix(g, "euler", euler, n, 3, "deg", "3-2-1 yaw, pitch, bank from V to B");
    write_matrix(g, "body_rate", rate, n, 3, "rad/s", "angular velocity of B in B");
    write_matrix(g, "mach", mach, n, 1, "1", "Mach number");
    write_matrix(g, "dynamic_pressure", q, n, 1, "Pa", "dynamic pressure");
    write_matrix(g, "alpha", alpha, n, 1, "deg", "angle of attack");
    write_matrix(g, "total_alpha", talpha, n, 1, "deg", "total angle of attack");
    write_matrix(g, "speed_g", speed, n, 1, "m/s", "Earth-relative speed");
    write_matrix(g, "flight_path_angle", fpa, n, 1, "deg", "Earth-relative flight-path angle");
    write_matrix(g, "mass", massv, n, 1, "kg", "vehicle mass");
    write_matrix(g, "cm", cm, n, 3, "m", "CM in B from the nose tip (x = -station)");
    write_matrix(g, "inertia", inertia, n, 9, "kg m^2", "inertia tensor about the CM, B axes, row-major");
    write_matrix(g, "mass_flow", flow, n, 1, "kg/s", "propellant mass flow, all motors");
    write_matrix(g, "vacuum_thrust", vac, n, 1, "N", "vacuum thrust, all motors");
    write_matrix(g, "thrust_b", thrust, n, 3, "N", "thrust force in B");
    write_matrix(g, "aero_force_b", aerof, n, 3, "N", "aerodynamic force in B (drag and normal force)");
    write_matrix(g, "gimbal", gimbal, n, 2, "deg", "TVC actuator pitch and yaw angles");
    write_matrix(g, "propellant", prop, n, vehicle::kMaxTanks, "kg", "propellant remaining per tank");

    H5::Group tl = f.createGroup("timeline");
    std::vector<std::string> names;
    std::vector<double> tt, tlat, tlon, talt, tspeed;
    for (const auto& e : run.timeline) {
      const dynamics::FlightConditions fc = dynamics::flight_conditions(env, e.t, e.x);
      names.push_back(e.name);
      tt.push_back(e.t);
      tlat.push_back(fc.geodetic.latitude() * kDeg);
      tlon.push_back(fc.geodetic.longitude() * kDeg);
      talt.push_back(fc.geodetic.altitude);
      tspeed.push_back(fc.v_g.norm());
    }
    write_strings(tl, "name", names, "timeline entry: liftoff, burnout, jettison, ignition, failure, orbit, impact ...");
    write_matrix(tl, "time", tt, tt.size(), 1, "s", "event time");
    write_matrix(tl, "latitude", tlat, tt.size(), 1, "deg", "geodetic latitude");
    write_matrix(tl, "longitude", tlon, tt.size(), 1, "deg", "longitude");
    write_matrix(tl, "altitude", talt, tt.size(), 1, "m", "height above the ellipsoid");
    write_matrix(tl, "speed_g", tspeed, tt.size(), 1, "m/s", "Earth-relative speed");
  }
  if (with_debris) {
    H5::Group dg = f.createGroup("debris");
    for (const auto& d : run.debris) {
      H5::Group b = dg.createGroup(d.name);
      write_body_history(b, env, d.run);
      write_attribute(b, "mass", d.separation.mass.mass);
    }
  }
}

void write_body_history(H5::Group& b, const dynamics::Environment& env, const mission::RunResult& run) {
  std::vector<double> bt, blat, blon, balt, speed, quat, rate;
  for (const auto& s : run.history) {
    const dynamics::FlightConditions fc = dynamics::flight_conditions(env, s.t, s.x);
    bt.push_back(s.t);
    blat.push_back(fc.geodetic.latitude() * kDeg);
    blon.push_back(fc.geodetic.longitude() * kDeg);
    balt.push_back(fc.geodetic.altitude);
    speed.push_back(fc.v_g.norm());
    append<4>(quat, s.x.segment<4>(dynamics::idx::quaternion).normalized());
    append<3>(rate, s.x.segment<3>(dynamics::idx::rate));
  }
  const std::size_t n = bt.size();
  write_matrix(b, "time", bt, n, 1, "s", "time from liftoff");
  write_matrix(b, "latitude", blat, n, 1, "deg", "geodetic latitude");
  write_matrix(b, "longitude", blon, n, 1, "deg", "longitude");
  write_matrix(b, "altitude", balt, n, 1, "m", "height above the ellipsoid");
  write_matrix(b, "speed_g", speed, n, 1, "m/s", "Earth-relative speed");
  write_matrix(b, "quaternion", quat, n, 4, "1", "q0..q3 of B relative to V");
  write_matrix(b, "body_rate", rate, n, 3, "rad/s", "angular velocity of B in B");
  write_attribute(b, "status", propagation::to_string(run.status));
}

void write_launch(const std::string& path, const dynamics::Environment& env,
                  const vehicle::VehicleRunResult& run, const std::string& mission_name,
                  const std::string& config_text, const std::string& overrides) {
  output::quiet_hdf5();
  try {
    H5::H5File f(path, H5F_ACC_TRUNC);
    write_flight_header(f, {mission_name, propagation::to_string(run.status), run.reason, config_text, overrides,
                            static_cast<double>(run.steps), static_cast<double>(run.rhs_evaluations)});
    H5::Group root = f.openGroup("/");
    write_attribute(root, "in_orbit", run.in_orbit ? 1.0 : 0.0);
    write_vehicle_flight(root, env, run);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot write HDF5 file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace fp::output
