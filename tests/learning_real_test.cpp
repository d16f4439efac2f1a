// skillseq::learning on the real task (ODE physics, OMPL planning; ~0.15 s per
// skill execution), kept to a few hundred skill executions: resuming equals an
// uninterrupted run, and a short run of the paper's agent reaches stage 2
// against golden values in data/golden/learning_stage2.json (regenerated only
// with SKILLSEQ_UPDATE_GOLDEN=1, and only when the run passes the checks that
// do not need the golden file: stage 2 reached, and the positive-sample counts
// consistent with the stages of episodes.csv).
#define BOOST_TEST_MODULE learning_real_test
#include <boost/test/unit_test.hpp>

#include "tests/learning_support.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/agent.h"
#include "learning/parameter_policy.h"
#include "learning/task_environment.h"
#include "learning/trainer.h"
#include "planning/motion_planner.h"
#include "skills/task_config.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/fnv_hash.h"
#include "world/scene.h"
#include "world/scene_config.h"

namespace sl = skillseq::learning;
namespace fs = std::filesystem;
using skillseq::skills::SkillId;

namespace {

using skillseq::test::slurp;

fs::path freshDir(const std::string& name) { return skillseq::test::freshDir("skillseq_learning_real_test", name); }

sl::AgentRegistry registry() { return skillseq::test::defaultRegistry(); }

/// The main task (data/task.yaml, so the test follows every change to the skills'
/// settings) narrowed so that the first two stages are found within a few hundred
/// skill executions:
/// - the cabinet and the block vary by +-5 mm instead of +-3 / +-9 cm, yaw by
///   +-0.2 rad: the parameters that work barely depend on the scene, so a few
///   successes teach the network what to output;
/// - Pull explores x in [0.67, 0.75], y in [-0.58, -0.46]: the handle sits at
///   x ~0.695, and a pull works for x - handle_x in [0, 0.04] and |dy| < 0.06
///   (measured), so about half of the uniform draws open the drawer;
/// - Grasp explores a 6 x 6 cm square around the block: a grasp works within
///   ~2 cm (measured), so about one uniform draw in five lifts the block;
/// - four skill calls per episode: the two right ones leave two to spare.
skillseq::skills::TaskConfig stage2Task() {
  skillseq::skills::TaskConfig t = skillseq::skills::TaskConfig::load(skillseq::skills::defaultTaskPath());
  // The world samples the task's objects (the scene's randomization: gave
  // their ranges at load).
  auto& drawer = t.scene.objects.drawers.at(0);
  auto& block = t.scene.objects.blocks.at(0);
  drawer.front_x = {0.765, 0.775};
  drawer.y = {-0.525, -0.515};
  block.x = {0.555, 0.565};
  block.y = {-0.125, -0.115};
  block.yaw = {-0.2, 0.2};
  t.bounds[static_cast<std::size_t>(SkillId::kPull)] = {{0.67, 0.75}, {-0.58, -0.46}};
  t.bounds[static_cast<std::size_t>(SkillId::kGrasp)] = {{0.53, 0.59}, {-0.15, -0.09}};
  t.env.max_steps = 4;
  return t;
}

std::string experiment(const std::string& name) { return skillseq::world::dataDir() + "/experiments/" + name; }

void expectSameFiles(const fs::path& a, const fs::path& b) { skillseq::test::expectSameRunFiles(a, b); }

/// The golden hash says only "same as before"; this says "right", from
/// episodes.csv alone, without the golden file. The improved agent saves one
/// positive sample per step that finishes a stage, of the highest stage the
/// step finished (skill_seq_agent.cpp: reward > 0 and new_stage > 0), and an
/// episode finishes stages 1..stage, each once. So per episode row, with d_k the
/// growth of samples_k over the previous row: d_k is 0 or 1; d_k = 1 only for
/// k <= stage; d_stage = 1 (the step that reached the episode's highest stage
/// saved it); sum d_k <= steps; and stage 1 is never skipped (no skill opens
/// the drawer and lifts the block at once), so samples_1 counts the episodes
/// with stage >= 1. Returns "" or the first violation.
std::string positiveSampleViolation(const std::string& episodes_csv) {
  std::istringstream in(episodes_csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) header.push_back(c);
  }
  const auto col = [&](const std::string& name) -> std::size_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("episodes.csv has no column " + name);
  };
  const std::size_t c_stage = col("stage"), c_steps = col("steps"), c_episode = col("episode");
  std::size_t c_samples[4];
  for (int k = 0; k < 4; ++k) c_samples[k] = col("samples_" + std::to_string(k + 1));
  long prev[4] = {0, 0, 0, 0};
  long reached_1 = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    if (f.size() < header.size()) return "short row: " + line;
    ++rows;
    const int stage = std::stoi(f[c_stage]), steps = std::stoi(f[c_steps]);
    const std::string at = "episode " + f[c_episode] + " (stage " + f[c_stage] + "): ";
    long sum = 0, d[4];
    for (int k = 0; k < 4; ++k) {
      const long now = std::stol(f[c_samples[k]]);
      d[k] = now - prev[k];
      prev[k] = now;
      if (d[k] < 0 || d[k] > 1) return at + "samples_" + std::to_string(k + 1) + " grew by " + std::to_string(d[k]);
      if (d[k] == 1 && k + 1 > stage) return at + "a sample of stage " + std::to_string(k + 1) + " it did not reach";
      sum += d[k];
    }
    if (stage >= 1 && d[stage - 1] != 1) return at + "no new sample of its highest stage";
    if (sum > steps) return at + std::to_string(sum) + " samples from " + std::to_string(steps) + " steps";
    reached_1 += stage >= 1 ? 1 : 0;
  }
  if (rows == 0) return "no episodes";
  if (prev[0] != reached_1)
    return "samples_1 is " + std::to_string(prev[0]) + " but " + std::to_string(reached_1) + " episodes reached stage 1";
  return "";
}

struct Fixture {
  Fixture() { skillseq::planning::silenceOmplLogs(); }
};

}  // namespace

BOOST_AUTO_TEST_CASE(the_positive_sample_check_can_fail) {
  const std::string head = "episode,env_steps,return,stage,explored,steps,invalid,collisions,end_reason,samples_1,"
                           "samples_2,samples_3,samples_4\n";
  BOOST_TEST(positiveSampleViolation(head + "1,4,-8,0,high,4,4,0,step_limit,0,0,0,0\n"
                                            "2,8,70,2,high,4,2,0,step_limit,1,1,0,0\n") == "");
  // A stage-2 sample in an episode that reached stage 1 only.
  BOOST_TEST(positiveSampleViolation(head + "1,4,58,1,high,4,3,0,step_limit,1,1,0,0\n") != "");
  // Stage 1 reached without a sample.
  BOOST_TEST(positiveSampleViolation(head + "1,4,58,1,high,4,3,0,step_limit,0,0,0,0\n") != "");
  // Two samples of one class in one episode.
  BOOST_TEST(positiveSampleViolation(head + "1,4,58,1,high,4,3,0,step_limit,2,0,0,0\n") != "");
  // Counts that shrink.
  BOOST_TEST(positiveSampleViolation(head + "1,4,58,1,high,4,3,0,step_limit,1,0,0,0\n"
                                            "2,8,-8,0,high,4,4,0,step_limit,0,0,0,0\n") != "");
}

BOOST_FIXTURE_TEST_SUITE(real_env, Fixture)

BOOST_AUTO_TEST_CASE(a_resumed_real_run_equals_an_uninterrupted_one) {
  // 40 skill executions, checkpoints every 3 episodes; killed after 5 episodes
  // (rows past the checkpoint at 3 are dropped on resume).
  sl::LearnerConfig c = sl::LearnerConfig::load(experiment("stage2_test.yaml"), registry().names());
  c.checkpoint_every = 3;
  c.eval.every = 20;
  c.eval.episodes = 2;
  sl::TaskEnvironment env(stage2Task());
  sl::TrainOptions o;
  o.seed = 5;
  o.steps = 40;
  const fs::path full = freshDir("full");
  o.out_dir = full.string();
  const sl::TrainResult a = sl::train(c, o, env, registry());
  BOOST_TEST(a.finished);

  o.out_dir = freshDir("resumed").string();
  o.stop_after_episodes = 5;
  BOOST_TEST(!sl::train(c, o, env, registry()).finished);
  o.resume = true;
  o.stop_after_episodes = 0;
  // A fresh environment object, as a new process would have.
  sl::TaskEnvironment env2(stage2Task());
  const sl::TrainResult b = sl::train(c, o, env2, registry());
  BOOST_TEST(b.finished);
  BOOST_TEST(b.episodes == a.episodes);
  expectSameFiles(full, o.out_dir);
}

BOOST_AUTO_TEST_CASE(sampled_ranges_and_reference_points_match_the_real_scene) {
  // low_level.input_bounds: randomization and parameter_frame: object read the
  // scene through EnvSpec: every reset lies in the sampled ranges (the closed
  // drawer's handle in the top `travel` of its x range), and the oracle's
  // parameters lie in each skill's relative box around its reference point
  // (exactly on it for Pull, Grasp and Put, whose reference is the oracle's target).
  const skillseq::skills::TaskConfig task = skillseq::skills::TaskConfig::load(skillseq::skills::defaultTaskPath());
  sl::TaskEnvironment env(task);
  const sl::EnvSpec& spec = env.spec();
  constexpr double kSettle = 1e-3;  // bodies settle a little at reset
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      const sl::Observation o = env.reset(seed);
      for (std::size_t i : {0u, 1u, 3u, 4u}) {
        BOOST_TEST(o[i] >= spec.sampled_low[i] - kSettle);
        BOOST_TEST(o[i] <= spec.sampled_high[i] + kSettle);
      }
      BOOST_TEST(o[3] >= spec.sampled_low[3] + task.scene.drawer.travel - kSettle);
      for (sl::SkillIndex s = 0; s < spec.num_skills; ++s) {
        const auto a = *env.expertParameters(s);
        const auto ref = spec.referenceOf(s).at(o);
        const auto& box = spec.relativeBoundsOf(s);
        const double dx = a.x - ref[0], dy = a.y - ref[1];
        BOOST_TEST((dx > box.x[0] && dx < box.x[1] && dy > box.y[0] && dy < box.y[1]),
                   spec.skillName(s) << " oracle at " << dx << ", " << dy << " from its reference");
        if (spec.skillName(s) != "push:drawer") BOOST_TEST(std::hypot(dx, dy) < 1e-9);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(observe_block_yaw_appends_the_folded_yaw_and_changes_nothing_else) {
  // env.observe_block_yaw: a 7th entry, the block's yaw folded into [-pi/4, pi/4)
  // (the scene samples it in that range, so at reset it is the layout's yaw);
  // the first six entries and the episode itself are the default's.
  skillseq::skills::TaskConfig task = skillseq::skills::TaskConfig::load(skillseq::skills::defaultTaskPath());
  sl::TaskEnvironment plain(task);
  task.env.observe_block_yaw = true;
  sl::TaskEnvironment yaw(task);
  BOOST_TEST(plain.spec().observation_size == 6);
  BOOST_TEST_REQUIRE(yaw.spec().observation_size == 7);
  for (const auto* v : {&yaw.spec().observation_low, &yaw.spec().observation_high, &yaw.spec().sampled_low,
                        &yaw.spec().sampled_high})
    BOOST_TEST(v->size() == 7u);
  BOOST_TEST(yaw.spec().observation_high[6] - yaw.spec().observation_low[6] == std::acos(-1.0) / 2);
  int turned = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      const sl::Observation a = plain.reset(seed), b = yaw.reset(seed);
      BOOST_TEST_REQUIRE(b.size() == 7u);
      for (std::size_t i = 0; i < 6; ++i) BOOST_TEST(a[i] == b[i]);
      const double layout = skillseq::world::layoutForSeed(task.scene, seed).blocks[0].yaw;
      BOOST_TEST(std::abs(b[6] - layout) < 1e-3);  // bodies settle a little at reset
      BOOST_TEST((b[6] >= -std::acos(-1.0) / 4 && b[6] < std::acos(-1.0) / 4));
      turned += std::abs(layout) > 0.1;
      const auto act = *plain.expertAction();
      const sl::EnvStep sa = plain.step(act.skill, act.x, act.y), sb = yaw.step(act.skill, act.x, act.y);
      BOOST_TEST(sb.observation.size() == 7u);
      BOOST_TEST(sa.reward == sb.reward);
      BOOST_TEST(sa.stage == sb.stage);
      for (std::size_t i = 0; i < 6; ++i) BOOST_TEST(sa.observation[i] == sb.observation[i]);
    }
  }
  BOOST_TEST(turned >= 3);  // the yaw is not trivially zero
}

BOOST_AUTO_TEST_CASE(target_inputs_size_the_network_independently_of_the_objects) {
  // low_level.input: target: every task's network has 3 + 4 inputs (the
  // target's x, y, z and a one-hot of the skill), whatever its objects; each
  // instance reads its own target's entries of the observation (grasp:blue the
  // blue block's, put:drawer the handle's) and its skill's one-hot.
  sl::LowLevelConfig c;
  c.input = "target";
  skillseq::Rng init(7);
  const sl::TaskEnvironment one(skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("drawer_block")));
  sl::TaskEnvironment three(skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("three_blocks")));
  const sl::ParameterPolicy p1(c, one.spec(), init), p3(c, three.spec(), init);
  BOOST_TEST(p1.network(0).inputs() == 7);
  BOOST_TEST(p3.network(0).inputs() == 7);
  const sl::EnvSpec& spec = three.spec();
  const sl::Observation o = three.reset(3);
  const auto index = [&](const std::string& name) {
    for (sl::SkillIndex s = 0; s < spec.num_skills; ++s)
      if (spec.skillName(s) == name) return s;
    BOOST_FAIL("no instance " << name);
    return -1;
  };
  const auto expect = [&](const std::string& name, std::size_t first, int skill) {
    const Eigen::VectorXd x = p3.input(o, index(name));
    BOOST_TEST_REQUIRE(x.size() == 7);
    for (std::size_t i = 0; i < 3; ++i)
      BOOST_TEST(x[static_cast<Eigen::Index>(i)] == 2.0 * (o[first + i] - spec.observation_low[first + i]) /
                                                           (spec.observation_high[first + i] - spec.observation_low[first + i]) -
                                                       1.0);
    for (int k = 0; k < 4; ++k) BOOST_TEST(x[3 + k] == (k == skill ? 1.0 : 0.0));
  };
  expect("grasp:blue", 3, 1);    // blocks red, blue, yellow: blue's x at 3
  expect("grasp:yellow", 6, 1);
  expect("put:drawer", 9, 3);    // then the handle
  expect("pull:drawer", 9, 0);
  sl::LearnerConfig bad;
  bad.low_level.input = "objects";
  BOOST_CHECK_THROW(bad.validate(), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(target_contents_inputs_report_the_blocks_inside_the_target_drawer) {
  // low_level.input: target_contents: 3 + 3 x 3 + 4 inputs on every task. At
  // the start three_blocks' drawer is empty (every slot 0); once the expert
  // has put red into it, put:drawer's first slot holds red's offset from the
  // drawer's centre over its half sizes and a 1, the other slots stay empty,
  // and an instance whose target holds nothing (grasp:blue) reports nothing.
  sl::LowLevelConfig c;
  c.input = "target_contents";
  skillseq::Rng init(7);
  const sl::TaskEnvironment one(skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("drawer_block")));
  const skillseq::skills::TaskConfig cfg =
      skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("three_blocks"));
  sl::TaskEnvironment three(cfg);
  const sl::ParameterPolicy p1(c, one.spec(), init), p3(c, three.spec(), init);
  BOOST_TEST(p1.network(0).inputs() == 16);
  BOOST_TEST(p3.network(0).inputs() == 16);
  const sl::EnvSpec& spec = three.spec();
  sl::SkillIndex put = -1, grasp_blue = -1;
  for (sl::SkillIndex s = 0; s < spec.num_skills; ++s) {
    if (spec.skillName(s) == "put:drawer") put = s;
    if (spec.skillName(s) == "grasp:blue") grasp_blue = s;
  }
  BOOST_TEST_REQUIRE((put >= 0 && grasp_blue >= 0));
  sl::Observation o = three.reset(3);
  const Eigen::VectorXd empty = p3.input(o, put);
  for (int i = 3; i < 12; ++i) BOOST_TEST(empty[i] == 0.0);
  BOOST_TEST(empty[12 + 3] == 1.0);  // put's one-hot
  while (three.stage() < 3) {  // drawer_open, red_grasped, red_in_drawer
    const auto a = *three.expertAction();
    o = three.step(a.skill, a.x, a.y).observation;
  }
  const Eigen::VectorXd x = p3.input(o, put);
  const auto centre = spec.referenceOf(put).at(o);
  const skillseq::world::DrawerConfig& d = cfg.scene.drawer;
  BOOST_TEST(x[3] == (o[0] - centre[0]) / (d.depth / 2));  // red is block 0
  BOOST_TEST(x[4] == (o[1] - centre[1]) / (d.width / 2));
  BOOST_TEST(x[5] == 1.0);
  BOOST_TEST((std::abs(x[3]) < 1.0 && std::abs(x[4]) < 1.0));
  for (int i = 6; i < 12; ++i) BOOST_TEST(x[i] == 0.0);
  // Everything before the slots is input: target's.
  sl::LowLevelConfig t;
  t.input = "target";
  const sl::ParameterPolicy pt(t, spec, init);
  const Eigen::VectorXd xt = pt.input(o, put);
  for (int i = 0; i < 3; ++i) BOOST_TEST(x[i] == xt[i]);
  const Eigen::VectorXd g = p3.input(o, grasp_blue);
  for (int i = 3; i < 12; ++i) BOOST_TEST(g[i] == 0.0);
}

BOOST_AUTO_TEST_CASE(the_object_frame_takes_a_table_region_as_a_fixed_point) {
  // put:table_left's reference is the region's centre, which no observation
  // entry holds (x_index -1): the object frame measures from that fixed
  // point, and the oracle's put is exactly on it. (Issue 28's benchmark found
  // this refused: an internal invariant failed on block_out_of_drawer.)
  const sl::TaskEnvironment env(
      skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("block_out_of_drawer")));
  sl::TaskEnvironment run(skillseq::skills::TaskConfig::load(skillseq::skills::resolveTaskPath("block_out_of_drawer")));
  const sl::EnvSpec& spec = env.spec();
  sl::SkillIndex put = -1;
  for (sl::SkillIndex s = 0; s < spec.num_skills; ++s)
    if (spec.skillName(s) == "put:table_left") put = s;
  BOOST_REQUIRE(put >= 0);
  BOOST_TEST(spec.referenceOf(put).x_index == -1);
  for (const char* input : {"observation", "target"}) {
    BOOST_TEST_CONTEXT(input) {
      sl::LowLevelConfig c;
      c.parameter_frame = "object";
      c.input = input;
      skillseq::Rng init(3);
      const sl::ParameterPolicy p(c, spec, init);
      const sl::Observation o = run.reset(4);
      const auto a = *run.expertParameters(put);
      const auto u = p.toFrame(o, put, a.x, a.y);
      BOOST_TEST(std::hypot(u[0], u[1]) < 1e-12);
      const auto back = p.toWorld(o, put, 0.01, -0.02);
      BOOST_TEST(back[0] == a.x + 0.01);
      BOOST_TEST(back[1] == a.y - 0.02);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_short_run_reaches_stage_2_and_matches_the_golden_values) {
  // Why it can pass in 300 steps (~75 episodes of 4 skill calls): in the narrowed
  // task above random parameters succeed at Pull about half the time and at
  // Grasp about one time in five; the high level's zero-initialized Q table
  // prefers untried skills over failed ones (a failure costs -2), so it tries
  // Pull and then Grasp within the first few dozen episodes; each success is
  // saved and the network (Adam 1e-3 here) moves toward the parameters that
  // worked, which in this scene range work again. The greedy policy on 4
  // evaluation scenes then opens the drawer and lifts the block.
  const sl::LearnerConfig c = sl::LearnerConfig::load(experiment("stage2_test.yaml"), registry().names());
  sl::TaskEnvironment env(stage2Task());
  sl::TrainOptions o;
  o.seed = 1;
  o.steps = 300;
  o.out_dir = freshDir("stage2").string();
  const sl::TrainResult r = sl::train(c, o, env, registry());
  BOOST_REQUIRE(r.last_eval.has_value());
  const sl::EvalResult& e = *r.last_eval;
  const auto samples = [&] {
    std::istringstream rows(slurp(fs::path(o.out_dir) / "episodes.csv"));
    std::string line, last;
    while (std::getline(rows, line)) last = line;
    return last;
  }();
  skillseq::FnvHash h;
  h.add(slurp(fs::path(o.out_dir) / "episodes.csv"));
  h.add(slurp(fs::path(o.out_dir) / "eval.csv"));
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(h.value()));
  BOOST_TEST_MESSAGE("stage-2 run: " << r.episodes << " episodes, eval " << e.stage_success[0] << ' '
                                     << e.stage_success[1] << ' ' << e.stage_success[2] << ' ' << e.stage_success[3]
                                     << ", return " << e.mean_return << ", last row " << samples << ", hash " << hash);

  BOOST_TEST(e.stage_success[0] > 0.0);
  BOOST_TEST(e.stage_success[1] > 0.0);
  // The independent check (it can fail where the hash would just be regenerated).
  const std::string violation = positiveSampleViolation(slurp(fs::path(o.out_dir) / "episodes.csv"));
  BOOST_TEST(violation.empty(), "positive samples vs stages in episodes.csv: " << violation);

  const std::string golden = skillseq::world::dataDir() + "/golden/learning_stage2.json";
  const char* update = std::getenv("SKILLSEQ_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    // A golden file records behaviour that passed its own checks, never a broken run.
    BOOST_REQUIRE_MESSAGE(violation.empty() && e.stage_success[0] > 0.0 && e.stage_success[1] > 0.0,
                          "refusing to regenerate " << golden << ": the run fails the checks above");
    std::ofstream out(golden);
    out << "{\n"
        << "  \"about\": \"tests/learning_real_test.cpp: improved, seed 1, 300 steps on the narrowed task; "
           "regenerate with SKILLSEQ_UPDATE_GOLDEN=1\",\n"
        << "  \"episodes\": " << r.episodes << ",\n"
        << "  \"steps\": " << r.steps << ",\n"
        << "  \"stage_success\": [" << sl::formatNumber(e.stage_success[0]) << ", "
        << sl::formatNumber(e.stage_success[1]) << ", " << sl::formatNumber(e.stage_success[2]) << ", "
        << sl::formatNumber(e.stage_success[3]) << "],\n"
        << "  \"mean_return\": " << sl::formatNumber(e.mean_return) << ",\n"
        << "  \"last_episode_row\": \"" << samples << "\",\n"
        << "  \"outputs_fnv\": \"" << hash << "\"\n"
        << "}\n";
    BOOST_TEST_MESSAGE("wrote " << golden);
    return;
  }
  BOOST_REQUIRE_MESSAGE(fs::exists(golden), golden << " missing; run with SKILLSEQ_UPDATE_GOLDEN=1");
  skillseq::ConfigMap g = skillseq::ConfigMap::loadFile(golden);
  std::string about, row, fnv;
  std::uint64_t episodes = 0, steps = 0;
  std::vector<double> success;
  double mean_return = 0;
  g.read("about", about);
  g.read("episodes", episodes);
  g.read("steps", steps);
  g.read("stage_success", success);
  g.read("mean_return", mean_return);
  g.read("last_episode_row", row);
  g.read("outputs_fnv", fnv);
  g.finish();
  // Rates and returns are sums of exact rewards over 4 scenes: 1e-9 only absorbs
  // decimal printing. The episode row and the hash are exact: any change to the
  // physics, planning, skills or learner shows here first; if it is intended,
  // regenerate with SKILLSEQ_UPDATE_GOLDEN=1 and say why in the commit.
  BOOST_TEST(r.episodes == episodes);
  BOOST_TEST(r.steps == steps);
  BOOST_REQUIRE(success.size() == 4u);
  for (int k = 0; k < 4; ++k) BOOST_TEST(std::abs(e.stage_success[static_cast<std::size_t>(k)] - success[static_cast<std::size_t>(k)]) < 1e-9);
  BOOST_TEST(std::abs(e.mean_return - mean_return) < 1e-9);
  BOOST_TEST(samples == row);
  BOOST_TEST(std::string(hash) == fnv);
}

BOOST_AUTO_TEST_SUITE_END()
