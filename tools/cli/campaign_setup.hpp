#pragma once
/// The run context of a campaign spec, shared by `run` and `replay` so that a replayed run is
/// flown exactly as the campaign flew it.
#include "config/campaign_config.hpp"
#include "scenarios/run_flight.hpp"

namespace fp::cli {

inline scenarios::CampaignContext campaign_context(const config::CampaignSpec& spec) {
  scenarios::CampaignContext ctx = scenarios::campaign_context(spec.mission);
  ctx.integrator = spec.integrator;
  ctx.element_integrator = spec.element_integrator;
  ctx.fragment_integrator = spec.fragment_integrator;
  ctx.max_time = spec.max_time;
  ctx.dispersions = spec.dispersions;
  ctx.failures = spec.failures;
  // The strata depend on the run count: spec.runs must already hold any --runs override (a
  // replay sets it from the results file).
  if (spec.probability) ctx.strata = scenarios::StrataPlan(*spec.probability, spec.failures, spec.sampling, spec.runs);
  ctx.fragments = spec.fragments;
  ctx.seed = spec.seed;
  if (spec.link) {
    ctx.links = spec.link->system;
    ctx.command_link = spec.link->settings;
  }
  return ctx;
}

}  // namespace fp::cli
