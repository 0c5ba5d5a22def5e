#pragma once
// A campaign context on the Delta II ascent, and failure modes, for the scenario tests.
#include <string>

#include "../vehicle/vehicle_fixture.hpp"
#include "scenarios/run_flight.hpp"

namespace fp::test {

inline scenarios::FailureMode make_mode(const std::string& name, vehicle::Failure::Kind kind, double weight,
                                        double t0 = 0.0, double t1 = 0.0) {
  scenarios::FailureMode m;
  m.name = name;
  m.kind = kind;
  m.weight = weight;
  m.time = {scenarios::FailureTime::Kind::uniform, t0, t1, {}};
  return m;
}

inline scenarios::CampaignContext ascent_context(const scenarios::FailureModel& failures,
                                                 std::vector<scenarios::FragmentClass> fragments, std::uint64_t seed) {
  static const scenarios::CampaignContext nominal = scenarios::campaign_context(load_launch("delta2-ascent.yaml").spec);
  scenarios::CampaignContext c = nominal;
  c.failures = failures;
  c.fragments = std::move(fragments);
  c.seed = seed;
  return c;
}

}  // namespace fp::test
