// footprint reconstruct: a flight's thrust profile from its track (thesis Ch. 4; reconstruct.hpp).
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/safe_output.hpp"
#include "config/launch_config.hpp"
#include "tracking/reconstruct.hpp"
#include "tracking/reconstruction_file.hpp"
#include "tracking/trajectory_h5.hpp"
#include "tracking/webcast_telemetry.hpp"
#include "vehicle/launch_setup.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string format_of(const std::string& track, const std::string& given) {
  if (!given.empty()) {
    if (given != "webcast" && given != "csv" && given != "h5")
      throw std::runtime_error("--format: '" + given + "' is not a known track format (webcast, csv, h5)");
    return given;
  }
  if (track.ends_with(".json")) return "webcast";
  if (track.ends_with(".csv")) return "csv";
  if (track.ends_with(".h5") || track.ends_with(".hdf5")) return "h5";
  throw std::runtime_error(track + ": cannot tell the track's format from its name; give --format webcast|csv|h5");
}

void print_summary(const tracking::Reconstruction& r) {
  const auto& p = r.profile;
  std::printf("bandwidths: speed %.2f s, altitude %.2f s (h-block cross-validation unless given)\n",
              r.smoothing.speed.bandwidth, r.smoothing.altitude.bandwidth);
  std::printf("kinks of the speed (acceleration steps), kept as breaks:\n");
  for (const auto& k : r.smoothing.kinks)
    std::printf("  t = %8.2f s  step %+8.2f m/s^2  (sd %.2f)\n", k.time, k.jump, k.jump_sd);
  std::printf("burns:\n");
  for (const auto& b : r.burns)
    std::printf("  %-16s %7.1f-%7.1f s (file %7.1f-%7.1f s%s%s)  propellant burnt %9.0f of %9.0f kg\n", b.motor.c_str(),
                b.ignition, b.burnout, b.nominal_ignition, b.nominal_burnout, b.ignition_from_data ? "; ignition from data" : "",
                b.burnout_from_data ? "; cutoff from data" : "", b.consumed, b.propellant);
  for (const auto& b : r.burns)
    if (std::isnan(b.scale))
      std::printf("  %-16s not in the data\n", b.motor.c_str());
    else
      std::printf("  %-16s against the file's curve: scale %.4f, stretch %.4f (shape residual %.1f %%)\n", b.motor.c_str(),
                  b.scale, b.stretch, 100.0 * b.shape_residual);
  if (r.liftoff_mass_sd == 0.0)
    std::printf("band: the data's noise only (no --liftoff-mass-sd given)\n");
  for (const auto& b : r.burns) {
    // Mean thrust from 5 to 10 s into each burn (past the ignition transient), with the mean of
    // its 1-sigma (the errors are correlated over the bandwidth: the mean's sigma is not smaller).
    double sum = 0, sd = 0;
    int n = 0;
    for (std::size_t k = 0; k < p.time.size(); ++k)
      if (p.time[k] >= b.ignition + 5.0 && p.time[k] <= b.ignition + 10.0 && p.time[k] < b.burnout) {
        sum += p.thrust[k];
        sd += p.thrust_sd[k];
        ++n;
      }
    if (n > 0)
      std::printf("  %-16s thrust 5-10 s after ignition: %.0f kN +- %.0f kN (1 sigma)\n", b.motor.c_str(), sum / n / 1e3,
                  sd / n / 1e3);
  }
  if (r.fitted)
    std::printf("estimated %s: %.6g +- %.2g (1 sigma, data), vehicle file %.6g; %s burns %.0f kg (%d inversions)\n",
                r.fitted->what.c_str(), r.fitted->value, r.fitted->sd, r.fitted->nominal,
                r.fitted->what == "liftoff_mass" ? "the fitted motor" : "it", r.fitted->target, r.fitted->evaluations);
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());
}

// Each motor's vacuum thrust as a launch config's `thrust_curve` (vehicle_parts.cpp), in
// flow style, with where it came from.
void write_curves(const std::string& path, const tracking::Reconstruction& r, const std::string& track,
                  const std::string& vehicle, double step, const std::vector<std::string>& inputs) {
  SafeOutput file(path, inputs);
  std::FILE* f = std::fopen(file.temporary().c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  std::fprintf(f, "# Vacuum thrust (N) against time from ignition (s), reconstructed by footprint reconstruct\n"
                  "# from %s with %s; paste a motor's thrust_curve in place of thrust and burn_time.\n",
               track.c_str(), vehicle.c_str());
  for (std::size_t k = 0; k < r.burns.size(); ++k) {
    const auto curve = tracking::thrust_curve_of(r, k, step);
    std::fprintf(f, "%s:  # ignition %.2f s, burnout %.2f s, propellant burnt %.0f kg\n  thrust_curve: [", r.burns[k].motor.c_str(),
                 r.burns[k].ignition, r.burns[k].burnout, r.burns[k].consumed);
    for (std::size_t i = 0; i < curve.size(); ++i)
      std::fprintf(f, "%s[%.3f, %.0f]", i == 0 ? "" : (i % 6 == 0 ? ",\n    " : ", "), curve[i].first, curve[i].second);
    std::fprintf(f, "]\n");
  }
  const bool written = std::fclose(f) == 0;
  if (!written) throw std::runtime_error(path + ": write failed");
  file.commit();
}

}  // namespace

int reconstruct(const std::vector<std::string>& args) {
  std::string track, vehicle_path, out, format, curves_path, fit_mass_motor, fit_isp_motor;
  std::vector<std::string> sets;
  std::vector<double> breaks;
  tracking::ReconstructOptions o;
  double bandwidth = 0, azimuth_deg = -1, speed_quantum = -1, altitude_quantum = -1, curve_step = 1.0;
  bool no_kinks = false, no_attitude = false;
  po::options_description opts(
      "usage: footprint reconstruct TRACK --vehicle LAUNCH.yaml --out RECON.h5 [options]\n"
      "The thrust profile of a tracked flight (thesis Ch. 4): the track smoothed with its breaks\n"
      "(gaps, and the kinks of the speed where the thrust steps), the forces other than thrust from\n"
      "the vehicle's models, the mass by the thesis's recursion with a pressure-dependent Isp, a 95 %\n"
      "band from the data's noise and the liftoff mass. TRACK: webcast telemetry JSON\n"
      "{\"time\": [s], \"velocity\": [m/s], \"altitude\": [km]} (Earth-relative speed and altitude: the planar\n"
      "inversion), a tracking table CSV (time,x,y,z[,vx,vy,vz][,qw,qx,qy,qz], ECEF or ECI) or a footprint\n"
      "simulate file of a launch (.h5): the 3-D inversion, with the attitude where the track has it.\n\noptions");
  opts.add_options()("help,h", "show this help")("vehicle", po::value<std::string>(&vehicle_path), "launch config of the vehicle")(
      "out,o", po::value<std::string>(&out), "HDF5 output")("format", po::value<std::string>(&format),
                                                          "track format: webcast, csv, h5 (default from the file name)")(
      "no-attitude", po::bool_switch(&no_attitude), "state tracks: ignore their attitude (zero angle of attack)")(
      "set", po::value<std::vector<std::string>>(&sets)->composing(), "override a vehicle-file value: key.path=value")(
      "step", po::value<double>(&o.smoothing.step)->default_value(0.5), "s between output points")(
      "bandwidth", po::value<double>(&bandwidth), "s: fix both series' smoothing half-width (default: cross-validated)")(
      "break", po::value<std::vector<double>>(&breaks)->composing(), "s: a break time to keep (repeatable)")(
      "no-kinks", po::bool_switch(&no_kinks), "do not look for kinks (only gaps and --break split the track)")(
      "min-step", po::value<double>(&o.smoothing.kinks.min_jump)->default_value(2.0),
      "m/s^2: the smallest acceleration step kept as a break")(
      "kink-sigma", po::value<double>(&o.smoothing.kinks.z)->default_value(5.0), "standard errors a kink must exceed")(
      "speed-quantum", po::value<double>(&speed_quantum), "m/s: the speed reading's step (webcast default 1 km/h)")(
      "altitude-quantum", po::value<double>(&altitude_quantum), "m: the altitude reading's step (webcast default 100 m)")(
      "liftoff-mass-sd", po::value<double>(&o.liftoff_mass_sd)->default_value(0.0), "kg: 1-sigma of the liftoff mass")(
      "vertical-below", po::value<double>(&o.vertical_below)->default_value(50.0), "m/s: vertical flight below this speed")(
      "event-window", po::value<double>(&o.event_window)->default_value(45.0),
      "s: move a nominal burnout to a kink this near (0: keep the file's)")(
      "azimuth", po::value<double>(&azimuth_deg), "deg: launch azimuth (default: the launch config's yaw)")(
      "curve-step", po::value<double>(&curve_step)->default_value(1.0), "s between thrust_curve points")(
      "curves", po::value<std::string>(&curves_path), "YAML file of each motor's reconstructed thrust_curve, to paste")(
      "fit-liftoff-mass", po::value<std::string>(&fit_mass_motor),
      "MOTOR: estimate the liftoff mass that makes MOTOR burn its load (or --fit-propellant) by its cutoff")(
      "fit-isp", po::value<std::string>(&fit_isp_motor), "MOTOR: estimate MOTOR's vacuum Isp (its mass flow) the same way")(
      "fit-propellant", po::value<double>(&o.fit_propellant), "kg the fitted motor burns (default: its load, a burn to depletion)");
  const auto vm = parse_command(args, opts, {{"track", po::value<std::string>(&track)}});
  if (!vm) return 0;
  if (track.empty()) throw std::runtime_error("expected TRACK (see footprint reconstruct --help)");
  if (vehicle_path.empty()) throw std::runtime_error("expected --vehicle LAUNCH.yaml: the reconstruction needs the vehicle's masses and motors");
  if (out.empty()) throw std::runtime_error("expected --out RECON.h5");
  for (const auto& [name, v] : {std::pair<const char*, double>{"--step", o.smoothing.step}, {"--curve-step", curve_step}})
    if (!(v > 0.0) || !std::isfinite(v)) throw std::runtime_error(std::string(name) + " must be a positive number of seconds");
  if (vm->count("bandwidth") && !(bandwidth > 0.0)) throw std::runtime_error("--bandwidth must be > 0 s");
  if (!(o.liftoff_mass_sd >= 0.0)) throw std::runtime_error("--liftoff-mass-sd must be >= 0 kg");
  check_output(out, {track, vehicle_path});
  if (!curves_path.empty()) check_output(curves_path, {track, vehicle_path, out});

  format = format_of(track, format);
  const config::AnySpec any = config::load_any(vehicle_path, sets);
  const auto* launch = std::get_if<vehicle::LaunchSpec>(&any);
  if (!launch)
    throw std::runtime_error(vehicle_path + ": not a launch config (no vehicle section): the reconstruction needs the vehicle's motors and masses");
  const vehicle::PreparedLaunch prepared = vehicle::prepare_launch(*launch);

  const bool webcast = format == "webcast";
  o.smoothing.speed_quantum = speed_quantum >= 0 ? speed_quantum : (webcast ? 1.0 / 3.6 : 0.0);
  o.smoothing.altitude_quantum = altitude_quantum >= 0 ? altitude_quantum : (webcast ? 100.0 : 0.0);
  o.use_attitude = !no_attitude;
  if (!fit_mass_motor.empty() && !fit_isp_motor.empty()) throw std::runtime_error("give --fit-liftoff-mass or --fit-isp, not both");
  if (!fit_mass_motor.empty()) {
    o.fit = tracking::ReconstructOptions::Fit::liftoff_mass;
    o.fit_motor = fit_mass_motor;
  } else if (!fit_isp_motor.empty()) {
    o.fit = tracking::ReconstructOptions::Fit::isp;
    o.fit_motor = fit_isp_motor;
  } else if (vm->count("fit-propellant")) {
    throw std::runtime_error("--fit-propellant needs --fit-liftoff-mass or --fit-isp");
  }
  if (vm->count("fit-propellant") && !(o.fit_propellant > 0.0)) throw std::runtime_error("--fit-propellant must be > 0 kg");
  o.smoothing.speed_bandwidth = o.smoothing.altitude_bandwidth = bandwidth;
  o.smoothing.breaks = breaks;
  o.smoothing.find_kinks = !no_kinks;
  if (vm->count("azimuth")) o.azimuth = azimuth_deg * kDeg;
  std::size_t samples = 0;
  // The steps against what the track can resolve: a millisecond at the finest, and at most a
  // million points over its span (a step of 1e-300 s would allocate without end).
  const auto check_steps = [&](const std::vector<double>& time) {
    if (time.size() < 2) return;
    const double span = time.back() - time.front();
    const double finest = std::max(1e-3, span / 1e6);
    for (const auto& [name, v] : {std::pair<const char*, double>{"--step", o.smoothing.step}, {"--curve-step", curve_step}})
      if (v < finest) {
        char b[256];
        std::snprintf(b, sizeof b, "%s %g s is finer than the track resolves: at least %g s (1 ms, and at most 10^6 points "
                      "over its %g s)", name, v, finest, span);
        throw std::runtime_error(b);
      }
  };
  const tracking::Reconstruction r = [&] {
    if (webcast) {
      const tracking::SpeedAltitudeTrack data = tracking::read_webcast_telemetry(track);
      samples = data.time.size();
      check_steps(data.time);
      return tracking::reconstruct(data, track, *launch, prepared, o);
    }
    const tracking::StateTrack data = format == "csv" ? tracking::read_tracking_csv(track) : tracking::read_trajectory_h5(track);
    samples = data.time.size();
    check_steps(data.time);
    return tracking::reconstruct(data, track, *launch, prepared, o);
  }();

  SafeOutput file(out, {track, vehicle_path});
  tracking::write_reconstruction(file.temporary(), r, {track, vehicle_path, format, curve_step});
  file.commit();
  if (!curves_path.empty()) write_curves(curves_path, r, track, vehicle_path, curve_step, {track, vehicle_path, out});
  std::printf("reconstructed %zu points from %zu samples of %s with %s (%s)\n", r.profile.time.size(), samples,
              track.c_str(), prepared.vehicle->name.c_str(), r.kind.c_str());
  print_summary(r);
  std::printf("%s\n", out.c_str());
  return 0;
}

}  // namespace fp::cli
