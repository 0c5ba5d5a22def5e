#include "vehicle/vehicle_mode.hpp"

#include "control/attitude_command.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fp::vehicle {

VehicleMode initial_mode(const VehicleModel& model) {
  if (model.motors.size() > static_cast<std::size_t>(kMaxTanks))
    throw std::invalid_argument("at most " + std::to_string(kMaxTanks) + " motors");
  if (model.elements.size() > static_cast<std::size_t>(kMaxElements))
    throw std::invalid_argument("at most " + std::to_string(kMaxElements) + " elements");
  VehicleMode m;
  m.stack = model.stack;
  for (std::size_t k = 0; k < model.motors.size(); ++k) {
    m.throttle[k] = 1.0;
    m.burning[k] = model.motors[k].ignition_after < 0 && model.motors[k].ignition_time <= 0.0;
    m.ignited_at[k] = model.motors[k].ignition_time;
  }
  for (std::size_t e = 0; e < model.elements.size(); ++e) m.attached[e] = true;
  m.control_active = model.guidance.mode != control::AttitudeProgramme::Mode::none;
  return m;
}

Eigen::Matrix3d turn_attitude(const VehicleMode& mode, double t) {
  const double angle = mode.turn_rate * (t - mode.turn_start);
  return Eigen::AngleAxisd(angle, mode.turn_axis).toRotationMatrix() * mode.turn_from;
}

Eigen::Vector3d guided_direction(const VehicleMode& mode, double t) {
  const Eigen::Vector3d now = mode.steering.direction(t);
  if (!(mode.blend_time > 0)) return now;
  const double u = std::max(0.0, (t - mode.blend_start) / mode.blend_time);
  if (u >= 1.0) return now;
  const Eigen::Vector3d before = mode.previous_steering.direction(t);
  const double angle = std::acos(std::clamp(before.dot(now), -1.0, 1.0));
  if (angle < 1e-12) return now;
  return control::turn_towards(before, now, u * u * (3.0 - 2.0 * u) * angle);
}

guidance::Steering flown_steering(const VehicleMode& mode, double t) {
  if (!(mode.blend_time > 0) || t >= mode.blend_start + mode.blend_time) return mode.steering;
  // Mid-blend: the direction and its rate there, by a central difference over +-1 ms, inside
  // which the blend is smooth (its error is h^2/6 of the direction's third derivative).
  constexpr double h = 1e-3;
  guidance::Steering s;
  s.valid = true;
  s.t_lambda = s.t = t;
  s.lambda = guided_direction(mode, t);
  const Eigen::Vector3d rate = (guided_direction(mode, t + h) - guided_direction(mode, t - h)) / (2.0 * h);
  s.lambda_dot = rate - s.lambda.dot(rate) * s.lambda;
  return s;
}

void start_blend(VehicleMode& mode, const guidance::Steering& from, const guidance::Steering& to, double t,
                 double cycle, double slew_rate) {
  mode.previous_steering = from;
  mode.steering = to;
  mode.blend_start = t;
  const double turn = std::acos(std::clamp(from.direction(t).dot(to.direction(t)), -1.0, 1.0));
  mode.blend_time = slew_rate > 0 ? std::max(cycle, 1.5 * turn / slew_rate) : 0.0;
}

}  // namespace fp::vehicle
