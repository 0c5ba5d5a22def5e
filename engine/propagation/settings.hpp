#pragma once
/// Integrator choice and tolerances (plain values, validated by the config layer).
#include <cstdint>
#include <string>

namespace fp::propagation {

enum class Method {
  dopri5,  ///< runge_kutta_dopri5, adaptive, with its native dense output (default)
  rkf78,   ///< runge_kutta_fehlberg78, adaptive, quintic/cubic Hermite dense output
  rk4,     ///< classical fixed-step Runge-Kutta, quintic/cubic Hermite dense output
};

struct Settings {
  Method method = Method::dopri5;
  double abs_tol = 1e-8;        ///< absolute error per step (state units)
  double rel_tol = 1e-10;       ///< relative error per step
  double initial_step = 0.1;    ///< s
  double max_step = 10.0;       ///< s, bounds the step of the adaptive methods
  double fixed_step = 0.05;     ///< s, rk4 step
  double min_step = 1e-9;       ///< s; an adaptive step below it is a step-size collapse
  std::int64_t max_steps = 1'000'000;  ///< accepted steps before the run is abandoned
  double event_time_tolerance = 1e-9;  ///< s, bracket width at which a root is accepted
  /// Restart the stepper at each kink of the models (a US76 layer boundary, a wind or C_D table
  /// knot: a jump in the slope of the right-hand side), so that no step straddles one. False
  /// steps over them under the error control instead: cheaper at loose tolerances, where the
  /// step is long against the knot spacing (the tolerance study measures what it costs).
  bool restart_at_kinks = true;
};

/// How a propagation ended.
enum class Status {
  completed,         ///< a terminal event or the end time was reached
  nan_state,         ///< the state became NaN or infinite
  step_collapse,     ///< the adaptive step fell below min_step
  step_limit,        ///< max_steps accepted steps without finishing
  integrator_error,  ///< the stepper or a model threw
  guidance_failure,  ///< the closed-loop guidance found no solution or did not converge
};

std::string to_string(Method m);
std::string to_string(Status s);

}  // namespace fp::propagation
