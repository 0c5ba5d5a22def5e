#pragma once
/// Assembly of primitives into a vehicle with the parallel-axis theorem (thesis "Inertia Model":
/// Eqs. 3-61, 3-66, 3-85..3-91, 3-96, 3-101, 3-106; App. B "The mass moments of inertia of the
/// rocket"), with the full tensor (products of inertia, so an asymmetric stack is right; the
/// thesis kept only the diagonal) and the time derivatives of mass, centre of mass and inertia.
///
/// An Assembly is a list of Components; each is a primitive or a sub-assembly (a strap-on), with
/// a Placement and an attached flag. Evaluation sums mass moments about the parent origin
/// (MassMoments), transforms them by each placement, and converts once at the top into the
/// properties about the instantaneous CM (mass_state). It allocates nothing and is const. The
/// placed moments of the attached components without propellant do not change between
/// attachments: they are summed once when the list or an attachment changes, sub-assemblies'
/// inert parts included. The propellant loads are kept as their placed moments' polynomials in
/// each tank's mass (moment_polynomial.hpp), so an evaluation is one cubic per tank (two of a
/// Delta II core, one per burning strap-on) instead of forming and placing ~40 parts.
#include <cstddef>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "mass/axisymmetric.hpp"
#include "mass/fin.hpp"
#include "mass/mass_properties.hpp"
#include "mass/moment_polynomial.hpp"
#include "mass/propellant.hpp"

namespace fp::mass {

/// Where a component's own frame sits in its parent's frame. The component's origin (its own
/// nose tip, station 0 of its primitives) is at x = -station and at `radius` from the X axis at
/// `angle` about X (from +Y towards +Z); its axes are the parent's rolled by `angle` about X, so
/// its local +Y points radially outward (a strap-on's fin at local angle 0 points away from the
/// core). The default placement is the identity (core components).
struct Placement {
  double station = 0.0;  ///< m, aft of the parent's nose tip
  double radius = 0.0;   ///< m
  double angle = 0.0;    ///< rad

  /// Origin of the component frame in the parent frame (m).
  Eigen::Vector3d origin() const;
  /// Rotation from the component's axes to the parent's (R_x(angle)).
  Eigen::Matrix3d rotation() const;
  bool is_identity() const { return station == 0.0 && radius == 0.0 && angle == 0.0; }
};

/// A Placement's origin and rotation, formed once (their sines and cosines stay off the
/// right-hand side).
struct PlacementFrame {
  PlacementFrame() = default;
  explicit PlacementFrame(const Placement& p)
      : origin(p.origin()), origin_tensor(parallel_axis_tensor(origin)), rotation(p.rotation()),
        identity(p.is_identity()), rotated(p.angle != 0.0) {}
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d origin_tensor = Eigen::Matrix3d::Zero();  ///< P(origin): the parallel-axis term is m P(origin)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  bool identity = true;
  bool rotated = false;  ///< false: a shift only (the tanks on the axis), no rotation to apply
};

/// Moments (and their rates) of a component expressed in its parent's frame:
/// q -> R q + m d; J -> R J R^T + 2 (d . R q) 1 - (d (R q)^T + (R q) d^T) + m (|d|^2 1 - d d^T)
/// (the parallel-axis theorem about the parent origin); the same linear map for the rates.
MassMoments place(const MassMoments& m, const Placement& p);
MassMoments place(const MassMoments& m, const PlacementFrame& p);
/// Properties in the parent frame: cm -> d + R cm, I -> R I R^T.
MassProperties place(const MassProperties& m, const Placement& p);

struct Component;

/// A list of components summed with the parallel-axis theorem. Build it once; evaluate() in the
/// equations of motion.
class Assembly {
 public:
  Assembly() = default;
  explicit Assembly(std::vector<Component> components);

  /// Appends a component; returns its index.
  std::size_t add(Component component);
  const std::vector<Component>& components() const { return components_; }
  const Component& component(std::size_t index) const;
  /// Marks a component attached (summed) or not (jettisoned, or never there). Throws
  /// std::out_of_range for a bad index.
  void set_attached(std::size_t index, bool attached);
  /// 1 + the highest tank index used by any primitive in the tree (attached or not).
  std::size_t tank_count() const { return tank_count_; }

  /// Mass moments about this assembly's origin and their rates, attached components only.
  /// tanks[k] is the state of tank k; throws std::out_of_range if tanks.size() < tank_count().
  MassMoments moments(std::span<const PropellantState> tanks) const;
  /// Mass, CM (B, from the origin), dr_c/dt, d2r_c/dt2, inertia about the CM and its rate.
  /// Throws std::domain_error if no mass is attached.
  MassState evaluate(std::span<const PropellantState> tanks) const;

 private:
  void gather();  // fixed_ and loads_ from the components and their attachment
  std::vector<Component> components_;
  std::vector<PlacementFrame> frames_;  // of each component's placement
  std::size_t tank_count_ = 0;
  MassMoments fixed_;                    // about the origin: every attached inert part
  std::vector<MomentPolynomial> loads_;  // about the origin: the attached propellant, one per tank
};

/// What a component is: a primitive or a sub-assembly.
using Body = std::variant<CylindricalShell, SolidCylinder, ParabolicNose, LumpedMass, Fin,
                          LiquidPropellant, SolidGrain, Assembly>;

/// A primitive or sub-assembly placed in its parent.
struct Component {
  std::string name;
  Body body;
  Placement placement{};
  bool attached = true;
};

}  // namespace fp::mass
