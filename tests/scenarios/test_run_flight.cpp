// One campaign run end to end without I/O: breakup makes the stated number of fragments, which
// carry the vehicle's mass and momentum before their delta-V and whose delta-V has the sampled
// magnitudes; every body reaches the ground; a run is a pure function of (seed, run): flown twice
// it gives bit-identical impacts; a run that fails numerically is recorded, not thrown.
#include <catch2/catch.hpp>

#include <cmath>

#include "campaign_fixture.hpp"

using namespace fp;
using K = vehicle::Failure::Kind;

namespace {

using test::make_mode;

scenarios::CampaignContext context(const scenarios::FailureModel& failures) {
  return test::ascent_context(failures,
                              {{"light", 6, 0.3, 2.0, 1.2, dispersions::Uniform(10.0, 40.0)},
                               {"heavy", 3, 0.7, 4.0, 0.8, dispersions::Uniform(5.0, 15.0)}},
                              2024);
}

scenarios::FailureModel only(K kind, double t0, double t1) {
  scenarios::FailureModel m;
  scenarios::FailureMode mode = make_mode("m", kind, 1.0);
  mode.time = {scenarios::FailureTime::Kind::uniform, t0, t1, {}};
  m.modes = {mode};
  return m;
}

}  // namespace

TEST_CASE("breakup: fragment count, mass and momentum before the delta-V") {
  const std::vector<scenarios::FragmentClass> classes = {
      {"light", 6, 0.3, 2.0, 1.2, dispersions::Uniform(10.0, 40.0)},
      {"heavy", 3, 0.7, 4.0, 0.8, dispersions::Uniform(5.0, 15.0)}};
  scenarios::validate(classes);
  dynamics::State x = dynamics::State::Zero();
  x.segment<3>(0) = Eigen::Vector3d(6.4e6, 1e5, 2e5);
  x.segment<3>(3) = Eigen::Vector3d(100.0, 7000.0, 300.0);
  x[6] = 1.0;
  const double mass = 50000.0;
  const auto frags = scenarios::make_fragments(classes, mass, x, 9, 3);
  REQUIRE(frags.size() == 9);
  double m = 0.0;
  Eigen::Vector3d p_before = Eigen::Vector3d::Zero();
  for (const auto& f : frags) {
    m += f.mass;
    p_before += f.mass * (f.x.segment<3>(3) - f.delta_v);
    const double dv = f.delta_v.norm();
    if (f.fragment_class == 0) CHECK((dv >= 10.0 && dv <= 40.0));
    else CHECK((dv >= 5.0 && dv <= 15.0));
    CHECK((f.x.segment<3>(0) - x.segment<3>(0)).norm() == 0.0);
  }
  CHECK(m == Approx(mass).epsilon(1e-14));
  CHECK((p_before - mass * x.segment<3>(3)).norm() < 1e-12 * (mass * x.segment<3>(3)).norm());
  CHECK_THROWS_AS(scenarios::validate({{"x", 2, 0.5, 1.0, 1.0, dispersions::Uniform(0, 1)}}), std::invalid_argument);
}

TEST_CASE("a breakup run flies every fragment to the ground") {
  const auto ctx = context(only(K::breakup, 40.0, 60.0));
  const auto rec = scenarios::fly_run(ctx, 5);
  REQUIRE(rec.status == propagation::Status::completed);
  CHECK(rec.end == "breakup");
  int fragments = 0;
  for (const auto& im : rec.impacts) {
    if (im.body == scenarios::Impact::Body::fragment) ++fragments;
    CHECK(im.t > rec.failure.time);
    CHECK(im.mass > 0.0);
  }
  CHECK(fragments == 9);
  CHECK(rec.failure.time >= 40.0);
  CHECK(rec.failure.time <= 60.0);
}

TEST_CASE("a run is a pure function of (seed, run): bit-identical when flown again") {
  scenarios::FailureModel m = only(K::tvc_hardover, 20.0, 120.0);
  scenarios::FailureMode tumble = make_mode("tumble", K::tumble, 1.0);
  tumble.time = {scenarios::FailureTime::Kind::uniform, 10.0, 100.0, {}};
  m.modes.push_back(tumble);
  const auto ctx = context(m);
  const auto a = scenarios::fly_run(ctx, 17);
  scenarios::fly_run(ctx, 3);  // other runs in between change nothing
  const auto b = scenarios::fly_run(ctx, 17);
  REQUIRE(a.impacts.size() == b.impacts.size());
  REQUIRE_FALSE(a.impacts.empty());
  for (std::size_t i = 0; i < a.impacts.size(); ++i) {
    CHECK(a.impacts[i].t == b.impacts[i].t);
    CHECK(a.impacts[i].r_g == b.impacts[i].r_g);
  }
  CHECK(a.steps == b.steps);
}

TEST_CASE("a run that fails is recorded with its status, the campaign goes on") {
  auto ctx = context(only(K::tumble, 30.0, 30.0));
  ctx.integrator.max_steps = 10;  // forces a step-limit failure
  const auto rec = scenarios::fly_run(ctx, 1);
  CHECK(rec.status == propagation::Status::step_limit);
  CHECK_FALSE(rec.reason.empty());
}
