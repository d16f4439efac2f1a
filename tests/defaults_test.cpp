// One source of truth for defaults: data/task.yaml, data/scenes/drawer.yaml and
// data/experiments/learner.yaml say they show every key with its default. An
// empty file and the shipped one must then resolve to the same value for
// every key the loaders read (ConfigMap::resolved() logs each read, present or
// not), and the learner's toYaml() must agree too.
//
// Regression: MotionConfig's built-in defaults (velocity_scale 0.8,
// acceleration 6, ...) differed from task.yaml's (0.85, 12, ...), as did the
// planner's check_resolution (0.005 vs 0.001) and the collision padding (0 vs
// 0.01); and IK's preferred posture was a copy of control.home's numbers
// instead of the scene's value.
#define BOOST_TEST_MODULE defaults_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "skills/task_config.h"
#include "world/config_reader.h"
#include "world/scene_config.h"

namespace fs = std::filesystem;
using skillseq::ConfigMap;
using Log = std::vector<std::pair<std::string, std::string>>;

namespace {

// Every (key, value) of `shipped` equals `empty`'s, except the keys in `skip`
// (file paths, written relative in the file and resolved by the loader).
void requireSameResolution(const Log& empty, const Log& shipped, const std::set<std::string>& skip,
                           const std::string& file) {
  std::map<std::string, std::string> e(empty.begin(), empty.end()), s(shipped.begin(), shipped.end());
  BOOST_TEST_MESSAGE(file << ": " << s.size() << " keys compared");
  BOOST_TEST(s.size() > 10u);
  for (const auto& [key, value] : s) {
    if (skip.count(key)) continue;
    const auto it = e.find(key);
    BOOST_TEST_CONTEXT(file << ": " << key) {
      BOOST_TEST_REQUIRE((it != e.end()), "read from the shipped file only");
      BOOST_TEST(it->second == value, "built-in default " << it->second << ", " << file << " says " << value);
    }
  }
  for (const auto& [key, value] : e)
    BOOST_TEST(s.count(key) == 1u, file << ": " << key << " read only without the file");
}

}  // namespace

BOOST_AUTO_TEST_CASE(scene_defaults_are_the_shipped_scene) {
  // robot is the one key without a default (a path; skipped below).
  ConfigMap empty = ConfigMap::fromString("robot: any.urdf\n", "empty.yaml");
  skillseq::world::SceneConfig::read(empty);
  ConfigMap shipped = ConfigMap::loadFile(skillseq::world::defaultScenePath());
  skillseq::world::SceneConfig::read(shipped);
  requireSameResolution(empty.resolved(), shipped.resolved(), {"robot"}, "data/scenes/drawer.yaml");
}

BOOST_AUTO_TEST_CASE(task_defaults_are_the_shipped_task) {
  const std::string data = skillseq::world::dataDir();
  ConfigMap empty = ConfigMap::fromString("", "empty.yaml");
  const skillseq::skills::TaskConfig e = skillseq::skills::TaskConfig::read(empty, data);
  ConfigMap shipped = ConfigMap::loadFile(skillseq::skills::defaultTaskPath());
  const skillseq::skills::TaskConfig s = skillseq::skills::TaskConfig::read(shipped, data);
  requireSameResolution(empty.resolved(), shipped.resolved(), {"scene"}, "data/task.yaml");
  // The built-in struct (TaskConfig{}) has the same defaults as an empty file.
  const skillseq::skills::TaskConfig built_in;
  BOOST_TEST(built_in.motion.velocity_scale == s.motion.velocity_scale);
  BOOST_TEST(built_in.motion.acceleration == s.motion.acceleration);
  BOOST_TEST(built_in.motion.gripper_open_time == s.motion.gripper_open_time);
  BOOST_TEST(built_in.planner.check_resolution == s.planner.check_resolution);
  BOOST_TEST(built_in.collision.padding == s.collision.padding);
  for (std::size_t k = 0; k < built_in.bounds.size(); ++k) {
    BOOST_TEST(built_in.bounds[k].x == s.bounds[k].x, boost::test_tools::per_element());
    BOOST_TEST(built_in.bounds[k].y == s.bounds[k].y, boost::test_tools::per_element());
  }
  // IK's preferred posture is the scene's home posture, read, not copied.
  for (int i = 0; i < 7; ++i) {
    BOOST_TEST(s.ik.preferred[i] == s.scene.control.home[static_cast<std::size_t>(i)]);
    BOOST_TEST(e.ik.preferred[i] == e.scene.control.home[static_cast<std::size_t>(i)]);
  }
  // A scene with another home moves the preference with it; ik.preferred still overrides.
  const fs::path dir = fs::temp_directory_path() / "skillseq_defaults_test";
  fs::create_directories(dir);
  {
    std::ofstream((dir / "scene.yaml").string()) << "robot: " << s.scene.robot
                                                  << "\ncontrol: {home: [0.1, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0]}\n";
    ConfigMap t = ConfigMap::fromString("scene: scene.yaml\n", "task.yaml");
    const auto moved = skillseq::skills::TaskConfig::read(t, dir.string());
    BOOST_TEST(moved.ik.preferred[0] == 0.1);
    BOOST_TEST(moved.ik.preferred[3] == 1.5);
    ConfigMap t2 = ConfigMap::fromString("scene: scene.yaml\nik: {preferred: [0, 0, 0, 1, 0, 1, 0]}\n", "task.yaml");
    BOOST_TEST(skillseq::skills::TaskConfig::read(t2, dir.string()).ik.preferred[0] == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(learner_defaults_are_the_shipped_learner) {
  const std::string path = skillseq::learning::defaultLearnerConfigPath();
  ConfigMap empty = ConfigMap::fromString("", "empty.yaml");
  const auto e = skillseq::learning::LearnerConfig::read(empty, fs::path(path).parent_path().string());
  ConfigMap shipped = ConfigMap::loadFile(path);
  const auto s = skillseq::learning::LearnerConfig::read(shipped, fs::path(path).parent_path().string());
  // low_level.hidden and ppo.hidden are read only when present (so not logged
  // for the empty file); the toYaml() comparison below covers them.
  requireSameResolution(empty.resolved(), shipped.resolved(), {"environment.task", "low_level.hidden", "ppo.hidden"},
                        "data/experiments/learner.yaml");
  BOOST_TEST(fs::weakly_canonical(e.taskPath()) == fs::weakly_canonical(s.taskPath()));
  // toYaml prints every field; only environment.task's spelling may differ.
  auto e_yaml = e.toYaml(), s_yaml = s.toYaml();
  const auto strip_task = [](std::string y) {
    const auto at = y.find("  task: ");
    return at == std::string::npos ? y : y.erase(at, y.find('\n', at) - at);
  };
  BOOST_TEST(strip_task(e_yaml) == strip_task(s_yaml));
}
