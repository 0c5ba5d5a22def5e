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

/// A load's polynomial in its parent's frame: the placement coefficient by coefficient (it is
/// linear in the moments).
MomentPolynomial placed(const MomentPolynomial& load, const PlacementFrame& frame) {
  if (frame.identity) return load;
  MomentPolynomial out;
  out.tank = load.tank;
  for (int k = 0; k < MomentPolynomial::kTerms; ++k) out.set_coefficient(k, place(load.coefficient(k), frame));
  return out;
}

/// Adds a placed load to the list, into the entry of its tank if there is one.
void add_load(std::vector<MomentPolynomial>& loads, const MomentPolynomial& load) {
  for (MomentPolynomial& l : loads)
    if (l.tank == load.tank) {
      l += load;
      return;
    }
  loads.push_back(load);
}

}  // namespace

void Assembly::gather() {
  fixed_ = MassMoments{};
  loads_.clear();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    if (!c.attached) continue;
    const PlacementFrame& frame = frames_[i];
    std::visit(
        [&](const auto& b) {
          using T = std::decay_t<decltype(b)>;
          if constexpr (std::is_same_v<T, Assembly>) {
            fixed_ += place(b.fixed_, frame);
            for (const MomentPolynomial& l : b.loads_) add_load(loads_, placed(l, frame));
          } else if constexpr (requires { b.tank; }) {
            add_load(loads_, placed(moment_polynomial(b), frame));
          } else {
            fixed_ += place(fp::mass::moments(b.properties()), frame);
          }
        },
        c.body);
  }
}

MassMoments Assembly::moments(std::span<const PropellantState> tanks) const {
  if (tanks.size() < tank_count_)
    throw std::out_of_range("fp::mass::Assembly: fewer propellant states than tanks");
  MassMoments total = fixed_;
  for (const MomentPolynomial& l : loads_) l.add_to(total, tanks[l.tank]);
  return total;
}

MassState Assembly::evaluate(std::span<const PropellantState> tanks) const {
  return mass_state(moments(tanks));
}

}  // namespace fp::mass
