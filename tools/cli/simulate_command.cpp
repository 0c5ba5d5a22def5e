#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "cli/campaign_setup.hpp"
#include "cli/commands.hpp"
#include "cli/safe_output.hpp"
#include "config/config_error.hpp"
#include "config/launch_config.hpp"
#include "output/vehicle_file.hpp"
#include "vehicle/launch_setup.hpp"
#include "mission/derived.hpp"
#include "output/trajectory_file.hpp"
#include "time/epoch.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Parsed {
  std::string config, out;
  std::vector<std::string> sets;
  bool help = false;
};

Parsed parse(const std::vector<std::string>& args, const char* name, const char* what, bool with_out) {
  po::options_description opts(std::string("usage: footprint ") + name + " CONFIG [options]\n" + what +
                               "\n\noptions");
  Parsed p;
  opts.add_options()("help,h", "show this help")(
      "set", po::value<std::vector<std::string>>(&p.sets)->composing(),
      "override a config value: key.path=value (repeatable)");
  if (with_out) opts.add_options()("out,o", po::value<std::string>(&p.out), "HDF5 output file");
  po::options_description hidden;
  hidden.add_options()("config", po::value<std::string>(&p.config));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    p.help = true;
  } else if (p.config.empty()) {
    throw std::runtime_error(std::string("missing CONFIG (see footprint ") + name + " --help)");
  }
  return p;
}

void print_event(const mission::Simulation& sim, const mission::EventRecord& e) {
  const mission::Derived d = mission::derive(sim, e.t, e.x);
  std::printf("  %-16s t = %9.3f s  lat %+10.5f  lon %+11.5f  alt %11.1f m  speed %8.1f m/s  fpa %+6.1f deg\n",
              e.name.c_str(), e.t, d.geodetic.latitude * kDeg, d.geodetic.longitude * kDeg,
              d.geodetic.altitude, d.speed_g, d.flight_path_angle * kDeg);
}

}  // namespace

int simulate_launch(const vehicle::LaunchSpec& launch, const config::Document& doc, const Parsed& p) {
  const mission::MissionSpec& ms = launch.mission;
  const vehicle::PreparedLaunch pl = vehicle::prepare_launch(launch);
  const auto& env = pl.environment;
  const auto& model = pl.vehicle;
  const auto t0 = std::chrono::steady_clock::now();
  const vehicle::VehicleRunResult run = vehicle::fly_vehicle(env, model, pl.pad, pl.flight, pl.altitude_breakpoints);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("mission %s (%s), epoch %s\n", ms.name.c_str(), model->name.c_str(), time::format_utc(ms.epoch).c_str());
  std::printf("event timeline:\n");
  for (const auto& e : run.timeline) {
    const dynamics::FlightConditions fc = dynamics::flight_conditions(*env, e.t, e.x);
    const Eigen::Vector3d v_ned = fc.geodetic.ned_from_ecef() * fc.v_g;
    std::printf("  %-26s t = %8.2f s  lat %+9.4f  lon %+10.4f  alt %10.1f m  speed %7.1f m/s  fpa %+6.1f deg\n",
                e.name.c_str(), e.t, fc.geodetic.latitude() * kDeg, fc.geodetic.longitude() * kDeg, fc.geodetic.altitude,
                v_ned.norm(), v_ned.norm() > 0 ? std::asin(-v_ned.z() / v_ned.norm()) * kDeg : 0.0);
    if (e.name == "orbit" || (&e == &run.timeline.back() && !run.impacted)) {
      const vehicle::Orbit o = vehicle::osculating_orbit(fc.r_i, fc.v_i, gravity::gm(env->gravity), env->earth.equatorial_radius());
      std::printf("  %-26s perigee %.1f km, apogee %.1f km, inclination %.2f deg, e %.5f\n", "osculating orbit",
                  o.perigee_altitude / 1e3, o.apogee_altitude / 1e3, o.inclination * kDeg, o.eccentricity);
    }
  }
  for (const auto& d : run.debris) {
    const auto& last = d.run.events.back();
    const dynamics::FlightConditions fc = dynamics::flight_conditions(*env, last.t, last.x);
    std::printf("  %-26s t = %8.2f s  lat %+9.4f  lon %+10.4f  speed %7.1f m/s  (separated at %.1f s, %.0f kg)\n",
                (d.run.impacted ? "impact " + d.name : last.name + " " + d.name).c_str(), last.t,
                fc.geodetic.latitude() * kDeg, fc.geodetic.longitude() * kDeg, fc.v_g.norm(), d.separation.t,
                d.separation.mass.mass);
  }
  std::printf("status %s%s%s; %lld steps, %lld right-hand-side evaluations (vehicle and debris), %.1f ms\n",
              propagation::to_string(run.status).c_str(), run.reason.empty() ? "" : ": ", run.reason.c_str(),
              static_cast<long long>(run.steps), static_cast<long long>(run.rhs_evaluations), wall * 1e3);
  if (!p.out.empty()) {
    std::string overrides;
    for (const auto& s : p.sets) overrides += (overrides.empty() ? "" : "\n") + s;
    SafeOutput file(p.out, {p.config});
    output::write_launch(file.temporary(), *env, run, ms.name, doc.text, overrides);
    file.commit();
    std::printf("wrote %s (%zu samples)\n", p.out.c_str(), run.history.size());
  }
  return run.status == propagation::Status::completed ? 0 : 3;
}

int simulate(const std::vector<std::string>& args) {
  const Parsed p = parse(args, "simulate", "Flies one trajectory, prints its event timeline and writes HDF5.", true);
  if (p.help) return 0;
  if (!p.out.empty()) check_output(p.out, {p.config});  // before the flight, not after
  config::Document doc;
  const config::AnySpec any = config::load_any(p.config, p.sets, &doc);
  if (const auto* launch = std::get_if<vehicle::LaunchSpec>(&any)) return simulate_launch(*launch, doc, p);
  const mission::MissionSpec& spec = std::get<mission::MissionSpec>(any);
  const auto env = mission::build_environment(spec);
  const mission::Simulation sim = mission::build_simulation(spec, env);
  const auto t0 = std::chrono::steady_clock::now();
  const mission::RunResult run = mission::fly(sim, true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("mission %s, epoch %s\n", spec.name.c_str(), time::format_utc(spec.epoch).c_str());
  std::printf("event timeline:\n");
  for (const auto& e : run.events) print_event(sim, e);
  std::printf("status %s%s%s; %lld steps, %lld right-hand-side evaluations, %.2f ms\n",
              propagation::to_string(run.status).c_str(), run.reason.empty() ? "" : ": ",
              run.reason.c_str(), static_cast<long long>(run.steps),
              static_cast<long long>(run.rhs_evaluations), wall * 1e3);
  if (!p.out.empty()) {
    std::string overrides;
    for (const auto& s : p.sets) overrides += (overrides.empty() ? "" : "\n") + s;
    SafeOutput file(p.out, {p.config});
    output::write_trajectory(file.temporary(), sim, run, spec.name, doc.text, overrides);
    file.commit();
    std::printf("wrote %s (%zu samples)\n", p.out.c_str(), run.history.size());
  }
  return run.status == propagation::Status::completed ? 0 : 3;
}

int validate(const std::vector<std::string>& args) {
  const Parsed p = parse(args, "validate", "Checks a config and says what is wrong or that it is fine.", false);
  if (p.help) return 0;
  if (config::is_campaign_file(p.config)) {
    const config::CampaignSpec spec = config::load_campaign(p.config, p.sets);
    const scenarios::CampaignContext ctx = campaign_context(spec);  // refuses, e.g., too few runs for its strata
    std::printf("%s: ok (campaign '%s', %llu runs, %zu failure modes, %zu strata, mission %s)\n", p.config.c_str(),
                spec.name.c_str(), static_cast<unsigned long long>(spec.runs), spec.failures.modes.size(),
                ctx.strata.strata().size(), spec.mission_path.c_str());
    return 0;
  }
  const config::AnySpec any = config::load_any(p.config, p.sets);
  if (const auto* launch = std::get_if<vehicle::LaunchSpec>(&any)) {
    vehicle::initial_mode(launch->vehicle);  // throws if the vehicle has too many motors or elements
    vehicle::prepare_launch(*launch);       // builds the environment and the state on the pad
    std::printf("%s: ok (launch '%s', %zu elements, %zu motors)\n", p.config.c_str(), launch->mission.name.c_str(),
                launch->vehicle.elements.size(), launch->vehicle.motors.size());
    return 0;
  }
  const mission::MissionSpec& spec = std::get<mission::MissionSpec>(any);
  mission::build_simulation(spec, mission::build_environment(spec));
  std::printf("%s: ok (mission '%s')\n", p.config.c_str(), spec.name.c_str());
  return 0;
}

}  // namespace fp::cli
