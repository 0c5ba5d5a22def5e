#pragma once
/// Vacuum thrust against time from ignition, piecewise linear through a table (thesis: "the
/// simulator requires the user to input the thrust profile"; DESIGN.md section 2). Zero before
/// the first and after the last point. Its integral (total vacuum impulse) is exact.
#include <vector>

namespace fp::propulsion {

class ThrustCurve {
 public:
  ThrustCurve() = default;
  /// Times (s from ignition, strictly increasing, first >= 0) and vacuum thrust (N, >= 0).
  /// Throws std::invalid_argument otherwise.
  ThrustCurve(std::vector<double> time, std::vector<double> thrust);
  /// Constant thrust from 0 to duration.
  static ThrustCurve constant(double thrust, double duration);

  /// Vacuum thrust (N) at tau seconds after ignition.
  double operator()(double tau) const;
  /// The thrust of a motor still burning at tau (N): the curve, continued past its last point
  /// along its last piece (not below 0). The cutoff event ends a burn; the last stage of a step
  /// that ends just past that event must not see the end before the event does (a jump in the
  /// right-hand side that no step straddles: the error control halved the step towards it).
  double burning(double tau) const;
  /// d(burning)/d(tau) (N/s).
  double burning_slope(double tau) const;
  /// burning(tau) and burning_slope(tau) from one search of the table, bit for bit.
  struct Sample {
    double thrust = 0.0;  ///< N
    double slope = 0.0;   ///< N/s
  };
  Sample burning_sample(double tau) const;
  /// d(thrust)/d(tau) (N/s) on the piece containing tau; 0 outside the curve.
  double slope(double tau) const;
  /// Integral of the vacuum thrust from 0 to tau (N s), exact for the piecewise-linear curve.
  double impulse(double tau) const;
  double total_impulse() const { return impulse(end_time()); }
  double end_time() const { return time_.empty() ? 0.0 : time_.back(); }
  /// Times where the curve has a corner (for restarting the stepper there).
  const std::vector<double>& knots() const { return time_; }

 private:
  double last_slope() const;
  std::vector<double> time_, thrust_;
};

}  // namespace fp::propulsion
