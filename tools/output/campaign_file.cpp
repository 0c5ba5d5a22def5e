#include "output/campaign_file.hpp"

#include <numbers>
#include <stdexcept>

#include "output/h5_helpers.hpp"
#include "output/version.hpp"
#include "vehicle/failure.hpp"

namespace fp::output {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

const char* body_name(scenarios::Impact::Body b) {
  switch (b) {
    case scenarios::Impact::Body::vehicle: return "vehicle";
    case scenarios::Impact::Body::element: return "element";
    case scenarios::Impact::Body::fragment: return "fragment";
  }
  return "?";
}

}  // namespace

void write_campaign(const std::string& path, const CampaignHeader& h,
                    const std::map<std::uint64_t, scenarios::RunRecord>& runs) {
  H5::Exception::dontPrint();
  try {
    H5::H5File f(path, H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    write_attribute(root, "software_version", std::string(kVersion));
    write_attribute(root, "campaign_name", h.name);
    write_attribute(root, "seed", static_cast<double>(h.seed));
    write_attribute(root, "runs", static_cast<double>(h.runs));
    write_attribute(root, "shard", static_cast<double>(h.shard));
    write_attribute(root, "shard_count", static_cast<double>(h.shard_count));
    write_attribute(root, "runs_done", static_cast<double>(runs.size()));
    H5::Group spec = f.createGroup("/spec");
    write_attribute(spec, "campaign_yaml", h.campaign_yaml);
    write_attribute(spec, "mission_yaml", h.mission_yaml);
    write_attribute(spec, "mission_path", h.mission_path);

    std::vector<double> run, mode, ftime, frac, az, rate, steps, rhs, wall, dispersed;
    std::vector<std::string> mode_name, kind, status, end, reason;
    std::vector<double> irun, ibody_id, it, ilat, ilon, ipos, ispeed, ifpa, imass, ike, ibeta, iarea;
    std::vector<std::string> ibody, iname;
    for (const auto& [id, r] : runs) {
      run.push_back(static_cast<double>(id));
      mode.push_back(r.mode);
      mode_name.push_back(r.mode_name);
      kind.push_back(vehicle::to_string(r.failure.kind));
      ftime.push_back(r.failure.time);
      frac.push_back(r.failure.thrust_fraction);
      az.push_back(r.failure.hardover_azimuth * kDeg);
      for (int i = 0; i < 3; ++i) rate.push_back(r.failure.rate_impulse[i]);
      status.push_back(propagation::to_string(r.status));
      end.push_back(r.end);
      reason.push_back(r.reason);
      steps.push_back(static_cast<double>(r.steps));
      rhs.push_back(static_cast<double>(r.rhs_evaluations));
      wall.push_back(r.wall_time);
      if (r.dispersed.size() != h.dispersed_columns.size())
        throw std::runtime_error("run " + std::to_string(id) + " has " + std::to_string(r.dispersed.size()) +
                                 " dispersed values, the campaign " + std::to_string(h.dispersed_columns.size()));
      dispersed.insert(dispersed.end(), r.dispersed.begin(), r.dispersed.end());
      for (const auto& im : r.impacts) {
        irun.push_back(static_cast<double>(id));
        ibody.push_back(body_name(im.body));
        ibody_id.push_back(im.body_id);
        iname.push_back(im.body_name);
        it.push_back(im.t);
        ilat.push_back(im.latitude * kDeg);
        ilon.push_back(im.longitude * kDeg);
        for (int i = 0; i < 3; ++i) ipos.push_back(im.r_g[i]);
        ispeed.push_back(im.speed);
        ifpa.push_back(im.flight_path_angle * kDeg);
        imass.push_back(im.mass);
        ike.push_back(im.kinetic_energy);
        ibeta.push_back(im.ballistic_coefficient);
        iarea.push_back(im.area);
      }
    }
    const std::size_t n = run.size(), m = irun.size();
    H5::Group g = f.createGroup("/runs");
    write_matrix(g, "run", run, n, 1, "1", "run id (its random streams derive from (seed, run))");
    write_matrix(g, "mode", mode, n, 1, "1", "index of the failure mode in the campaign spec");
    write_strings(g, "mode_name", mode_name, "failure mode name");
    write_strings(g, "failure_kind", kind, "failure kind applied");
    write_matrix(g, "failure_time", ftime, n, 1, "s", "failure onset after liftoff (inf: none)");
    write_matrix(g, "thrust_fraction", frac, n, 1, "1", "remaining thrust fraction (partial loss)");
    write_matrix(g, "hardover_azimuth", az, n, 1, "deg", "direction of a TVC hard-over in the gimbal plane");
    write_matrix(g, "rate_impulse", rate, n, 3, "rad/s", "body-rate impulse of a tumble (B)");
    write_strings(g, "status", status, "integration status");
    write_strings(g, "end", end, "end condition: impact, orbit, breakup, end, or an error");
    write_strings(g, "reason", reason, "why a failed run failed");
    write_matrix(g, "steps", steps, n, 1, "1", "accepted steps, all bodies");
    write_matrix(g, "rhs_evaluations", rhs, n, 1, "1", "right-hand-side evaluations, all bodies");
    write_matrix(g, "wall_time", wall, n, 1, "s", "wall time of the run (not reproducible)");
    if (!h.dispersed_columns.empty()) {
      write_matrix(g, "dispersed", dispersed, n, h.dispersed_columns.size(), "as named",
                   "the value applied to each dispersed parameter (columns: dispersed_columns; a key path in the "
                   "base mission file's units, thrust.<motor>.scale/.stretch factors, wind.scale, wind.rotation in rad)");
      write_strings(g, "dispersed_columns", h.dispersed_columns, "names of the columns of dispersed");
    }
    H5::Group ig = f.createGroup("/impacts");
    write_matrix(ig, "run", irun, m, 1, "1", "run id");
    write_strings(ig, "body", ibody, "vehicle, element (a jettisoned stage) or fragment");
    write_matrix(ig, "body_id", ibody_id, m, 1, "1", "0 the vehicle, then elements, then fragments");
    write_strings(ig, "body_name", iname, "vehicle, element or fragment class name");
    write_matrix(ig, "time", it, m, 1, "s", "impact time after liftoff");
    write_matrix(ig, "latitude", ilat, m, 1, "deg", "geodetic latitude of the impact");
    write_matrix(ig, "longitude", ilon, m, 1, "deg", "longitude of the impact");
    write_matrix(ig, "position_g", ipos, m, 3, "m", "ECEF position of the impact");
    write_matrix(ig, "speed", ispeed, m, 1, "m/s", "Earth-relative impact speed");
    write_matrix(ig, "flight_path_angle", ifpa, m, 1, "deg", "Earth-relative flight-path angle at impact");
    write_matrix(ig, "mass", imass, m, 1, "kg", "mass of the body");
    write_matrix(ig, "kinetic_energy", ike, m, 1, "J", "Earth-relative kinetic energy at impact");
    write_matrix(ig, "ballistic_coefficient", ibeta, m, 1, "kg/m^2", "m / (C_D A); 0 for the intact vehicle");
    write_matrix(ig, "area", iarea, m, 1, "m^2",
                 "reference area of the body: its fragment class's, its debris reference area, or the vehicle's frontal area");
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot write HDF5 file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace fp::output
