// Rigid-body equations of motion against closed forms: torque-free axisymmetric precession
// (body-frame precession rate (I_x - I_t)/I_t w_x, DESIGN.md section 7; e.g. Wie, Space Vehicle
// Dynamics and Control, sec. 6.4) and conservation of the inertial angular momentum for an
// asymmetric body with products of inertia.
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/mission_fixture.hpp"
#include "dynamics/rigid_body.hpp"
#include "mission/derived.hpp"

using namespace fp;

TEST_CASE("torque-free axisymmetric body precesses at (Ix - It)/It wx to 1e-6") {
  mission::MissionSpec s = test::vacuum_sphere_spec();
  const double ix = 2.0, it = 5.0, wx = 3.0, wt = 1.0;
  s.body.inertia = Eigen::Vector3d(ix, it, it).asDiagonal();
  s.initial.altitude = 1e7;  // far up: no impact, gravity applies no torque anyway
  s.initial.body_rate = Eigen::Vector3d(wx, wt, 0.0);
  s.max_time = 100.0;
  s.output.sample_interval = 5.0;
  const mission::Simulation sim = test::simulation(s);
  const mission::RunResult r = mission::fly(sim, true);
  REQUIRE(r.status == propagation::Status::completed);
  const double lambda = (ix - it) / it * wx;
  const Eigen::Matrix3d inertia = s.body.inertia;
  Eigen::Vector3d h0 = Eigen::Vector3d::Zero();
  for (const auto& smp : r.history) {
    const Eigen::Vector3d w = dynamics::body_rate(smp.x);
    const Eigen::Vector3d expect(wx, wt * std::cos(lambda * smp.t), wt * std::sin(lambda * smp.t));
    CHECK((w - expect).norm() / expect.norm() < 1e-6);
    const Eigen::Matrix3d c_bi = frames::dcm_from_quaternion(dynamics::quaternion(smp.x)) * sim.environment->c_vi;
    const Eigen::Vector3d h_i = c_bi.transpose() * (inertia * w);
    if (smp.t == 0.0) h0 = h_i;
    CHECK((h_i - h0).norm() / h0.norm() < 1e-6);
  }
}

TEST_CASE("an asymmetric tumbling body with products of inertia keeps H and energy") {
  mission::MissionSpec s = test::vacuum_sphere_spec();
  Eigen::Matrix3d in;
  in << 10, -1.5, 0.7, -1.5, 14, -0.4, 0.7, -0.4, 20;
  s.body.inertia = in;
  s.initial.altitude = 1e7;
  s.initial.body_rate = Eigen::Vector3d(0.4, 2.0, -0.3);  // near the unstable intermediate axis
  s.max_time = 200.0;
  s.output.sample_interval = 10.0;
  const mission::Simulation sim = test::simulation(s);
  const mission::RunResult r = mission::fly(sim, true);
  REQUIRE(r.status == propagation::Status::completed);
  const Eigen::Vector3d w0 = s.initial.body_rate;
  const double e0 = 0.5 * w0.dot(in * w0);
  Eigen::Vector3d h0 = Eigen::Vector3d::Zero();
  bool first = true;
  for (const auto& smp : r.history) {
    const Eigen::Vector3d w = dynamics::body_rate(smp.x);
    const Eigen::Matrix3d c_bi = frames::dcm_from_quaternion(dynamics::quaternion(smp.x)) * sim.environment->c_vi;
    const Eigen::Vector3d h = c_bi.transpose() * (in * w);
    if (first) h0 = h, first = false;
    CHECK((h - h0).norm() / h0.norm() < 1e-7);
    CHECK(0.5 * w.dot(in * w) == Approx(e0).epsilon(1e-7));
    // The models read the normalised quaternion; the stepper renormalises it (a restart) only
    // once its norm has drifted by more than the 1e-6 of renormalize_quaternion.
    CHECK(std::abs(smp.x.segment<4>(dynamics::idx::quaternion).norm() - 1.0) <= 1e-6);
  }
}

TEST_CASE("angular acceleration keeps the inertia-rate term of Eq. 2-33") {
  dynamics::MassProperties mp;
  mp.inertia = Eigen::Vector3d(2, 3, 4).asDiagonal();
  mp.inertia_rate = Eigen::Vector3d(-0.2, -0.3, -0.1).asDiagonal();
  const Eigen::Vector3d w(1, 2, 3), m(0.5, -0.1, 0.2);
  const Eigen::Vector3d wd = dynamics::angular_acceleration(mp, w, m);
  // I w' + I' w + w x I w = M
  CHECK((mp.inertia * wd + mp.inertia_rate * w + w.cross(mp.inertia * w) - m).norm() < 1e-14);
}
