// A guidance cycle allocates nothing (it runs inside the integration of thousands of runs):
// counted with a replaced global operator new in this test executable.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "guidance/upfg.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
  auto steer = fp::guidance::converge(st, t, 0, r, v, 3.986004418e14, m, 0.01, 20, iterations);
  steer = fp::guidance::cycle(st, t, 1, r + v, v, 3.986004418e14, m);
  const long after = g_allocations.load();
  CHECK(steer.valid);
  CHECK(after == before);
}
