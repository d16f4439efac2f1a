// The four skills, the task environment's rewards and the oracle, on the real
// ODE world with OMPL planning.
#define BOOST_TEST_MODULE skills_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "planning/kinematics.h"
#include "planning/motion_planner.h"
#include "skills/motion_executor.h"
#include "skills/oracle.h"
#include "skills/task_env.h"
#include "world/error.h"

namespace sk = skillseq::skills;
using sk::SkillId;

namespace {

// The task's one instance of `skill` (the paper's task: instance i is skill i).
sk::SkillIndex instanceOf(const sk::TaskEnv& e, SkillId skill) {
  const int i = e.config().task.uniqueInstanceOf(skill);
  BOOST_REQUIRE(i >= 0);
  return i;
}
SkillId skillOf(const sk::TaskEnv& e, sk::SkillIndex i) {
  return e.config().task.skills[static_cast<std::size_t>(i)].skill;
}

struct EnvFixture {
  EnvFixture() { skillseq::planning::silenceOmplLogs(); }
  sk::TaskConfig config = sk::TaskConfig::load(sk::defaultTaskPath());
  sk::TaskEnv env{config};

  // Runs the oracle until the env reaches `stage` (or fails).
  void oracleTo(int stage) {
    while (!env.done() && env.stage() < stage) {
      const sk::Action a = sk::oracleAction(env);
      env.step(a.skill, a.x, a.y);
    }
    BOOST_REQUIRE(env.stage() == stage);
  }
  sk::StepResult oracleStep(SkillId skill, double dx = 0.0, double dy = 0.0) {
    const sk::Action a = sk::oracleParameters(env, instanceOf(env, skill));
    return env.step(a.skill, a.x + dx, a.y + dy);
  }
};

}  // namespace

BOOST_FIXTURE_TEST_SUITE(skills_on_fixed_scenes, EnvFixture)

BOOST_AUTO_TEST_CASE(each_skill_succeeds_with_oracle_parameters) {
  for (std::uint64_t seed : {2u, 5u}) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      env.reset(seed);
      const sk::StepResult pull = oracleStep(SkillId::kPull);
      BOOST_TEST(pull.outcome.completed(), pull.outcome.reason);
      BOOST_TEST(pull.new_stage == 1);
      BOOST_TEST(env.world().state().drawers[0].opening >= config.scene.stages.drawer_open);
      const sk::StepResult grasp = oracleStep(SkillId::kGrasp);
      BOOST_TEST(grasp.new_stage == 2, grasp.outcome.reason);
      const sk::StepResult put = oracleStep(SkillId::kPut);
      BOOST_TEST(put.new_stage == 3, put.outcome.reason);
      const sk::StepResult push = oracleStep(SkillId::kPush);
      BOOST_TEST(push.new_stage == 4, push.outcome.reason);
      BOOST_TEST(env.world().state().drawers[0].opening <= config.scene.stages.drawer_closed);
      BOOST_TEST(push.done);
      BOOST_TEST(push.end_reason == "task_done");
    }
  }
}

BOOST_AUTO_TEST_CASE(a_gripper_action_ends_once_the_fingers_are_still) {
  // motion.gripper_settle: Grasp closes on the block and stops waiting once the
  // fingers stall on it; 0 waits gripper_close_time out. Same outcome, fewer steps.
  const auto graspSteps = [&](double settle, double& opening) {
    sk::TaskConfig c = config;
    c.motion.gripper_settle = settle;
    sk::TaskEnv e(c);
    e.reset(2);
    const sk::Action pull = sk::oracleParameters(e, instanceOf(e, SkillId::kPull));
    e.step(SkillId::kPull, pull.x, pull.y);
    const sk::Action a = sk::oracleParameters(e, instanceOf(e, SkillId::kGrasp));
    const sk::StepResult r = e.step(SkillId::kGrasp, a.x, a.y);
    BOOST_TEST(r.new_stage == 2, r.outcome.reason);
    opening = skillseq::world::gripperOpening(e.world().state());
    return r.outcome.sim_steps;
  };
  double early_opening = 0.0, full_opening = 0.0;
  const std::uint64_t early = graspSteps(config.motion.gripper_settle, early_opening);
  const std::uint64_t full = graspSteps(0.0, full_opening);
  BOOST_TEST(config.motion.gripper_settle > 0.0);
  BOOST_TEST(early < full);
  // Closed on the 40 mm block either way (the fingers' closed gap is 16 mm).
  BOOST_TEST(early_opening == full_opening, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(guarded_moves_get_the_whole_arm_and_other_contact_only_the_wrist) {
  // physics.contact_dynamic_links 3: the pull stroke drags the drawer with a
  // dynamic wrist on a kinematic upper arm; the push stroke is guarded (it
  // ends when the arm stalls on the closed drawer), so all 7 links are dynamic.
  BOOST_REQUIRE(config.scene.physics.contact_dynamic_links == 3);
  std::map<SkillId, std::map<int, int>> contact_steps;  // skill -> kinematic links -> steps
  SkillId running = SkillId::kPull;
  env.world().setStepObserver([&](const skillseq::world::World& w) {
    const int links = w.state().kinematic_links;
    if (links < 7) ++contact_steps[running][links];
  });
  env.reset(2);
  while (!env.done()) {
    const sk::Action a = sk::oracleAction(env);
    running = skillOf(env, a.skill);
    env.step(a.skill, a.x, a.y);
  }
  env.world().setStepObserver({});
  BOOST_TEST(env.stage() == 4);
  BOOST_TEST(contact_steps[SkillId::kPull].size() == 1u);
  BOOST_TEST(contact_steps[SkillId::kPull][4] > 100);
  BOOST_TEST(contact_steps[SkillId::kPush][0] > 50);
}

BOOST_AUTO_TEST_CASE(contact_motions_step_at_their_multiple_of_dt) {
  // pull.stroke_step_multiple 2, push.stroke_step_multiple 4, grasp.lift_step_multiple 2
  // and (set here) put.carry_step_multiple 3: those motions (and nothing else)
  // step the physics at that multiple of physics.dt, fewer steps for the same
  // simulated time; the rate is back to 1 after each skill. With all at 1 no
  // step is coarser.
  BOOST_REQUIRE(config.put.carry_step_multiple == 1);  // the default
  config.put.carry_step_multiple = 3;
  const std::map<SkillId, int> multiple = {{SkillId::kPull, config.pull.stroke_step_multiple},
                                           {SkillId::kPush, config.push.stroke_step_multiple},
                                           {SkillId::kGrasp, config.grasp.lift_step_multiple},
                                           {SkillId::kPut, config.put.carry_step_multiple}};
  BOOST_REQUIRE((multiple == std::map<SkillId, int>{{SkillId::kPull, 2}, {SkillId::kPush, 4}, {SkillId::kGrasp, 2}, {SkillId::kPut, 3}}));
  const auto episode = [](const sk::TaskConfig& c) {
    sk::TaskEnv e(c);
    std::map<SkillId, std::map<int, int>> steps;  // skill -> step multiple -> steps
    SkillId running = SkillId::kPull;
    e.world().setStepObserver([&](const skillseq::world::World& w) { ++steps[running][w.stepMultiple()]; });
    e.reset(2);
    std::uint64_t sim_steps = 0;
    while (!e.done()) {
      const sk::Action a = sk::oracleAction(e);
      running = skillOf(e, a.skill);
      sim_steps += e.step(a.skill, a.x, a.y).outcome.sim_steps;
      BOOST_TEST(e.world().stepMultiple() == 1);
    }
    BOOST_TEST(e.stage() == 4);
    return std::make_pair(steps, sim_steps);
  };
  const auto [coarse, coarse_steps] = episode(config);
  for (const auto& [skill, m] : multiple) {
    BOOST_TEST_CONTEXT(sk::toString(skill)) {
      const std::map<int, int>& by_multiple = coarse.at(skill);
      BOOST_TEST(by_multiple.size() == 2u);
      BOOST_TEST(by_multiple.count(1) == 1u);
      BOOST_TEST(by_multiple.count(m) == 1u);
      BOOST_TEST(by_multiple.at(m) > 10);
    }
  }
  sk::TaskConfig fine = config;
  fine.pull.stroke_step_multiple = fine.push.stroke_step_multiple = 1;
  fine.grasp.lift_step_multiple = fine.put.carry_step_multiple = 1;
  const auto [base, base_steps] = episode(fine);
  for (const auto& [skill, by_multiple] : base) BOOST_TEST(by_multiple.size() == 1u);
  BOOST_TEST(coarse_steps < base_steps);
}

BOOST_AUTO_TEST_CASE(pull_and_grasp_fail_with_far_off_parameters) {
  env.reset(2);
  const sk::StepResult pull = oracleStep(SkillId::kPull, -0.10, 0.0);  // 10 cm short of the bar
  BOOST_TEST(pull.new_stage == 0);
  BOOST_TEST(pull.invalid);
  BOOST_TEST(pull.reward == config.env.rewards.invalid);
  BOOST_TEST(env.world().state().drawers[0].opening < config.scene.stages.drawer_open);
  oracleTo(1);
  const sk::StepResult grasp = oracleStep(SkillId::kGrasp, 0.0, 0.08);  // beside the block
  BOOST_TEST(grasp.new_stage == 0);
  BOOST_TEST(grasp.reward == config.env.rewards.invalid);
}

BOOST_AUTO_TEST_CASE(put_and_push_fail_with_far_off_parameters) {
  env.reset(5);
  oracleTo(2);
  const sk::StepResult put = oracleStep(SkillId::kPut, -0.25, 0.30);  // over the table, not the drawer
  BOOST_TEST(put.new_stage == 0);
  const skillseq::world::World& w = env.world();
  BOOST_TEST(!skillseq::world::blockIn(w.state(), w.config(), w.partIds(), 0, 0));
  env.reset(5);
  oracleTo(3);
  const sk::StepResult push = oracleStep(SkillId::kPush, 0.0, 0.25);  // beside the cabinet
  BOOST_TEST(push.new_stage == 0);
  BOOST_TEST(env.world().state().drawers[0].opening > config.scene.stages.drawer_closed);
}

BOOST_AUTO_TEST_CASE(an_oracle_episode_earns_exactly_the_stage_rewards) {
  env.reset(3);
  std::vector<double> rewards;
  while (!env.done()) {
    const sk::Action a = sk::oracleAction(env);
    rewards.push_back(env.step(a.skill, a.x, a.y).reward);
  }
  BOOST_TEST(rewards == (std::vector<double>{60, 70, 80, 100}), boost::test_tools::per_element());
  BOOST_CHECK_THROW(env.step(SkillId::kPull, 0.7, -0.5), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(oracle_episodes_are_bit_identical_across_runs) {
  auto episode = [&](sk::TaskEnv& e, std::uint64_t seed) {
    e.reset(seed);
    while (!e.done()) {
      const sk::Action a = sk::oracleAction(e);
      e.step(a.skill, a.x, a.y);
    }
    return std::make_pair(e.resultHash(), e.world().stateHash());
  };
  const auto first = episode(env, 4);
  episode(env, 6);  // something else in between
  sk::TaskEnv other(config);
  BOOST_TEST(first.first == episode(env, 4).first);
  BOOST_TEST(first.second == env.world().stateHash());
  BOOST_TEST(first.first == episode(other, 4).first);
  BOOST_TEST(first.first != episode(other, 6).first);
}

BOOST_AUTO_TEST_CASE(an_invalid_step_costs_two_and_the_step_limit_ends_the_episode) {
  sk::TaskConfig short_config = config;
  short_config.env.max_steps = 2;
  sk::TaskEnv short_env(short_config);
  short_env.reset(1);
  const sk::StepResult a = short_env.step(SkillId::kPut, 0.6, -0.5);  // nothing held
  BOOST_TEST(a.invalid);
  BOOST_TEST(!a.collision);
  BOOST_TEST(a.reward == -2.0);
  BOOST_TEST(!a.done);
  const sk::StepResult b = short_env.step(SkillId::kPush, 0.5, -0.5);  // drawer already closed
  BOOST_TEST(b.reward == -2.0);
  BOOST_TEST(b.done);
  BOOST_TEST(b.end_reason == "step_limit");
}

BOOST_AUTO_TEST_CASE(unreachable_parameters_are_an_outcome_not_a_crash) {
  env.reset(1);
  const sk::StepResult r = env.step(SkillId::kGrasp, 1.6, -1.2);
  BOOST_TEST(!r.outcome.completed());
  BOOST_TEST(sk::toString(r.outcome.status) == "unreachable");
  BOOST_TEST(!r.outcome.reason.empty());
  BOOST_TEST(r.reward == -2.0);
  // The env keeps working afterwards.
  const sk::StepResult pull = oracleStep(SkillId::kPull);
  BOOST_TEST(pull.new_stage == 1);
}

BOOST_AUTO_TEST_CASE(attach_mode_binds_the_block_only_while_grasped) {
  sk::TaskConfig attach = config;
  attach.grasp.mode = "attach";
  sk::TaskEnv e(attach);
  e.reset(2);
  auto step = [&](SkillId s) {
    const sk::Action a = sk::oracleParameters(e, instanceOf(e, s));
    return e.step(a.skill, a.x, a.y);
  };
  BOOST_TEST(step(SkillId::kPull).new_stage == 1);
  BOOST_TEST(!e.world().graspAttached());
  BOOST_TEST(step(SkillId::kGrasp).new_stage == 2);
  BOOST_TEST(e.world().graspAttached());
  BOOST_TEST(step(SkillId::kPut).new_stage == 3);
  BOOST_TEST(!e.world().graspAttached());
  // Friction mode never creates the joint.
  env.reset(2);
  oracleTo(2);
  BOOST_TEST(!env.world().graspAttached());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(penalties, EnvFixture)

BOOST_AUTO_TEST_CASE(a_disallowed_contact_is_reported_as_a_collision) {
  // Drive the gripper into the table on purpose: the planner is told to
  // ignore the table, the contact monitor is not.
  env.reset(1);
  auto kinematics = std::make_shared<const skillseq::planning::Kinematics>(env.world().robotPtr());
  sk::MotionExecutor ex(env.world(), config, kinematics);
  ex.begin(skillseq::Rng(1));
  std::vector<int> all;
  for (std::size_t i = 0; i < env.world().robot().links().size(); ++i) all.push_back(static_cast<int>(i));
  ex.plannerAllow({{all, env.world().partIds().table}});
  Eigen::Isometry3d down = ex.toolPose();
  down.translation() = Eigen::Vector3d(0.55, -0.40, config.scene.table.top_z - 0.01);
  ex.moveToPose(ex.toolPose(), "stay");
  ex.moveLine(down, 0.1, sk::LineMode::kContact, "into the table");
  const sk::SkillOutcome o = ex.finish();
  BOOST_TEST(o.collision);
  BOOST_TEST(o.collision_pair.find("|table") != std::string::npos, o.collision_pair);
}

BOOST_AUTO_TEST_CASE(a_block_knocked_off_the_table_is_a_collision_and_ends_the_episode) {
  sk::TaskConfig edge = config;
  // Scenes whose block starts half over the table's near edge: it falls.
  edge.scene.objects.blocks.at(0).x = {edge.scene.table.x[0] - 0.005, edge.scene.table.x[0] - 0.005};
  sk::TaskEnv e(edge);
  e.reset(1);
  const sk::StepResult r = e.step(SkillId::kPush, 0.5, -0.5);
  BOOST_TEST(r.collision);
  BOOST_TEST(r.reward == config.env.rewards.collision);
  BOOST_TEST(r.done);
  BOOST_TEST(r.end_reason == "block_off_table");
}

BOOST_AUTO_TEST_SUITE_END()

// three_blocks' scene 5070: yellow lies beside red, so over red's aligned yaw
// every pre-grasp posture puts a finger on yellow. grasp.other_axis turns the
// gripper a quarter turn and grasps; without it the skill fails, naming yellow.
BOOST_AUTO_TEST_CASE(grasp_other_axis_grasps_a_block_whose_aligned_axis_is_blocked) {
  skillseq::planning::silenceOmplLogs();
  sk::TaskConfig config = sk::TaskConfig::load(sk::taskPathFrom("", "three_blocks"));
  BOOST_REQUIRE(config.grasp.other_axis);
  const int red = config.task.skillIndex("grasp:red");
  BOOST_REQUIRE(red >= 0);
  for (const bool other_axis : {false, true}) {
    BOOST_TEST_CONTEXT("other_axis " << other_axis) {
      config.grasp.other_axis = other_axis;
      sk::TaskEnv env(config);
      env.reset(5070);
      const sk::Action pull = sk::oracleAction(env);
      BOOST_REQUIRE(env.step(pull.skill, pull.x, pull.y).new_stage == 1);
      const sk::Action a = sk::oracleParameters(env, red);
      const sk::StepResult grasp = env.step(a.skill, a.x, a.y);
      if (other_axis) {
        BOOST_TEST(grasp.new_stage == 2, grasp.outcome.reason);
      } else {
        BOOST_TEST(env.stage() == 1);
        BOOST_TEST(grasp.outcome.reason.find("pre-grasp: IK unreachable") != std::string::npos, grasp.outcome.reason);
        BOOST_TEST(grasp.outcome.reason.find("|yellow") != std::string::npos, grasp.outcome.reason);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(task_config_rejects_bad_values_with_file_and_key) {
  const std::string path = (std::filesystem::temp_directory_path() / "skillseq_task_test.yaml").string();
  std::ofstream(path) << "scene: " << skillseq::world::defaultScenePath() << "\npull:\n  stroke: 0.5\n";
  BOOST_CHECK_EXCEPTION(sk::TaskConfig::load(path), skillseq::ConfigError, [&](const skillseq::ConfigError& e) {
    const std::string w = e.what();
    return w.find(path + ":3:") == 0 && w.find("pull.stroke") != std::string::npos;
  });
  std::ofstream(path) << "scene: " << skillseq::world::defaultScenePath() << "\nbounds:\n  pul: {x: [0, 1]}\n";
  BOOST_CHECK_EXCEPTION(sk::TaskConfig::load(path), skillseq::ConfigError, [&](const skillseq::ConfigError& e) {
    return std::string(e.what()).find("unknown key 'bounds.pul'") != std::string::npos;
  });
  std::ofstream(path) << "scene: " << skillseq::world::defaultScenePath() << "\npush:\n  stroke_step_multiple: 9\n";
  BOOST_CHECK_EXCEPTION(sk::TaskConfig::load(path), skillseq::ConfigError, [&](const skillseq::ConfigError& e) {
    const std::string w = e.what();
    return w.find(path + ":3:") == 0 && w.find("push.stroke_step_multiple") != std::string::npos &&
           w.find("[1, 8]") != std::string::npos;
  });
  BOOST_CHECK_THROW(sk::skillFromString("shove"), skillseq::ConfigError);
  for (SkillId s : sk::kAllSkills) BOOST_TEST((sk::skillFromString(sk::toString(s)) == s));
}
