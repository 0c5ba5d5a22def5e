#include "mass/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace fp::mass {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Second moment about the parent origin of a frame content with mass m, first moment q_rot
/// (already rotated) and second moment J_rot (already rotated), shifted by d (pd = P(d)).
Matrix3d shifted_second(double m, const Vector3d& q_rot, const Matrix3d& j_rot,
                        const Vector3d& d, const Matrix3d& pd) {
  return j_rot + 2.0 * d.dot(q_rot) * Matrix3d::Identity() -
         (d * q_rot.transpose() + q_rot * d.transpose()) + Matrix3d(m * pd);
}

/// 1 + the highest tank index in a body (0 if it has none).
std::size_t tanks_of(const Body& body) {
  return std::visit(
      [](const auto& b) -> std::size_t {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, Assembly>) {
          return b.tank_count();
        } else if constexpr (requires { b.tank; }) {
          return b.tank + 1;
        } else {
          return 0;
        }
      },
      body);
}

}  // namespace

Vector3d Placement::origin() const {
  return {-station, radius * std::cos(angle), radius * std::sin(angle)};
}

Matrix3d Placement::rotation() const {
  const double c = std::cos(angle), s = std::sin(angle);
  Matrix3d r;
  r << 1.0, 0.0, 0.0,
       0.0, c, -s,
       0.0, s, c;
  return r;
}

MassMoments place(const MassMoments& m, const Placement& p) { return place(m, PlacementFrame(p)); }

MassMoments place(const MassMoments& m, const PlacementFrame& p) {
  if (p.identity) return m;
  const Vector3d& d = p.origin;
  const Matrix3d& r = p.rotation;
  MassMoments o;
  o.mass = m.mass;
  o.mass_rate = m.mass_rate;
  o.mass_accel = m.mass_accel;
  // Unrotated (most parts, and the tanks evaluated at every derivative): the products with the
  // identity are skipped, which gives the same numbers.
  const Vector3d q = p.rotated ? Vector3d(r * m.first) : m.first;
  const Vector3d qd = p.rotated ? Vector3d(r * m.first_rate) : m.first_rate;
  const Vector3d qdd = p.rotated ? Vector3d(r * m.first_accel) : m.first_accel;
  o.first = q + m.mass * d;
  o.first_rate = qd + m.mass_rate * d;
  o.first_accel = qdd + m.mass_accel * d;
  o.inertia = shifted_second(m.mass, q, p.rotated ? Matrix3d(r * m.inertia * r.transpose()) : m.inertia, d,
                             p.origin_tensor);
  o.inertia_rate = shifted_second(m.mass_rate, qd,
                                  p.rotated ? Matrix3d(r * m.inertia_rate * r.transpose()) : m.inertia_rate, d,
                                  p.origin_tensor);
  return o;
}

MassProperties place(const MassProperties& m, const Placement& p) {
  const Matrix3d r = p.rotation();
  MassProperties o;
  o.mass = m.mass;
  o.cm = p.origin() + r * m.cm;
  o.inertia = r * m.inertia * r.transpose();
  return o;
}

Assembly::Assembly(std::vector<Component> components) {
  components_.reserve(components.size());
  frames_.reserve(components.size());
  for (auto& c : components) add(std::move(c));
}

std::size_t Assembly::add(Component component) {
  tank_count_ = std::max(tank_count_, tanks_of(component.body));
  frames_.emplace_back(component.placement);
  components_.push_back(std::move(component));
  gather();
  return components_.size() - 1;
}

const Component& Assembly::component(std::size_t index) const { return components_.at(index); }

void Assembly::set_attached(std::size_t index, bool attached) {
  components_.at(index).attached = attached;
  gather();
}

namespace {

MassMoments placed_moments(const Component& c, const PlacementFrame& frame,
                           std::span<const PropellantState> tanks) {
  return place(std::visit(
        [&](const auto& b) -> MassMoments {
          using T = std::decay_t<decltype(b)>;
          if constexpr (std::is_same_v<T, Assembly>) {
            return b.moments(tanks);
          } else if constexpr (requires { b.tank; }) {
            const PropellantState& s = tanks[b.tank];
            return fp::mass::moments(b.evaluate(s.mass), s);
          } else {
            return fp::mass::moments(b.properties());
          }
        },
        c.body), frame);
}

}  // namespace

void Assembly::gather() {
  fixed_ = MassMoments{};
  variable_.clear();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    if (!c.attached) continue;
    if (tanks_of(c.body) > 0)
      variable_.push_back(i);
    else
      fixed_ += placed_moments(c, frames_[i], {});
  }
}

MassMoments Assembly::moments(std::span<const PropellantState> tanks) const {
  if (tanks.size() < tank_count_)
    throw std::out_of_range("fp::mass::Assembly: fewer propellant states than tanks");
  MassMoments total = fixed_;
  for (std::size_t i : variable_) total += placed_moments(components_[i], frames_[i], tanks);
  return total;
}

MassState Assembly::evaluate(std::span<const PropellantState> tanks) const {
  return mass_state(moments(tanks));
}

}  // namespace fp::mass
