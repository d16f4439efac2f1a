// physics.carry rigid: a block held in the air, still in the hand, rides the
// hand kinematically until anything else touches it or the robot, or the
// gripper opens; the grasp and the put must end as with the friction grip
// stepped by ODE throughout ("dynamic").
#define BOOST_TEST_MODULE rigid_carry_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/task_env.h"

namespace sk = skillseq::skills;
namespace sw = skillseq::world;
using sk::SkillId;

namespace {

sk::TaskConfig withCarry(const char* mode) {
  sk::TaskConfig c = sk::TaskConfig::load(sk::defaultTaskPath());
  c.scene.physics.carry = mode;
  return c;
}

struct Run {
  int stage{0};
  std::uint64_t carry_steps{0};
  std::uint64_t result_hash{0};
  int carried_after_grasp{-1}, carried_after_put{-1};
  Eigen::Vector3d block_after_put{Eigen::Vector3d::Zero()};
  double worst_slip{0.0};       // ride steps: block pose change in the tool frame [m]
  int rides{0};                 // rides begun
};

// Pull, Grasp and Put with the oracle's parameters on scene `seed`.
Run pullGraspPut(const char* mode, std::uint64_t seed) {
  skillseq::planning::silenceOmplLogs();
  sk::TaskEnv env(withCarry(mode));
  env.reset(seed);
  Run r;
  bool riding = false;
  Eigen::Isometry3d X_TB0 = Eigen::Isometry3d::Identity();
  env.world().setStepObserver([&](const sw::World& w) {
    const sw::WorldState s = w.state();
    if (s.carried_block < 0) {
      riding = false;
      return;
    }
    const Eigen::Isometry3d X_TB = s.X_WT.inverse() * s.blocks[static_cast<std::size_t>(s.carried_block)].X_WB;
    if (!riding) {
      riding = true;
      ++r.rides;
      X_TB0 = X_TB;
    }
    r.worst_slip = std::max({r.worst_slip, (X_TB.translation() - X_TB0.translation()).norm(),
                             (X_TB.linear() - X_TB0.linear()).cwiseAbs().maxCoeff()});
  });
  for (SkillId skill : {SkillId::kPull, SkillId::kGrasp, SkillId::kPut}) {
    const int i = env.config().task.uniqueInstanceOf(skill);
    const sk::Action a = sk::oracleParameters(env, i);
    const sk::StepResult step = env.step(a.skill, a.x, a.y);
    r.stage = step.stage;
    const sw::WorldState s = env.world().state();
    if (skill == SkillId::kGrasp) r.carried_after_grasp = s.carried_block;
    if (skill == SkillId::kPut) {
      r.carried_after_put = s.carried_block;
      r.block_after_put = s.blocks[0].X_WB.translation();
      r.carry_steps = s.carry_steps;
    }
  }
  env.world().setStepObserver({});
  r.result_hash = env.resultHash();
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_block_rides_fixed_in_the_hand_and_is_released_in_the_drawer) {
  for (std::uint64_t seed : {2u, 5u}) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      const Run r = pullGraspPut("rigid", seed);
      BOOST_TEST(r.stage == 3);
      BOOST_TEST(r.rides >= 1);
      BOOST_TEST(r.carry_steps > 100u);   // the carry from the lift to over the drawer
      BOOST_TEST(r.carried_after_grasp == 0);  // lifted, still in the hand: riding
      BOOST_TEST(r.carried_after_put == -1);   // released: dynamic again
      BOOST_TEST(r.worst_slip < 1e-9);          // rigid: no slip in the hand
    }
  }
}

BOOST_AUTO_TEST_CASE(rigid_and_dynamic_carry_put_the_block_in_the_same_place) {
  for (std::uint64_t seed : {2u, 5u}) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      const Run rigid = pullGraspPut("rigid", seed);
      const Run dynamic = pullGraspPut("dynamic", seed);
      BOOST_TEST(dynamic.stage == 3);
      BOOST_TEST(dynamic.carry_steps == 0u);
      BOOST_TEST(dynamic.rides == 0);
      BOOST_TEST(rigid.result_hash != dynamic.result_hash);  // the physics differs...
      BOOST_TEST((rigid.block_after_put - dynamic.block_after_put).norm() < 0.005);  // ...the outcome not
    }
  }
}

BOOST_AUTO_TEST_CASE(the_same_rigid_run_twice_gives_the_same_hash) {
  BOOST_TEST(pullGraspPut("rigid", 2).result_hash == pullGraspPut("rigid", 2).result_hash);
}

BOOST_AUTO_TEST_CASE(a_force_on_the_riding_block_hands_it_back_to_ode) {
  skillseq::planning::silenceOmplLogs();
  sk::TaskEnv env(withCarry("rigid"));
  env.reset(2);
  for (SkillId skill : {SkillId::kPull, SkillId::kGrasp}) {
    const sk::Action a = sk::oracleParameters(env, env.config().task.uniqueInstanceOf(skill));
    env.step(a.skill, a.x, a.y);
  }
  sw::World& w = env.world();
  BOOST_TEST_REQUIRE(w.state().carried_block == 0);
  const Eigen::Vector3d v0 = w.state().blocks[0].velocity;
  w.applyForce(w.partIds().blocks[0], Eigen::Vector3d(0.0, 0.0, 30.0));  // upward, more than its weight
  BOOST_TEST(w.state().carried_block == -1);
  w.step();
  const sw::WorldState s = w.state();
  BOOST_TEST(s.carried_block == -1);
  BOOST_TEST(s.blocks[0].velocity.z() > v0.z());  // the force acted
}
