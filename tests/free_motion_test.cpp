// physics.free_motion: free steps (nothing touches the robot, the scene
// sleeps) follow the servo laws without ODE; `skip` also skips the contact
// pass while a motion bound proves the robot clear, and must equal `step`,
// which makes the pass every step, bit for bit.
#define BOOST_TEST_MODULE free_motion_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "world/detail/motion_bound.h"
#include "world/error.h"
#include "world/rng.h"
#include "world/robot_model.h"
#include "world/scene_config.h"
#include "world/world.h"

namespace sw = skillseq::world;
using sw::Vector7d;

namespace {

struct Fixture {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  std::shared_ptr<const sw::RobotModel> robot =
      std::make_shared<const sw::RobotModel>(sw::RobotModel::fromUrdfFile(config.robot));

  sw::SceneConfig withFreeMotion(const char* mode) const {
    sw::SceneConfig c = config;
    c.physics.free_motion = mode;
    return c;
  }
};

// Everything a run exposes after each step; equal traces mean equal runs.
struct Trace {
  std::vector<Vector7d> q;
  std::vector<std::array<double, 2>> fingers;
  std::vector<std::vector<std::pair<int, int>>> touching;
  std::vector<std::uint64_t> hashes;  // every 40 steps and at the end
  std::vector<sw::ContactRecord> log;
  sw::WorldState last;
};

// A fixed script: free moves, the gripper closing and opening in the air, the
// fingertips pressed onto the table (contact: dynamic steps), a force that
// wakes the block, and free moves again. Hashes are read only now and then,
// so the skip mode's bodies stay unplaced over whole stretches.
Trace script(sw::World& w) {
  Trace t;
  w.reset(3);
  const Vector7d start = w.state().q;
  Vector7d far = start;
  far[0] += 0.5;
  far[3] -= 0.3;
  Vector7d down = start;
  down[1] += 0.9;
  down[5] -= 0.8;
  const auto record = [&](int i) {
    t.q.push_back(w.jointPositions());
    t.fingers.push_back(w.fingerPositions());
    t.touching.push_back(w.touching());
    if (i % 40 == 0) t.hashes.push_back(w.stateHash());
  };
  int i = 0;
  const auto run = [&](int n) {
    for (int k = 0; k < n; ++k, ++i) {
      w.step();
      record(i);
    }
  };
  w.setArmTarget(far);
  run(150);
  w.closeGripper();
  run(120);
  w.openGripper();
  w.setArmTarget(start);
  run(150);
  w.setArmTarget(down);
  run(300);
  w.applyForce(w.partIds().blocks[0], Eigen::Vector3d(0.0, 0.4, 0.0));
  w.setArmTarget(far);
  run(300);
  t.hashes.push_back(w.stateHash());
  t.log = w.contactLog();
  t.last = w.state();
  return t;
}

}  // namespace

BOOST_FIXTURE_TEST_SUITE(free_motion, Fixture)

BOOST_AUTO_TEST_CASE(skip_equals_step_bit_for_bit) {
  sw::World skip(robot, withFreeMotion("skip"));
  sw::World step(robot, withFreeMotion("step"));
  const Trace a = script(skip);
  const Trace b = script(step);
  BOOST_TEST(a.hashes == b.hashes);
  BOOST_TEST(a.q == b.q);
  BOOST_TEST(a.fingers == b.fingers);
  BOOST_TEST(a.touching == b.touching);
  BOOST_REQUIRE(a.log.size() == b.log.size());
  for (std::size_t k = 0; k < a.log.size(); ++k) {
    BOOST_TEST(a.log[k].steps == b.log[k].steps);
    BOOST_TEST(a.log[k].first_step == b.log[k].first_step);
    BOOST_TEST(a.log[k].last_step == b.log[k].last_step);
    BOOST_TEST(a.log[k].max_depth == b.log[k].max_depth);
  }
  // Both took free steps; only skip left out contact passes, and most of them.
  BOOST_TEST(a.last.free_steps == b.last.free_steps);
  BOOST_TEST(a.last.free_steps > 400u);
  BOOST_TEST(b.last.unchecked_steps == 0u);
  BOOST_TEST(a.last.unchecked_steps > a.last.free_steps / 2);
  // The script reached the table (dynamic steps happened).
  BOOST_TEST(a.last.free_steps < a.last.step);
  bool table = false;
  for (const auto& r : a.log)
    if (skip.isRobotPart(r.a) != skip.isRobotPart(r.b) && (r.a == skip.partIds().table || r.b == skip.partIds().table))
      table = true;
  BOOST_TEST(table);
}

BOOST_AUTO_TEST_CASE(the_same_run_twice_gives_the_same_hashes) {
  // Placement on demand must not depend on what was read before.
  sw::World w(robot, withFreeMotion("skip"));
  const Trace a = script(w);
  const Trace b = script(w);
  BOOST_TEST(a.hashes == b.hashes);
}

BOOST_AUTO_TEST_CASE(free_steps_follow_the_finger_servo_law) {
  // The left finger moves at clamp(k (target - q), v_max), the right one
  // follows the left at clamp(k_mimic (q_left - q_right), v_mimic).
  sw::World w(robot, withFreeMotion("skip"));
  w.reset(3);
  for (int i = 0; i < 40; ++i) w.step();  // the block falls asleep
  w.closeGripper();
  const sw::ControlConfig& k = config.control;
  const double h = config.physics.dt, travel = w.fingerTravel();
  double worst = 0.0;
  int free = 0;
  for (int i = 0; i < 100; ++i) {
    const auto [ql, qr] = w.fingerPositions();
    const std::uint64_t before = w.state().free_steps;
    w.step();
    if (w.state().free_steps == before) continue;
    ++free;
    const double target = k.finger_inset;
    const double el = std::clamp(ql + h * std::clamp(k.finger_gain * (target - ql), -k.finger_max_speed, k.finger_max_speed), 0.0, travel);
    const double er = std::clamp(qr + h * std::clamp(k.mimic_gain * (ql - qr), -k.mimic_max_speed, k.mimic_max_speed), 0.0, travel);
    worst = std::max({worst, std::abs(w.fingerPositions()[0] - el), std::abs(w.fingerPositions()[1] - er)});
  }
  BOOST_TEST(free > 90);
  BOOST_TEST(worst == 0.0);
  // The placed finger bodies agree with the kinematic state.
  const sw::WorldState s = w.state();
  BOOST_TEST(std::abs(s.finger_left - w.fingerPositions()[0]) < 1e-9);
  BOOST_TEST(std::abs(s.finger_right - w.fingerPositions()[1]) < 1e-9);
}

BOOST_AUTO_TEST_CASE(dynamic_takes_no_free_steps_and_stays_close) {
  // free_motion: dynamic steps ODE every step with dynamic fingers (the physics
  // before free motion; determinism_test pins its sim hash to 5d49059's). The
  // kinematic free steps change the run only slightly.
  sw::World skip(robot, withFreeMotion("skip"));
  const Trace a = script(skip);
  sw::World dyn(robot, withFreeMotion("dynamic"));
  const Trace b = script(dyn);
  BOOST_TEST(b.last.free_steps == 0u);
  BOOST_TEST(b.last.unchecked_steps == 0u);
  BOOST_TEST(a.hashes.back() != b.hashes.back());
  BOOST_TEST((a.last.q - b.last.q).cwiseAbs().maxCoeff() < 1e-3);
}

BOOST_AUTO_TEST_CASE(a_step_multiple_advances_that_many_dt_on_the_servo_law) {
  // World::setStepMultiple(m): each step is m physics.dt long, for the clock
  // and for the servo law (free steps land on q + m dt v); reset restores 1.
  sw::World w(robot, config);
  w.reset(3);
  for (int i = 0; i < 40; ++i) w.step();  // the scene falls asleep
  BOOST_CHECK_THROW(w.setStepMultiple(0), skillseq::Error);
  w.setStepMultiple(3);
  BOOST_TEST(w.stepMultiple() == 3);
  Vector7d target = w.jointPositions();
  target[0] += 0.2;
  w.setArmTarget(target);
  const double h = 3 * config.physics.dt, t0 = w.state().time;
  double worst = 0.0;
  for (int i = 0; i < 20; ++i) {
    const Vector7d q = w.jointPositions();
    w.step();
    for (int j = 0; j < 7; ++j) {
      const sw::Link& l = robot->link(robot->arm().joints[static_cast<std::size_t>(j)]);
      const double v = std::clamp(config.control.arm_gain * (target[j] - q[j]), -l.velocity, l.velocity);
      worst = std::max(worst, std::abs(w.jointPositions()[j] - std::clamp(q[j] + h * v, l.lower, l.upper)));
    }
  }
  BOOST_TEST(worst == 0.0);
  BOOST_TEST(w.state().time - t0 == 20 * h, boost::test_tools::tolerance(1e-12));
  w.reset(3);
  BOOST_TEST(w.stepMultiple() == 1);
}

BOOST_AUTO_TEST_CASE(motion_bound_contains_every_point_move) {
  // For random postures and changes, no collision-shape point of any moving
  // body moves farther than the bound (box corners and points on round shapes).
  std::vector<sw::detail::MotionBound::Body> bodies;
  const auto& links = robot->links();
  std::vector<int> body_of(links.size(), -1);
  for (std::size_t i = 0; i < links.size(); ++i) {
    const sw::Link& l = links[i];
    if (l.parent >= 0 && l.joint_type == sw::JointType::kFixed) {
      body_of[i] = body_of[static_cast<std::size_t>(l.parent)];
    } else if (l.parent >= 0) {
      body_of[i] = static_cast<int>(bodies.size());
      bodies.push_back({static_cast<int>(i), {}});
    }
    if (body_of[i] >= 0) bodies[static_cast<std::size_t>(body_of[i])].links.push_back(static_cast<int>(i));
  }
  const sw::detail::MotionBound bound(*robot, bodies);
  BOOST_REQUIRE(bound.bodies() == 9u);
  const sw::ArmChain& arm = robot->arm();
  // Points of a shape in its own frame: box corners, cylinder/capsule rims and ends, sphere poles.
  const auto points = [](const sw::Shape& s) {
    std::vector<Eigen::Vector3d> p;
    const Eigen::Vector3d h = 0.5 * s.size;
    if (s.type == sw::Shape::Type::kBox) {
      for (int c = 0; c < 8; ++c) p.emplace_back(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z());
    } else {
      const double r = s.size.x(), half = s.type == sw::Shape::Type::kSphere ? 0.0 : 0.5 * s.size.y();
      for (int a = 0; a < 8; ++a)
        for (double z : {-half, half})
          p.emplace_back(r * std::cos(a * 0.785398), r * std::sin(a * 0.785398), z);
    }
    return p;
  };
  skillseq::Rng rng(11);
  double tightest = 1e9;  // smallest bound / actual ratio seen
  for (int trial = 0; trial < 300; ++trial) {
    Vector7d q, dq;
    for (int j = 0; j < 7; ++j) {
      const sw::Link& l = robot->link(arm.joints[static_cast<std::size_t>(j)]);
      q[j] = rng.uniform(l.lower, l.upper);
      dq[j] = rng.uniform(-0.2, 0.2);
    }
    const double travel = robot->link(arm.finger_left).upper;
    const double f0 = rng.uniform(0.0, travel), f1 = rng.uniform(0.0, travel);
    const double df0 = rng.uniform(-0.01, 0.01), df1 = rng.uniform(-0.01, 0.01);
    const std::vector<Eigen::Isometry3d> A = [&] { std::vector<Eigen::Isometry3d> X; robot->linkPoses(q, f0, -f1, X); return X; }();
    const std::vector<Eigen::Isometry3d> B = [&] { std::vector<Eigen::Isometry3d> X; robot->linkPoses(q + dq, f0 + df0, -(f1 + df1), X); return X; }();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const int ref = bodies[b].ref_link;
      const double ds = ref == arm.finger_left ? std::abs(df0) : ref == arm.finger_right ? std::abs(df1) : 0.0;
      const double limit = bound.displacement(b, dq.cwiseAbs(), ds);
      double worst = 0.0;
      for (int li : bodies[b].links)
        for (const sw::Shape& s : links[static_cast<std::size_t>(li)].collisions)
          for (const Eigen::Vector3d& p : points(s)) {
            const Eigen::Vector3d pa = A[static_cast<std::size_t>(li)] * s.X_LS * p;
            const Eigen::Vector3d pb = B[static_cast<std::size_t>(li)] * s.X_LS * p;
            worst = std::max(worst, (pa - pb).norm());
          }
      BOOST_TEST(worst <= limit, "body " << b << " moved " << worst << " > bound " << limit);
      if (worst > 1e-4) tightest = std::min(tightest, limit / worst);
    }
  }
  // The bound is not vacuous either: within a small factor of the real motion somewhere.
  BOOST_TEST(tightest < 3.0);
}

BOOST_AUTO_TEST_SUITE_END()
