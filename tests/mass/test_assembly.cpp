// Assembly with the parallel-axis theorem against a brute-force sum over the voxelised vehicle
// (tests/mass/vehicle.hpp: core + payload nose + core fins + 4 strap-ons with nose, case, grain
// and fins, each part integrated cell by cell in B by the test's own placement). Tolerances:
// mass 1e-6 relative, CM 1e-6 of the 38 m core length, inertia 1e-4 relative (max-norm; the
// midpoint quadrature itself is good to ~2e-5). Also: the asymmetric stack (one strap-on left)
// against the same reference and the two-body formula; the thesis's N-strap-on formula (App. B,
// Fig. B-12, Yres/Zres) at 1e-12; no heap allocation in evaluate().
#include <catch2/catch.hpp>

#include "../support/allocation_counter.hpp"
#include "vehicle.hpp"

using namespace fp::mass;
using fpt::TestVehicle;

namespace {

std::array<PropellantState, TestVehicle::kTanks> states(const TestVehicle& v,
                                                        const std::array<double, 7>& fraction) {
  std::array<PropellantState, TestVehicle::kTanks> s{};
  for (std::size_t k = 0; k < s.size(); ++k) s[k].mass = fraction[k] * v.m0(k);
  return s;
}

std::array<double, 7> masses(const std::array<PropellantState, 7>& s) {
  std::array<double, 7> m{};
  for (std::size_t k = 0; k < 7; ++k) m[k] = s[k].mass;
  return m;
}

void compare(const std::string& name, const MassState& m, const fpt::Accumulator& ref) {
  const double em = fpt::rel_error(m.mass, ref.m);
  const double ec = fpt::vector_error(m.cm, ref.cm(), 38.0);
  const double ei = fpt::tensor_error(m.inertia, ref.inertia());
  fpt::worst().note(name + " mass", em);
  fpt::worst().note(name + " cm", ec);
  fpt::worst().note(name + " inertia", ei);
  INFO(name << ": mass " << em << " cm " << ec << " inertia " << ei << "\nlib\n"
            << m.inertia << "\nref\n" << ref.inertia());
  CHECK(em < 1e-6);
  CHECK(ec < 1e-6);
  CHECK(ei < 1e-4);
}

}  // namespace

TEST_CASE("assembly vs brute-force sum over the voxelised vehicle") {
  const TestVehicle v;
  const Assembly a = v.assembly();
  CHECK(a.tank_count() == TestVehicle::kTanks);
  for (const auto& f : {std::array<double, 7>{1, 1, 1, 1, 1, 1, 1},
                        std::array<double, 7>{0.7, 0.9, 1.0, 0.4, 0.5, 0.6, 0.3}}) {
    const auto s = states(v, f);
    compare("full vehicle", a.evaluate(s), v.reference(masses(s), {true, true, true, true}));
  }
}

TEST_CASE("asymmetric stack: one strap-on left attached") {
  const TestVehicle v;
  Assembly a = v.assembly();
  const std::size_t kept = 1;  // the strap-on at 120 deg: y < 0, z > 0
  for (std::size_t k = 0; k < 4; ++k)
    if (k != kept) a.set_attached(TestVehicle::kFirstStrapOn + k, false);
  const auto s = states(v, {0.8, 1.0, 1.0, 0.0, 0.45, 0.0, 0.0});
  const MassState m = a.evaluate(s);
  compare("asymmetric", m, v.reference(masses(s), {false, true, false, false}));

  // CM off the axis, towards the strap-on.
  const double phi = v.so_angle[kept];
  CHECK(m.cm.y() < -1e-3);
  CHECK(m.cm.z() > 1e-3);
  CHECK(std::atan2(m.cm.z(), m.cm.y()) == Approx(phi).epsilon(1e-9));

  // Two-body check: I = I_core + I_s + mu (|d|^2 1 - d d^T), mu = m_c m_s / M, d = r_s - r_core.
  // The core's CM is on the axis and its only products are the avionics lump's (a few kg m^2);
  // the strap-on's own tensor is diagonal in B by its four-fold fin symmetry. So the products
  // are -mu dx dy etc.: with the strap-on's CM at (x_s, r cos phi, r sin phi),
  // sign I_xy = -sign(dx) sign(cos phi), sign I_xz = -sign(dx) sign(sin phi).
  Assembly core = v.assembly();
  for (std::size_t k = 0; k < 4; ++k) core.set_attached(TestVehicle::kFirstStrapOn + k, false);
  const MassState mc = core.evaluate(s);
  Assembly lone = v.assembly();
  for (std::size_t i = 0; i < TestVehicle::kFirstStrapOn + 4; ++i)
    if (i != TestVehicle::kFirstStrapOn + kept) lone.set_attached(i, false);
  const MassState ms = lone.evaluate(s);
  const Eigen::Vector3d d = ms.cm - mc.cm;
  const double mu = mc.mass * ms.mass / m.mass;
  const Eigen::Matrix3d two_body = mc.inertia + ms.inertia + point_mass_inertia(mu, d);
  CHECK(fpt::tensor_error(m.inertia, two_body) < 1e-12);
  CHECK(std::abs(ms.inertia(0, 1)) + std::abs(ms.inertia(0, 2)) + std::abs(ms.inertia(1, 2)) <
        1e-9 * ms.inertia.norm());
  CHECK(m.inertia(0, 1) == Approx(mc.inertia(0, 1) - mu * d.x() * d.y()).epsilon(1e-9));
  const double sx = d.x() > 0 ? 1.0 : -1.0;
  CHECK(m.inertia(0, 1) * (-sx * std::copysign(1.0, std::cos(phi))) > 0.0);
  CHECK(m.inertia(0, 2) * (-sx * std::copysign(1.0, std::sin(phi))) > 0.0);
  CHECK(std::abs(m.inertia(0, 1)) > 1e2);
  CHECK(std::abs(m.inertia(1, 2)) > 1e2);
  // Symmetric, and the symmetric stack has (numerically) no products of inertia.
  CHECK((m.inertia - m.inertia.transpose()).cwiseAbs().maxCoeff() < 1e-9 * m.inertia.norm());
  // With all four strap-ons equally loaded the CM is back on the axis and the only products
  // are the lump's.
  const MassState full = v.assembly().evaluate(states(v, {0.8, 1, 1, 0.45, 0.45, 0.45, 0.45}));
  CHECK(std::abs(full.cm.y()) + std::abs(full.cm.z()) < 1e-12);
  CHECK(full.inertia(0, 1) == Approx(2.0).epsilon(1e-6));
  CHECK(full.inertia(1, 2) == Approx(0.5).epsilon(1e-6));
}

TEST_CASE("symmetric strap-ons match the thesis N-booster formula (App. B, Fig. B-12)") {
  const TestVehicle v;
  Assembly a = v.assembly();
  for (std::size_t i = 0; i < TestVehicle::kFirstStrapOn; ++i) a.set_attached(i, false);
  const auto s = states(v, {1, 1, 1, 0.6, 0.6, 0.6, 0.6});
  const MassState m = a.evaluate(s);
  const MassState one = std::get<Assembly>(a.component(TestVehicle::kFirstStrapOn).body).evaluate(s);
  const double d2 = v.so_radius * v.so_radius;
  double yres = 0, zres = 0;
  for (double phi : v.so_angle) {
    yres += std::sin(phi) * std::sin(phi);
    zres += std::cos(phi) * std::cos(phi);
  }
  // (Ixcxc)s = Ns (Ixx_s + Ms d^2); (Iycyc)s = Ns Iyy_s + Ms d^2 Yres; (Izczc)s likewise, Zres.
  CHECK(m.inertia(0, 0) == Approx(4 * (one.inertia(0, 0) + one.mass * d2)).epsilon(1e-12));
  CHECK(m.inertia(1, 1) == Approx(4 * one.inertia(1, 1) + one.mass * d2 * yres).epsilon(1e-12));
  CHECK(m.inertia(2, 2) == Approx(4 * one.inertia(2, 2) + one.mass * d2 * zres).epsilon(1e-12));
  CHECK(m.mass == Approx(4 * one.mass));
}

TEST_CASE("evaluation does not allocate, and checks its inputs") {
  const TestVehicle v;
  Assembly a = v.assembly();
  const auto s = states(v, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5});
  const long before = fpt::allocation_count();
  double sink = 0.0;
  for (int i = 0; i < 100; ++i) sink += a.evaluate(s).mass;
  CHECK(fpt::allocation_count() == before);
  CHECK(sink > 0.0);
  const Assembly copy = a;  // the counter does see allocations
  CHECK(fpt::allocation_count() > before);
  CHECK(copy.components().size() == a.components().size());

  CHECK_THROWS_AS(a.evaluate(std::span<const PropellantState>(s.data(), 6)), std::out_of_range);
  for (std::size_t i = 0; i < a.components().size(); ++i) a.set_attached(i, false);
  CHECK_THROWS_AS(a.evaluate(s), std::domain_error);
  CHECK_THROWS_AS(a.set_attached(99, true), std::out_of_range);
}

TEST_CASE("detaching and re-attaching parts gives the assembly's moments back (the fixed parts' sum is re-formed)") {
  const TestVehicle v;
  const Assembly whole = v.assembly();
  Assembly a = whole;
  const auto s = states(v, {0.7, 0.9, 1.0, 0.4, 0.5, 0.6, 0.3});
  for (std::size_t i = 0; i < a.components().size(); i += 2) a.set_attached(i, false);
  CHECK(a.evaluate(s).mass < whole.evaluate(s).mass);
  for (std::size_t i = 0; i < a.components().size(); i += 2) a.set_attached(i, true);
  const MassState m = a.evaluate(s), ref = whole.evaluate(s);
  CHECK(std::abs(m.mass - ref.mass) <= 1e-12 * ref.mass);
  CHECK((m.cm - ref.cm).norm() <= 1e-12 * 38.0);
  CHECK((m.inertia - ref.inertia).cwiseAbs().maxCoeff() <= 1e-12 * ref.inertia.cwiseAbs().maxCoeff());
}
