// Same scene config, seed and commands give bit-identical simulations: in one
// process (whatever ran before), across processes, and different seeds differ.
#define BOOST_TEST_MODULE determinism_test
#include <boost/test/unit_test.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "world/scene_config.h"
#include "world/world.h"

namespace sw = skillseq::world;

namespace {

// A fixed command sequence that moves the arm, closes the gripper and
// disturbs the block, so contacts and solver randomness are exercised.
std::uint64_t rollout(sw::World& w, std::uint64_t seed) {
  w.reset(seed);
  sw::Vector7d target = w.state().q;
  target[1] += 0.25;
  target[3] -= 0.2;
  w.setArmTarget(target);
  w.closeGripper();
  for (int i = 0; i < 1500; ++i) {
    if (i < 100) w.applyForce(w.partIds().blocks[0], Eigen::Vector3d(0.0, 0.5, 0.0));
    w.step();
  }
  return w.stateHash();
}

std::string run(const std::string& cmd) {
  std::array<char, 512> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  BOOST_REQUIRE(pipe);
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  return out;
}

std::string jsonString(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": \"");
  if (at == std::string::npos) return "";
  const auto start = at + key.size() + 5;
  return json.substr(start, json.find('"', start) - start);
}

}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_same_hash_in_one_process_whatever_ran_before) {
  const sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  sw::World a(config);
  const std::uint64_t first = rollout(a, 7);
  const std::uint64_t other = rollout(a, 8);
  const std::uint64_t again = rollout(a, 7);
  sw::World b(config);  // a second world in the same process
  const std::uint64_t fresh = rollout(b, 7);
  BOOST_TEST(first == again);
  BOOST_TEST(first == fresh);
  BOOST_TEST(first != other);
}

BOOST_AUTO_TEST_CASE(quickstep_is_deterministic_too) {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  config.physics.stepper = "quickstep";  // uses ODE's global dRand, reseeded at reset
  sw::World w(config);
  const std::uint64_t first = rollout(w, 3);
  rollout(w, 4);
  BOOST_TEST(first == rollout(w, 3));
}

BOOST_AUTO_TEST_CASE(sim_hash_is_identical_across_processes_and_differs_by_seed) {
  const std::string cli = SKILLSEQ_CLI;
  const std::string h7a = jsonString(run(cli + " sim --seed 7 --steps 5000 --json"), "hash");
  const std::string h7b = jsonString(run(cli + " sim --seed 7 --steps 5000 --json"), "hash");
  const std::string h8 = jsonString(run(cli + " sim --seed 8 --steps 5000 --json"), "hash");
  BOOST_TEST(h7a.size() == 16u);
  BOOST_TEST(h7a == h7b);
  BOOST_TEST(h7a != h8);
}

namespace {

// The scene file with physics.free_motion set to `mode` (robot path made
// absolute), written next to the test's working directory.
std::string sceneWithFreeMotion(const std::string& mode) {
  std::ifstream in(sw::defaultScenePath());
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string key = "free_motion: skip";
  BOOST_REQUIRE(s.find(key) != std::string::npos);
  s.replace(s.find(key), key.size(), "free_motion: " + mode);
  const std::string robot = "robot: ../robots/";
  BOOST_REQUIRE(s.find(robot) != std::string::npos);
  s.replace(s.find(robot), robot.size(), "robot: " + sw::dataDir() + "/robots/");
  const std::string path = "determinism_free_motion_" + mode + ".yaml";
  std::ofstream(path) << s;
  return path;
}

}  // namespace

BOOST_AUTO_TEST_CASE(free_motion_skip_and_step_give_one_hash_and_dynamic_keeps_5d49059s) {
  // skip leaves out contact passes that step makes: the same simulation. And
  // dynamic, the physics before free motion, still gives the hash of main at
  // 5d49059 for this command (6575d1e42b3629f1, docs/performance.md): the
  // committed studies' physics stays one setting away.
  const std::string cli = SKILLSEQ_CLI;
  const auto hash = [&](const std::string& mode) {
    return jsonString(run(cli + " sim --scene " + sceneWithFreeMotion(mode) + " --seed 7 --steps 5000 --json"), "hash");
  };
  const std::string skip = hash("skip");
  BOOST_TEST(skip.size() == 16u);
  BOOST_TEST(skip == hash("step"));
  BOOST_TEST(hash("dynamic") == "6575d1e42b3629f1");
  BOOST_TEST(skip == jsonString(run(cli + " sim --seed 7 --steps 5000 --json"), "hash"));  // the default
}

BOOST_AUTO_TEST_CASE(sim_json_mode_prints_exactly_one_object) {
  const std::string out = run(std::string(SKILLSEQ_CLI) + " sim --seed 1 --steps 200 --json");
  BOOST_TEST(out.front() == '{');
  BOOST_TEST(out.find('\n') == out.size() - 1);
  for (const char* key : {"\"hash\"", "\"steps\"", "\"steps_per_s\"", "\"real_time_factor\""})
    BOOST_TEST(out.find(key) != std::string::npos, key);
}
