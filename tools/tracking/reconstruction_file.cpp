#include "tracking/reconstruction_file.hpp"

#include <H5Cpp.h>

#include "output/h5_helpers.hpp"
#include "output/version.hpp"

namespace fp::tracking {
namespace {

void column(H5::Group& g, const std::string& name, const std::vector<double>& v, const std::string& units,
            const std::string& description) {
  output::write_matrix(g, name, v, v.size(), 1, units, description);
}

}  // namespace

void write_reconstruction(const std::string& path, const Reconstruction& r, const ReconstructionInputs& in) {
  H5::H5File f(path, H5F_ACC_TRUNC);
  H5::Group root = f.openGroup("/");
  output::write_attribute(root, "software_version", output::kVersion);
  output::write_attribute(root, "track", in.track);
  output::write_attribute(root, "track_format", in.format);
  output::write_attribute(root, "vehicle", in.vehicle);
  output::write_attribute(root, "inversion", r.kind);
  output::write_attribute(root, "speed_bandwidth_s", r.smoothing.speed.bandwidth);
  output::write_attribute(root, "altitude_bandwidth_s", r.smoothing.altitude.bandwidth);
  output::write_attribute(root, "launch_azimuth_rad", r.azimuth);
  output::write_attribute(root, "liftoff_mass_kg", r.schedule.liftoff_mass());
  if (r.fitted) {
    output::write_attribute(root, "fitted", r.fitted->what);
    output::write_attribute(root, "fitted_value", r.fitted->value);
    output::write_attribute(root, "fitted_sd", r.fitted->sd);
    output::write_attribute(root, "fitted_nominal", r.fitted->nominal);
    output::write_attribute(root, "fitted_propellant_kg", r.fitted->target);
  }
  output::write_strings(root, "assumptions", r.assumptions, "what the reconstruction assumed where the data is silent");
  output::write_strings(root, "warnings", r.warnings, "what the reconstruction noticed");

  const reconstruction::ThrustProfile& tp = r.profile;
  std::vector<double> lower, upper, segment;
  for (std::size_t k = 0; k < tp.time.size(); ++k) {
    lower.push_back(tp.thrust[k] - 1.96 * tp.thrust_sd[k]);
    upper.push_back(tp.thrust[k] + 1.96 * tp.thrust_sd[k]);
    segment.push_back(static_cast<double>(tp.segment[k]));
  }
  H5::Group thrust = f.createGroup("/thrust");
  column(thrust, "time", tp.time, "s", "time after liftoff");
  column(thrust, "magnitude", tp.thrust, "N", "thrust at ambient pressure along the velocity (zero angle of attack)");
  column(thrust, "sd", tp.thrust_sd, "N", "1-sigma of the thrust: data noise and mass (planar_inversion.hpp)");
  column(thrust, "lower", lower, "N", "95 % band, lower: magnitude - 1.96 sd");
  column(thrust, "upper", upper, "N", "95 % band, upper: magnitude + 1.96 sd");
  column(thrust, "vacuum", tp.vacuum_thrust, "N", "vacuum thrust: magnitude + p_a A_e of the burning nozzles");
  column(thrust, "segment", segment, "1", "segment between breaks (a break between two values)");
  if (!r.thrust_vector.empty()) {
    std::vector<double> flat;
    for (const Eigen::Vector3d& v : r.thrust_vector) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
    output::write_matrix(thrust, "vector", flat, r.thrust_vector.size(), 3, "N", "thrust vector in ECEF");
    column(thrust, "angle_from_body_axis", r.thrust_angle, "rad", "thrust's angle from the body X axis (NaN without attitude)");
    column(thrust, "lateral_force", r.lateral_force, "N",
           "force normal to the assumed thrust direction that the zero-angle-of-attack assumption leaves (0 with attitude)");
  }
  column(root, "mass", tp.mass, "kg", "vehicle mass (thesis Eq. 4-5), at /thrust/time");
  column(root, "mass_sd", tp.mass_sd, "kg", "1-sigma of the mass");
  column(root, "mass_flow", tp.mass_flow, "kg/s", "propellant mass flow T_vac / (g0 Isp_vac)");

  H5::Group kin = f.createGroup("/kinematics");
  const reconstruction::SpeedAltitudeSeries& s = r.smoothing.series;
  column(kin, "speed", s.speed, "m/s", "smoothed Earth-relative speed");
  column(kin, "speed_rate", s.speed_rate, "m/s^2", "its rate");
  column(kin, "speed_rate_sd", s.speed_rate_sd, "m/s^2", "1-sigma of the rate");
  column(kin, "altitude", s.altitude, "m", "smoothed altitude");
  column(kin, "climb_rate", s.climb_rate, "m/s", "its rate");
  column(kin, "climb_rate_sd", s.climb_rate_sd, "m/s", "1-sigma of the rate");
  column(kin, "flight_path_angle", tp.flight_path_angle, "rad", "asin((dh/dt)/V); pi/2 below the vertical-flight speed");
  column(kin, "downrange", tp.downrange, "m", "integral of V cos(gamma)");
  column(kin, "dynamic_pressure", tp.dynamic_pressure, "Pa", "0.5 rho V^2 (no wind)");
  column(kin, "mach", tp.mach, "1", "V / speed of sound");
  column(kin, "drag", tp.drag, "N", "zero-lift drag of the attached bodies");
  column(kin, "specific_force", tp.acceleration, "m/s^2", "dV/dt - g_eff . u: (thrust - drag) / mass");

  H5::Group ev = f.createGroup("/events");
  std::vector<double> kt, kj, ks;
  for (const reconstruction::Kink& k : r.smoothing.kinks) {
    kt.push_back(k.time);
    kj.push_back(k.jump);
    ks.push_back(k.jump_sd);
  }
  column(ev, "kink_time", kt, "s", "kinks of the speed (steps of the acceleration) kept as breaks");
  column(ev, "kink_jump", kj, "m/s^2", "the acceleration's step there");
  column(ev, "kink_jump_sd", ks, "m/s^2", "its 1-sigma");
  column(ev, "breaks", r.smoothing.breaks, "s", "every segment start after the first (gaps and kinks)");

  H5::Group burns = f.createGroup("/burns");
  std::vector<std::string> names;
  std::vector<double> ni, nb, ig, bo, ig_data, fromdata, load, used, scale, stretch, residual, isp;
  for (std::size_t k = 0; k < r.burns.size(); ++k) {  // a burn window per motor, in the schedule's order
    const BurnWindow& b = r.burns[k];
    names.push_back(b.motor);
    ni.push_back(b.nominal_ignition);
    nb.push_back(b.nominal_burnout);
    ig.push_back(b.ignition);
    bo.push_back(b.burnout);
    fromdata.push_back(b.burnout_from_data ? 1.0 : 0.0);
    ig_data.push_back(b.ignition_from_data ? 1.0 : 0.0);
    load.push_back(b.propellant);
    used.push_back(b.consumed);
    scale.push_back(b.scale);
    isp.push_back(r.schedule.motors[k].isp_vacuum);
    stretch.push_back(b.stretch);
    residual.push_back(b.shape_residual);
  }
  output::write_strings(burns, "motor", names, "motor name");
  column(burns, "nominal_ignition", ni, "s", "from the vehicle file");
  column(burns, "nominal_burnout", nb, "s", "from the vehicle file (curve end, cutoff or depletion)");
  column(burns, "ignition", ig, "s", "as used");
  column(burns, "burnout", bo, "s", "as used");
  column(burns, "ignition_from_data", ig_data, "1", "1: moved to a kink of the speed");
  column(burns, "burnout_from_data", fromdata, "1", "1: moved to a kink of the speed");
  column(burns, "propellant", load, "kg", "loaded (vehicle file)");
  column(burns, "consumed", used, "kg", "burnt, reconstructed (Eq. 4-5)");
  column(burns, "isp_vacuum", isp, "s", "vacuum Isp as used (the vehicle file's, or the --fit-isp estimate)");
  column(burns, "scale", scale, "1", "T_vac(tau) = scale F(tau / stretch) against the file's curve F: the thrust dispersion's scale");
  column(burns, "stretch", stretch, "1", "the burn's length over the file's");
  column(burns, "shape_residual", residual, "1", "rms of T_vac - scale F(tau / stretch) over its mean");

  H5::Group curves = f.createGroup("/thrust_curve");
  for (std::size_t k = 0; k < r.burns.size(); ++k) {
    const auto curve = thrust_curve_of(r, k, in.curve_step);
    std::vector<double> flat;
    for (const auto& [t, v] : curve) {
      flat.push_back(t);
      flat.push_back(v);
    }
    output::write_matrix(curves, r.burns[k].motor, flat, curve.size(), 2, "s, N",
                         "[time from ignition, vacuum thrust]: a launch config's motor thrust_curve");
  }
}

}  // namespace fp::tracking
