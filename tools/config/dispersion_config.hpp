#pragma once
/// The dispersions of a campaign (sections `dispersions`, `thrust`, `wind` of `campaign`), and
/// the distributions used throughout campaign files.
///
///   dispersions:                     # any numeric key of the base mission file, in its units
///     - {key: vehicle.elements[first_stage].motor.isp, relative: {normal: [0, 0.003]}}
///     - {key: launch.attitude_deg.yaw, absolute: {normal: [0, 0.2]}}
///     - {key: environment.atmosphere.density_scale, value: {truncated_normal: [1, 0.1, 0.7, 1.3]}}
///   thrust:                          # a motor, or every copy of a ring (strap_on -> strap_on_N)
///     - {motor: first_stage, scale: {normal: [1, 0.01]}, stretch: {normal: [1, 0.005]},
///        noise: {sigma: 0.01, correlation_time: 5, step: 2}}
///   wind: {scale: {uniform: [0.5, 1.5]}, rotation_deg: {normal: [0, 20]},
///          noise: {sigma: 3, correlation_length: 2000, step: 500, top: 20000}}
#include "config/mission_config.hpp"
#include "config/yaml_reader.hpp"
#include "dispersions/distributions.hpp"
#include "scenarios/run_dispersions.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::config {

/// The map holds exactly one distribution: {uniform: [a, b]}, {normal: [mean, sigma]},
/// {truncated_normal: [mean, sigma, lo, hi]}, {triangular: [a, mode, b]} or
/// {lognormal: [median, factor]}; values are multiplied by `scale` (a unit conversion).
dispersions::Distribution read_distribution(MapReader m, double scale);

/// Reads the dispersion sections of the campaign map `campaign` (absent sections: none). The
/// key paths are checked against the base mission: each must exist there (or use `value:`), and
/// the mission rebuilt with every key at its nominal value (run 0's draw of the campaign `seed`
/// for a `value:` key) must validate.
scenarios::DispersionSet read_dispersions(MapReader& campaign, const Document& mission_document,
                                          const vehicle::LaunchSpec& mission, std::uint64_t seed);

}  // namespace fp::config
