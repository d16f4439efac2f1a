// Config files: every bad key or value stops with file:line, the key and what was expected.
#define BOOST_TEST_MODULE config_test
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "world/config_reader.h"
#include "world/error.h"
#include "world/scene_config.h"

namespace sw = skillseq::world;
using skillseq::ConfigError;
using skillseq::ConfigMap;

namespace {

// Writes the default scene with one line replaced (or appended) to a temp file.
std::string sceneWith(const std::string& find, const std::string& replace) {
  std::ifstream in(sw::defaultScenePath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!find.empty()) {
    const auto at = text.find(find);
    BOOST_REQUIRE(at != std::string::npos);
    text.replace(at, find.size(), replace);
  } else {
    text += replace;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "skillseq_config_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.yaml").string();
  std::ofstream(path) << text;
  return path;
}

int lineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

// Expects load(path) to throw a ConfigError whose message contains every part.
void expectError(const std::string& path, const std::vector<std::string>& parts) {
  try {
    sw::SceneConfig::load(path);
    BOOST_ERROR("no error for " << path);
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& part : parts) BOOST_TEST(what.find(part) != std::string::npos, "'" << what << "' lacks '" << part << "'");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_scene_loads_and_resolves_the_robot_path) {
  const sw::SceneConfig c = sw::SceneConfig::load(sw::defaultScenePath());
  BOOST_TEST(std::filesystem::exists(c.robot));
  BOOST_TEST(c.physics.dt == 0.004);
  BOOST_TEST(c.physics.stepper == "dantzig");
  BOOST_TEST(c.drawer.travel == 0.20);
}

BOOST_AUTO_TEST_CASE(unknown_key_names_file_line_and_key) {
  const std::string path = sceneWith("  travel: 0.20", "  travel: 0.20\n  travle: 0.3");
  expectError(path, {path + ":" + std::to_string(lineOf(path, "travle")), "unknown key 'drawer.travle'",
                     "known here:"});
  const std::string top = sceneWith("", "\nphysic:\n  dt: 0.001\n");
  expectError(top, {top + ":" + std::to_string(lineOf(top, "physic:")), "unknown key 'physic'"});
}

BOOST_AUTO_TEST_CASE(wrong_type_names_what_was_expected) {
  const std::string path = sceneWith("  dt: 0.004", "  dt: fast");
  expectError(path, {path + ":" + std::to_string(lineOf(path, "dt: fast")), "physics.dt", "expected a number",
                     "'fast'"});
  const std::string list = sceneWith("  x: [0.35, 1.10]", "  x: 0.35");
  expectError(list, {"table.x", "expected a list of numbers"});
  const std::string flag = sceneWith("arm_gravity_compensation: true", "arm_gravity_compensation: maybe");
  expectError(flag, {"physics.arm_gravity_compensation", "expected true or false"});
}

BOOST_AUTO_TEST_CASE(out_of_range_values_are_rejected) {
  const std::string path = sceneWith("  dt: 0.004", "  dt: 0.5");
  expectError(path, {path + ":" + std::to_string(lineOf(path, "dt: 0.5")), "physics.dt",
                     "expected a number in [0.0001, 0.01]", "got 0.5"});
  expectError(sceneWith("  max_contacts: 4", "  max_contacts: 40"), {"contact.max_contacts", "[1, 16]"});
  expectError(sceneWith("  contact_dynamic_links: 3", "  contact_dynamic_links: 8"),
              {"physics.contact_dynamic_links", "[1, 7]", "got 8"});
  expectError(sceneWith("  stepper: dantzig", "  stepper: euler"),
              {"physics.stepper", "expected one of dantzig, quickstep", "'euler'"});
  expectError(sceneWith("  carry: rigid", "  carry: glued"),
              {"physics.carry", "expected one of dynamic, rigid", "'glued'"});
  expectError(sceneWith("  carry_settle_steps: 20", "  carry_settle_steps: 0"),
              {"physics.carry_settle_steps", "[1, 10000]", "got 0"});
  expectError(sceneWith("  block_x: [0.47, 0.65]", "  block_x: [0.65, 0.47]"),
              {"randomization.block_x", "low <= high"});
  expectError(sceneWith("  home: [0.177, -1.441, 0.024, 1.849, -0.003, 1.162, 0.203]", "  home: [0.1, 0.2]"),
              {"control.home", "list of 7 numbers"});
}

BOOST_AUTO_TEST_CASE(inconsistent_geometry_is_rejected) {
  expectError(sceneWith("  width: 0.25", "  width: 0.05"), {"block.size", "must fit inside the drawer"});
  expectError(sceneWith("  drawer_open: 0.15", "  drawer_open: 0.25"), {"stages.drawer_open", "drawer.travel"});
}

BOOST_AUTO_TEST_CASE(malformed_yaml_and_missing_file) {
  BOOST_CHECK_EXCEPTION(ConfigMap::fromString("a: [1, 2", "x.yaml"), ConfigError, [](const ConfigError& e) {
    return std::string(e.what()).rfind("x.yaml:", 0) == 0 &&
           std::string(e.what()).find("malformed YAML") != std::string::npos;
  });
  BOOST_CHECK_EXCEPTION(sw::SceneConfig::load("/no/such/scene.yaml"), ConfigError, [](const ConfigError& e) {
    return std::string(e.what()) == "/no/such/scene.yaml: cannot open config file";
  });
}

BOOST_AUTO_TEST_CASE(config_map_reads_defaults_and_checks_sections) {
  ConfigMap map = ConfigMap::fromString("a: 1.5\nsub:\n  n: 3\n  s: hi\n", "t.yaml");
  double a = 0, missing = 7;
  int n = 0;
  std::string s;
  map.read("a", a);
  map.read("missing", missing);
  ConfigMap sub = map.section("sub");
  sub.read("n", n, 0, 5);
  sub.read("s", s);
  map.finish();
  BOOST_TEST(a == 1.5);
  BOOST_TEST(missing == 7.0);
  BOOST_TEST(n == 3);
  BOOST_TEST(s == "hi");
  ConfigMap bad = ConfigMap::fromString("sub: 3\n", "t.yaml");
  BOOST_CHECK_THROW(bad.section("sub"), ConfigError);
  ConfigMap neg = ConfigMap::fromString("k: -3\n", "t.yaml");
  std::uint64_t k = 0;
  BOOST_CHECK_THROW(neg.read("k", k), ConfigError);
}

// A mapping parsed as part of a larger file (an experiment's overrides) layers
// over a base file key by key, and its errors name the larger file's line.
BOOST_AUTO_TEST_CASE(a_node_layer_names_its_own_file_and_line) {
  const ConfigMap base_text = ConfigMap::fromString("a: 1\ns: {x: 2, y: 3}\n", "base.yaml");
  const YAML::Node outer = YAML::Load("name: v\nover:\n  s: {y: -1}\n  b: 7\n");
  ConfigMap map = ConfigMap::layered(base_text, ConfigMap::fromNode(outer["over"], "exp.yaml"));
  int a = 0, b = 0;
  map.read("a", a);
  map.read("b", b);
  ConfigMap s = map.section("s");
  double x = 0, y = 0;
  s.read("x", x);
  BOOST_TEST(a == 1);
  BOOST_TEST(b == 7);
  BOOST_TEST(x == 2.0);
  BOOST_CHECK_EXCEPTION(s.read("y", y, 0.0, 1.0), ConfigError, [](const ConfigError& e) {
    return std::string(e.what()).rfind("exp.yaml:3:10: s.y: expected a number in [0, 1]", 0) == 0;
  });
  BOOST_CHECK_THROW(ConfigMap::fromNode(outer["name"], "exp.yaml"), ConfigError);
}
