// Every class of config error gives file, line, key path and what was expected; the bundled
// configs validate; --set overrides are checked like the file's own values.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/mission_config.hpp"
#include "config/yaml_reader.hpp"

using namespace fp;
using Catch::Contains;

namespace {

const std::string kGood = R"(name: t
epoch: "2004-06-15T16:40:30Z"
environment:
  gravity: {model: zonal, degree: 4}
  atmosphere: {model: us76}
initial_state:
  latitude_deg: 28.5
  longitude_deg: -80
  altitude: 1000
  speed: 300
body:
  mass: 100
  inertia: {xx: 1, yy: 2, zz: 2}
  reference_area: 0.5
  drag_coefficient: 0.3
)";

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  REQUIRE(p != std::string::npos);
  return s.replace(p, a.size(), b);
}

config::ConfigError error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    config::parse_mission(yaml, "m.yaml", FOOTPRINT_SOURCE_DIR "/configs", sets);
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError for:\n" << yaml);
  throw;
}

}  // namespace

TEST_CASE("a good config parses into SI values") {
  const mission::MissionSpec s = config::parse_mission(kGood, "m.yaml", ".");
  CHECK(s.initial.latitude == Approx(28.5 * 3.14159265358979 / 180));
  CHECK(s.body.mass == 100);
  CHECK(s.environment.gravity.degree == 4);
  CHECK(s.body.inertia(1, 1) == 2);
}

TEST_CASE("the bundled configs validate") {
  for (const auto& f : std::filesystem::directory_iterator(FOOTPRINT_SOURCE_DIR "/configs")) {
    if (f.path().extension() != ".yaml" || f.path().filename().string().rfind("ballistic-", 0) != 0) continue;
    INFO(f.path());
    CHECK_NOTHROW(config::load_mission(f.path().string()));
  }
}

TEST_CASE("malformed YAML names the line") {
  const auto e = error_of("name: t\nbody: [1, 2\nx: 3\n");
  CHECK(e.where().file == "m.yaml");
  CHECK(e.where().line >= 2);
  CHECK(std::string(e.what()).find("malformed YAML") != std::string::npos);
}

TEST_CASE("unknown and duplicate keys") {
  const auto u = error_of(replace(kGood, "  mass: 100", "  mass: 100\n  colour: red"));
  CHECK(u.key_path() == "body.colour");
  CHECK(u.where().line == 13);
  CHECK_THAT(u.message(), Contains("unknown key"));
  const auto d = error_of(replace(kGood, "  mass: 100", "  mass: 100\n  mass: 200"));
  CHECK(d.key_path() == "body.mass");
  CHECK(d.where().line == 13);
  CHECK_THAT(d.message(), Contains("duplicate"));
}

TEST_CASE("wrong types") {
  const auto n = error_of(replace(kGood, "  mass: 100", "  mass: heavy"));
  CHECK(n.key_path() == "body.mass");
  CHECK(n.where().line == 12);
  CHECK_THAT(n.message(), Contains("expected a number > 0"));
  const auto m = error_of(replace(kGood, "  inertia: {xx: 1, yy: 2, zz: 2}", "  inertia: 5"));
  CHECK(m.key_path() == "body.inertia");
  CHECK_THAT(m.message(), Contains("expected a map"));
  const auto b = error_of(replace(kGood, "environment:\n", "environment:\n  rotation: maybe\n"));
  CHECK(b.key_path() == "environment.rotation");
  CHECK_THAT(b.message(), Contains("true or false"));
  const auto l = error_of(replace(kGood, "  speed: 300", "  speed: 300\n  body_rates_dps: [1, 2]"));
  CHECK(l.key_path() == "initial_state.body_rates_dps");
}

TEST_CASE("non-physical values") {
  CHECK(error_of(replace(kGood, "mass: 100", "mass: -5")).key_path() == "body.mass");
  CHECK(error_of(replace(kGood, "reference_area: 0.5", "reference_area: 0")).key_path() == "body.reference_area");
  CHECK(error_of(replace(kGood, "drag_coefficient: 0.3", "drag_coefficient: -0.1")).key_path() == "body.drag_coefficient");
  CHECK(error_of(replace(kGood, "latitude_deg: 28.5", "latitude_deg: 95")).key_path() == "initial_state.latitude_deg");
  CHECK(error_of(replace(kGood, "mass: 100", "mass: .nan")).key_path() == "body.mass");
  const auto i = error_of(replace(kGood, "{xx: 1, yy: 2, zz: 2}", "{xx: 1, yy: 1, zz: 5}"));
  CHECK(i.key_path() == "body.inertia");
  CHECK_THAT(i.message(), Contains("not a physical inertia"));
  const auto t = error_of(replace(kGood, "drag_coefficient: 0.3", "drag_table: [[0, 0.3], [0, 0.4]]"));
  CHECK(t.key_path() == "body.drag_table[1]");
  CHECK(error_of(replace(kGood, "degree: 4", "degree: 9")).key_path() == "environment.gravity.degree");
}

TEST_CASE("missing keys and invalid dates") {
  const auto m = error_of(replace(kGood, "  mass: 100\n", ""));
  CHECK(m.key_path() == "body.mass");
  CHECK_THAT(m.message(), Contains("required key is missing"));
  CHECK(m.where().line == 12);  // the map that lacks it
  const auto d = error_of(replace(kGood, "2004-06-15", "2004-06-31"));
  CHECK(d.key_path() == "epoch");
  CHECK_THAT(d.message(), Contains("day 31 does not exist"));
}

TEST_CASE("gravity files: missing, and degree above the file's") {
  const std::string sh = replace(kGood, "gravity: {model: zonal, degree: 4}",
                                 "gravity: {model: spherical_harmonics, file: nowhere.cof, degree: 8}");
  const auto f = error_of(sh);
  CHECK(f.key_path() == "environment.gravity.file");
  CHECK_THAT(f.message(), Contains("does not exist"));
  const std::string jgm3 = FOOTPRINT_DATA_DIR "/gravity/JGM3.cof";
  const auto deg = error_of(replace(sh, "nowhere.cof, degree: 8", jgm3 + ", degree: 80"));
  CHECK(deg.key_path() == "environment.gravity.degree");
  CHECK_NOTHROW(config::parse_mission(replace(sh, "nowhere.cof, degree: 8", jgm3 + ", degree: 20"), "m.yaml", "."));
}

TEST_CASE("a missing config file") {
  try {
    config::load_mission("/nonexistent/mission.yaml");
    FAIL("no error");
  } catch (const config::ConfigError& e) {
    CHECK_THAT(e.what(), Contains("/nonexistent/mission.yaml"));
    CHECK_THAT(e.what(), Contains("cannot open"));
  }
}

TEST_CASE("command-line overrides are applied and validated") {
  config::Document doc;
  const auto s = config::parse_mission(kGood, "m.yaml", ".", {"body.mass=250", "environment.atmosphere.model=none"}, &doc);
  CHECK(s.body.mass == 250);
  CHECK(s.environment.atmosphere.kind == mission::AtmosphereSpec::Kind::none);
  CHECK_THAT(doc.text, Contains("250"));
  const auto bad = error_of(kGood, {"body.mass=-1"});
  CHECK(bad.where().file == "--set");
  CHECK(bad.key_path() == "body.mass");
  CHECK(error_of(kGood, {"body.massive=3"}).key_path() == "body.massive");
  CHECK(error_of(kGood, {"nonsense"}).where().file == "--set");
  CHECK(error_of(kGood, {"body.mass.x=1"}).where().file == "--set");
}

TEST_CASE("a config number is yaml-cpp's conversion of the scalar, bit for bit, and refused where it refuses") {
  // The reader's fast path (from_chars) against yaml-cpp's own conversion: every spelling of
  // the core schema's float, and what yaml-cpp turns down stays turned down.
  const std::vector<std::string> good{"0", "5", "-5", "+5", "0.1", "-0.1", "+0.1", ".5", "-.5", "5.", "1e5", "1E-5",
                                      "1.0e+05", "-2.5e-3", "123456789.123456789", "3.14159265358979323846",
                                      "2.2250738585072014e-308", "8.98846567431158e307", "0.30000000000000004"};
  for (const std::string& text : good) {
    const YAML::Node doc = YAML::Load("a: " + text);
    config::MapReader r(doc, "", "numbers.yaml");
    INFO(text);
    CHECK(r.number("a") == doc["a"].as<double>());
  }
  for (const char* text : {"+-5", "-+5", "1e", "0x10", "5_000", "1e400", "inf", "nan", ".inf", "abc", "."}) {
    const YAML::Node doc = YAML::Load(std::string("a: '") + text + "'");
    config::MapReader r(doc, "", "numbers.yaml");
    INFO(text);
    CHECK_THROWS_AS(r.number("a"), config::ConfigError);
  }
}
