#include "propulsion/thrust_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fp::propulsion {

ThrustCurve::ThrustCurve(std::vector<double> time, std::vector<double> thrust)
    : time_(std::move(time)), thrust_(std::move(thrust)) {
  if (time_.size() < 2 || time_.size() != thrust_.size())
    throw std::invalid_argument("a thrust curve needs at least two (time, thrust) points");
  for (std::size_t i = 0; i < time_.size(); ++i) {
    if (!std::isfinite(time_[i]) || !std::isfinite(thrust_[i]))
      throw std::invalid_argument("thrust curve values must be finite");
    if (thrust_[i] < 0.0) throw std::invalid_argument("thrust must be >= 0");
    if (i == 0 && time_[0] < 0.0) throw std::invalid_argument("thrust curve times start at >= 0");
    if (i > 0 && !(time_[i] > time_[i - 1]))
      throw std::invalid_argument("thrust curve times must be strictly increasing");
  }
}

ThrustCurve ThrustCurve::constant(double thrust, double duration) {
  return ThrustCurve({0.0, duration}, {thrust, thrust});
}

double ThrustCurve::operator()(double tau) const {
  if (time_.empty() || tau < time_.front() || tau > time_.back()) return 0.0;
  const auto it = std::upper_bound(time_.begin(), time_.end(), tau);
  if (it == time_.end()) return thrust_.back();
  const std::size_t i = static_cast<std::size_t>(it - time_.begin());
  const double f = (tau - time_[i - 1]) / (time_[i] - time_[i - 1]);
  return thrust_[i - 1] + f * (thrust_[i] - thrust_[i - 1]);
}

double ThrustCurve::slope(double tau) const {
  if (time_.empty() || tau < time_.front() || tau >= time_.back()) return 0.0;
  const auto it = std::upper_bound(time_.begin(), time_.end(), tau);
  const std::size_t i = static_cast<std::size_t>(it - time_.begin());
  return (thrust_[i] - thrust_[i - 1]) / (time_[i] - time_[i - 1]);
}

double ThrustCurve::burning(double tau) const {
  if (time_.empty() || tau <= time_.back()) return (*this)(tau);
  return std::max(0.0, thrust_.back() + last_slope() * (tau - time_.back()));
}

double ThrustCurve::burning_slope(double tau) const {
  if (time_.empty() || tau < time_.back()) return slope(tau);
  return burning(tau) > 0.0 ? last_slope() : 0.0;
}

ThrustCurve::Sample ThrustCurve::burning_sample(double tau) const {
  Sample s;
  if (time_.empty() || tau < time_.front()) return s;
  if (tau >= time_.back()) {
    s.thrust = tau == time_.back() ? thrust_.back() : burning(tau);
    s.slope = s.thrust > 0.0 ? last_slope() : 0.0;
    return s;
  }
  const auto it = std::upper_bound(time_.begin(), time_.end(), tau);
  const std::size_t i = static_cast<std::size_t>(it - time_.begin());
  const double f = (tau - time_[i - 1]) / (time_[i] - time_[i - 1]);
  s.thrust = thrust_[i - 1] + f * (thrust_[i] - thrust_[i - 1]);
  s.slope = (thrust_[i] - thrust_[i - 1]) / (time_[i] - time_[i - 1]);
  return s;
}

double ThrustCurve::last_slope() const {
  const std::size_t n = time_.size();
  return (thrust_[n - 1] - thrust_[n - 2]) / (time_[n - 1] - time_[n - 2]);
}

double ThrustCurve::impulse(double tau) const {
  double sum = 0.0;
  for (std::size_t i = 1; i < time_.size(); ++i) {
    const double a = time_[i - 1];
    if (tau <= a) break;
    const double b = std::min(tau, time_[i]);
    sum += 0.5 * ((*this)(a) + (*this)(b)) * (b - a);  // trapezoid is exact on a linear piece
  }
  return sum;
}

}  // namespace fp::propulsion
