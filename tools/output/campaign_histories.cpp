#include "output/campaign_histories.hpp"

#include <numbers>

#include "output/h5_helpers.hpp"
#include "output/vehicle_file.hpp"
#include "vehicle/failure.hpp"

namespace fp::output {
namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

std::vector<double> degrees(std::vector<double> v) {
  for (double& x : v) x *= kDeg;
  return v;
}
}  // namespace

void write_nominal(H5::H5File& f, const scenarios::RunFlight& nominal, const IipTrace& iip) {
  H5::Group g = f.createGroup("/nominal");
  write_vehicle_flight(g, *nominal.environment, nominal.vehicle);
  H5::Group i = g.createGroup("iip");
  const std::size_t n = iip.time.size();
  write_matrix(i, "time", iip.time, n, 1, "s", "time of the nominal state the IIP is computed from");
  write_matrix(i, "latitude", degrees(iip.latitude), n, 1, "deg", "geodetic latitude of the IIP (NaN: no impact, an orbit)");
  write_matrix(i, "longitude", degrees(iip.longitude), n, 1, "deg", "longitude of the IIP");
  write_matrix(i, "impact_time", iip.impact_time, n, 1, "s", "when a vacuum fall from that state would land");
  write_attribute(i, "method", std::string("vacuum ballistic arc under the mission's gravity over the rotating Earth "
                                           "to the terrain height (mission::IipSolver)"));
}

void write_run_history(H5::H5File& f, const scenarios::RunRecord& r, const scenarios::RunFlight& flight,
                       const HistoryBodies& bodies, bool reproduced) {
  if (!f.nameExists("/histories")) f.createGroup("/histories");
  H5::Group g = f.createGroup("/histories/run_" + std::to_string(r.run));
  write_attribute(g, "run", static_cast<double>(r.run));
  write_attribute(g, "mode_name", r.mode_name);
  write_attribute(g, "failure_kind", vehicle::to_string(r.failure.kind));
  write_attribute(g, "failure_time", r.failure.time);
  write_attribute(g, "end", r.end);
  write_attribute(g, "reproduced", reproduced ? 1.0 : 0.0);
  write_vehicle_flight(g, *flight.environment, flight.vehicle, bodies.vehicle, bodies.elements);
  if (bodies.fragments) write_fragments(g, flight);
}

void write_fragments(H5::Group& where, const scenarios::RunFlight& flight) {
  if (flight.fragments.empty()) return;
  H5::Group fg = where.createGroup("fragments");
  for (std::size_t k = 0; k < flight.fragments.size(); ++k) {
    H5::Group b = fg.createGroup(std::to_string(k) + "_" + flight.fragment_names[k]);
    write_body_history(b, *flight.environment, flight.fragments[k]);
  }
}

}  // namespace fp::output
