#pragma once
/// The histories a campaign results file keeps beside its tables (README.md):
///   /nominal                 the nominal flight: vehicle, timeline, debris (as a launch file)
///   /nominal/iip             time, latitude, longitude, impact_time, lands: the vacuum IIP of
///                            the nominal vehicle at each history sample
///   /histories/run_ID        a selected run's flight: vehicle, timeline, debris, fragments/K_CLASS;
///                            attributes run, mode_name, failure_kind, failure_time, end, reproduced
#include <H5Cpp.h>

#include <vector>

#include "scenarios/run_flight.hpp"

namespace fp::output {

struct IipTrace {
  std::vector<double> time;         ///< s, the sample's time
  std::vector<double> latitude;     ///< rad (NaN where the IIP does not land: an orbit)
  std::vector<double> longitude;    ///< rad
  std::vector<double> impact_time;  ///< s from liftoff when it would land
};

void write_nominal(H5::H5File& f, const scenarios::RunFlight& nominal, const IipTrace& iip);

struct HistoryBodies {
  bool vehicle = true, elements = true, fragments = true;
};

/// The group `fragments` in `where`: one history per fragment, K_CLASS in body order.
void write_fragments(H5::Group& where, const scenarios::RunFlight& flight);

/// `reproduced`: whether the re-flown run gave exactly the impacts the journal holds.
void write_run_history(H5::H5File& f, const scenarios::RunRecord& r, const scenarios::RunFlight& flight,
                       const HistoryBodies& bodies, bool reproduced);

}  // namespace fp::output
