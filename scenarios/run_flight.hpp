#pragma once
/// One run of a campaign, without any I/O: draw its dispersed mission and its failure scenario,
/// fly the vehicle with that failure, fly every dropped element and every fragment to impact,
/// and return the impacts (and, for a replay, the whole flight).
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/failure_model.hpp"
#include "scenarios/fragments.hpp"
#include "scenarios/run_dispersions.hpp"
#include "vehicle/launch_setup.hpp"

namespace fp::scenarios {

/// Everything a run needs that is shared read-only by all runs.
struct CampaignContext {
  vehicle::LaunchSpec mission;      ///< the nominal mission
  vehicle::PreparedLaunch launch;   ///< the nominal, built once; runs share its models
  propagation::Settings integrator; ///< of the vehicle's flight
  propagation::Settings element_integrator;   ///< of the dropped elements' flights to impact
  propagation::Settings fragment_integrator;  ///< of the breakup fragments' flights to impact
  double max_time = 0.0;            ///< s, end time of the vehicle's flight; 0: the mission's
  FailureModel failures;
  /// The strata of a campaign with a probability model (empty: modes drawn by weight).
  StrataPlan strata;
  std::vector<FragmentClass> fragments;
  DispersionSet dispersions;
  std::uint64_t seed = 1;
  /// The range's links (campaign section `link`): the FTS command link observed along every
  /// run, and with command_link.in_the_loop the destruct taking effect only if it is received.
  std::shared_ptr<const link::LinkSystem> links;
  vehicle::CommandLinkSettings command_link;  ///< its `links` is set from `links` by fly_run
};

struct Impact {
  enum class Body { vehicle, element, fragment };
  Body body = Body::vehicle;
  std::string body_name;  ///< vehicle name, element name, or fragment class
  int body_id = 0;        ///< 0 the vehicle, 1.. elements in separation order, then fragments
  double t = 0.0;         ///< s
  double latitude = 0.0, longitude = 0.0;  ///< rad
  Eigen::Vector3d r_g = Eigen::Vector3d::Zero();  ///< m, ECEF
  double speed = 0.0;                 ///< m/s, Earth-relative
  double flight_path_angle = 0.0;     ///< rad
  double mass = 0.0;                  ///< kg
  double kinetic_energy = 0.0;        ///< J, Earth-relative
  double ballistic_coefficient = 0.0;  ///< kg/m^2 (m / (C_D A)); 0 for the intact vehicle
  double area = 0.0;  ///< m^2: the body's reference area (fragment class, element debris, vehicle frontal)
};

/// What a kind of body cost in a run: the vehicle (to impact, orbit or breakup), the elements it
/// dropped, the fragments of its breakup.
struct BodyCost {
  std::int64_t steps = 0, rhs_evaluations = 0;
  double seconds = 0.0;  ///< wall time
  BodyCost& operator+=(const BodyCost& o) {
    steps += o.steps;
    rhs_evaluations += o.rhs_evaluations;
    seconds += o.seconds;
    return *this;
  }
};
enum class BodyKind { vehicle = 0, elements = 1, fragments = 2 };
using CostAccounts = std::array<BodyCost, 3>;  ///< indexed by BodyKind

struct RunRecord {
  std::uint64_t run = 0;
  int mode = -1;
  std::string mode_name;
  vehicle::Failure failure;
  propagation::Status status = propagation::Status::completed;
  std::string reason;
  std::string end;  ///< impact, orbit, breakup, end, or the failure status
  std::vector<double> dispersed;  ///< the applied values, in DispersionSet::columns() order
  std::vector<Impact> impacts;
  std::int64_t steps = 0, rhs_evaluations = 0;
  double wall_time = 0.0;  ///< s
  /// steps, RHS evaluations and time per kind of body (not in the journal: a benchmark's account)
  CostAccounts cost{};
  /// The osculating orbit of a run that ends in orbit: perigee and apogee altitude above the
  /// equatorial radius (m) and inclination (rad); NaN otherwise.
  std::array<double, 3> orbit{NAN, NAN, NAN};
  /// The flight termination rule the vehicle violated ("" none; "rate", "destruct_line NAME",
  /// "gate NAME") and when (s after liftoff; NaN none). A run whose flight ended before the
  /// destruct's delay ran out has a rule but another end.
  std::string fts_rule;
  double fts_time = NAN;
  /// The FTS command link along the vehicle's flight (campaigns with a `link` section)
  std::optional<link::CommandLinkRecord> command_link;
};

/// True if two records of a run have bit-identical dispersed values and impacts (a replay).
bool same_outcome(const RunRecord& a, const RunRecord& b);

/// A context for a nominal mission (its integrator); failures, fragments, dispersions to be set.
CampaignContext campaign_context(const vehicle::LaunchSpec& mission);

/// The whole flight of a run, for a replay or a recorded history.
struct RunFlight {
  vehicle::VehicleRunResult vehicle;             ///< its history and every dropped element's flight
  std::vector<mission::RunResult> fragments;     ///< in body-id order, after the elements
  std::vector<std::string> fragment_names;       ///< their classes
  std::shared_ptr<const dynamics::Environment> environment;  ///< the run's (dispersed) environment
};

/// Flies run `run`. Never throws: a model exception is recorded as the run's status. With
/// `flight`, the whole flight is kept there, sampled every `sample_interval` seconds; the
/// numbers are the same (the sampler only reads the dense output).
RunRecord fly_run(const CampaignContext& ctx, std::uint64_t run, RunFlight* flight = nullptr,
                  double sample_interval = 1.0);

}  // namespace fp::scenarios
