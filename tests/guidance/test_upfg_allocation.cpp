// A guidance cycle allocates nothing (it runs inside the integration of thousands of runs):
// counted with the replaced global operator new family of tests/support/allocation_counter.cpp.
#include <catch2/catch.hpp>

#include "../support/allocation_counter.hpp"
#include "guidance/upfg.hpp"

TEST_CASE("a guidance cycle allocates nothing", "[guidance][upfg]") {
  fp::guidance::Stages st;
  fp::guidance::Stage s;
  s.thrust = 43657, s.exhaust_velocity = 3128, s.mass = 10600, s.burn_time = 440;
  st.add(s);
  fp::guidance::Target t;
  t.radius = 6578137, t.speed = 7784, t.normal = Eigen::Vector3d(0, -0.4787, 0.8780).normalized();
  const Eigen::Vector3d r(6518137, 0, 0), v(700, 4700, 2600);
  fp::guidance::Memory m;
  int iterations = 0;
  const long before = fpt::allocation_count();
  auto steer = fp::guidance::converge(st, t, 0, r, v, 3.986004418e14, m, 0.01, 20, iterations);
  steer = fp::guidance::cycle(st, t, 1, r + v, v, 3.986004418e14, m);
  const long after = fpt::allocation_count();
  CHECK(steer.valid);
  CHECK(after == before);
}
