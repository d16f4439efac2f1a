// Tests of the robot description and the ODE world (the predicates: predicates_test).
#define BOOST_TEST_MODULE world_test
#include <boost/test/unit_test.hpp>

#include "tests/test_support.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "world/error.h"
#include "world/robot_model.h"
#include "world/scene_config.h"
#include "world/predicates.h"
#include "world/world.h"

namespace sw = skillseq::world;
using sw::Vector7d;

namespace {

struct SceneFixture {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  std::shared_ptr<const sw::RobotModel> robot =
      std::make_shared<const sw::RobotModel>(sw::RobotModel::fromUrdfFile(config.robot));
};

Vector7d home(const sw::SceneConfig& c) {
  Vector7d q;
  for (int j = 0; j < 7; ++j) q[j] = c.control.home[static_cast<std::size_t>(j)];
  return q;
}

sw::SceneConfig withArm(sw::SceneConfig c, const char* arm) {
  c.physics.arm = arm;
  return c;
}

// Joint j's position one step after q under the servo law toward `target`
// (no feed-forward): q + dt clamp(k (target - q), v_max), within the limits.
double servoStep(const sw::RobotModel& robot, const sw::SceneConfig& c, const Vector7d& q,
                 const Vector7d& target, int j) {
  const sw::Link& l = robot.link(robot.arm().joints[static_cast<std::size_t>(j)]);
  const double v = std::clamp(c.control.arm_gain * (target[j] - q[j]), -l.velocity, l.velocity);
  return std::clamp(q[j] + c.physics.dt * v, l.lower, l.upper);
}

// A target from q that presses the fingertips into the table: s1 down, w1 up.
Vector7d pressedIntoTable(Vector7d q) {
  q[1] += 0.9;
  q[5] -= 0.8;
  return q;
}

}  // namespace

BOOST_FIXTURE_TEST_SUITE(robot_description, SceneFixture)

BOOST_AUTO_TEST_CASE(urdf_has_seven_revolute_and_two_prismatic_joints_with_fact_sheet_limits) {
  int revolute = 0, prismatic = 0;
  for (const sw::Link& l : robot->links()) {
    revolute += l.joint_type == sw::JointType::kRevolute;
    prismatic += l.joint_type == sw::JointType::kPrismatic;
  }
  BOOST_TEST(revolute == 7);
  BOOST_TEST(prismatic == 2);
  // shared/facts/baxter.md §1, final xacro row.
  const double lower[7] = {-1.70167993878, -2.147, -3.05417993878, -0.05, -3.059, -1.57079632679, -3.059};
  const double upper[7] = {1.70167993878, 1.047, 3.05417993878, 2.618, 3.059, 2.094, 3.059};
  const double velocity[7] = {1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0};
  const double effort[7] = {50, 50, 50, 50, 15, 15, 15};
  for (std::size_t j = 0; j < 7; ++j) {
    const sw::Link& l = robot->link(robot->arm().joints[j]);
    BOOST_TEST_CONTEXT("joint " << l.joint) {
      BOOST_TEST(l.lower == lower[j], boost::test_tools::tolerance(1e-9));
      BOOST_TEST(l.upper == upper[j], boost::test_tools::tolerance(1e-9));
      BOOST_TEST(l.velocity == velocity[j]);
      BOOST_TEST(l.effort == effort[j]);
      BOOST_TEST(l.axis.isApprox(Eigen::Vector3d::UnitZ()));
      BOOST_TEST(l.inertial.has_value());
    }
  }
  const sw::Link& left = robot->link(robot->arm().finger_left);
  const sw::Link& right = robot->link(robot->arm().finger_right);
  BOOST_TEST(left.lower == 0.0);
  BOOST_TEST(left.upper == 0.020833, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(right.lower == -0.020833, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(right.upper == 0.0);
  BOOST_TEST(left.effort == 20.0);
}

BOOST_AUTO_TEST_CASE(ode_bodies_at_zero_configuration_match_the_fact_sheet) {
  sw::World w(robot, config);
  w.reset(w.layout(), 1, Vector7d::Zero());
  const std::vector<Eigen::Isometry3d> X = w.linkPoses();
  for (const auto& [name, p] : skillseq::test::zeroConfigurationOrigins()) {
    BOOST_TEST_CONTEXT(name) {
      const Eigen::Vector3d got = X[static_cast<std::size_t>(robot->linkIndex(name))].translation();
      BOOST_TEST((got - p).norm() < 1e-3);
    }
  }
  // The hand's z axis points along (0.7071, -0.7071, 0) and its x axis down.
  const Eigen::Matrix3d R = X[static_cast<std::size_t>(robot->linkIndex("right_hand"))].linear();
  BOOST_TEST((R.col(2) - Eigen::Vector3d(M_SQRT1_2, -M_SQRT1_2, 0)).norm() < 1e-3);
  BOOST_TEST((R.col(0) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-3);
}

BOOST_AUTO_TEST_CASE(missing_and_malformed_urdf_give_clear_errors) {
  BOOST_CHECK_EXCEPTION(sw::RobotModel::fromUrdfFile("/nonexistent/robot.urdf"), skillseq::Error,
                        [](const skillseq::Error& e) {
                          return std::string(e.what()).find("/nonexistent/robot.urdf: cannot open") !=
                                 std::string::npos;
                        });
  BOOST_CHECK_EXCEPTION(sw::RobotModel::fromUrdfString("<robot name='x'><link", "bad.urdf"),
                        skillseq::Error, [](const skillseq::Error& e) {
                          return std::string(e.what()).find("bad.urdf: malformed URDF") != std::string::npos;
                        });
  const std::string two_links =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  BOOST_CHECK_EXCEPTION(sw::RobotModel::fromUrdfString(two_links, "short.urdf"), skillseq::Error,
                        [](const skillseq::Error& e) {
                          return std::string(e.what()).find("short.urdf: the arm chain needs a joint named 'right_s0'") !=
                                 std::string::npos;
                        });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(ode_world, SceneFixture)

BOOST_AUTO_TEST_CASE(arm_holds_home_and_block_rests_on_the_table) {
  sw::World w(robot, config);
  w.reset(3);
  const Vector7d q0 = w.state().q;
  BOOST_TEST((q0 - home(config)).norm() < 1e-9);
  const Eigen::Vector3d block0 = w.state().blocks[0].X_WB.translation();
  w.step(1000);  // 2 s
  const sw::WorldState s = w.state();
  BOOST_TEST(!s.diverged);
  BOOST_TEST(s.solver_messages == 0);
  BOOST_TEST((s.q - q0).cwiseAbs().maxCoeff() < 2e-3);
  BOOST_TEST((s.blocks[0].X_WB.translation() - block0).norm() < 2e-3);
  BOOST_TEST(s.blocks[0].X_WB.translation().z() == config.table.top_z + config.block.size / 2,
             boost::test_tools::tolerance(0.05));
  BOOST_TEST(sw::touching(s, w.partIds().blocks[0], w.partIds().table));
}

BOOST_AUTO_TEST_CASE(arm_tracks_joint_targets_within_velocity_limits) {
  sw::World w(robot, config);
  w.reset(3);
  Vector7d target = w.state().q;
  target[0] += 0.3;
  target[3] -= 0.3;
  w.setArmTarget(target);
  double max_rate = 0.0;
  for (int i = 0; i < 1000; ++i) {
    w.step();
    max_rate = std::max(max_rate, w.state().qd.cwiseAbs().maxCoeff());
  }
  BOOST_TEST((w.state().q - target).cwiseAbs().maxCoeff() < 2e-3);
  BOOST_TEST(max_rate <= 1.5 + 1e-3);  // shoulder/elbow velocity limit
}

BOOST_AUTO_TEST_CASE(fingers_close_together_through_the_mimic_coupling) {
  sw::World w(robot, config);
  w.reset(3);
  const double open = w.state().finger_left;
  BOOST_TEST(open == w.fingerTravel() - config.control.finger_inset, boost::test_tools::tolerance(1e-3));
  w.closeGripper();
  double worst_mismatch = 0.0;
  for (int i = 0; i < 500; ++i) {
    w.step();
    worst_mismatch = std::max(worst_mismatch, std::abs(w.state().finger_left - w.state().finger_right));
  }
  const sw::WorldState s = w.state();
  BOOST_TEST(s.finger_left < 2e-3);
  BOOST_TEST(s.finger_right < 2e-3);
  BOOST_TEST(worst_mismatch < 3e-3);
}

BOOST_AUTO_TEST_CASE(drawer_slider_stops_at_its_limits) {
  sw::World w(robot, config);
  w.reset(5);
  const int drawer = w.partIds().drawers[0].drawer;
  for (int i = 0; i < 1500; ++i) {  // pull hard toward the robot for 3 s
    w.applyForce(drawer, Eigen::Vector3d(-20, 0, 0));
    w.step();
  }
  BOOST_TEST(w.state().drawers[0].opening == config.drawer.travel, boost::test_tools::tolerance(0.01));
  BOOST_TEST(!w.state().diverged);
  for (int i = 0; i < 1500; ++i) {  // and push it back in
    w.applyForce(drawer, Eigen::Vector3d(20, 0, 0));
    w.step();
  }
  BOOST_TEST(std::abs(w.state().drawers[0].opening) < 1e-3);
  // Friction holds a released drawer: a small force does not move it.
  w.step(100);
  const double rest = w.state().drawers[0].opening;
  for (int i = 0; i < 200; ++i) {
    w.applyForce(drawer, Eigen::Vector3d(-0.3, 0, 0));
    w.step();
  }
  BOOST_TEST(std::abs(w.state().drawers[0].opening - rest) < 1e-4);
  BOOST_CHECK_THROW(w.applyForce(w.partIds().table, Eigen::Vector3d::Zero()), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(hybrid_arm_is_kinematic_in_free_space_and_follows_the_servo_law) {
  // physics.arm hybrid: with nothing touched, each step lands the arm exactly
  // where the servo law v = clamp(v_ref + k (q_ref - q), v_max) takes it.
  const sw::SceneConfig c = withArm(config, "hybrid");
  sw::World w(robot, c);
  w.reset(3);
  Vector7d target = w.state().q;
  target[0] += 0.3;
  target[5] -= 0.2;
  w.setArmTarget(target);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Vector7d q = w.jointPositions();
    Vector7d expected;
    for (int j = 0; j < 7; ++j) expected[j] = servoStep(*robot, c, q, target, j);
    w.step();
    worst = std::max(worst, (w.jointPositions() - expected).cwiseAbs().maxCoeff());
  }
  BOOST_TEST(worst < 1e-6);
  BOOST_TEST(w.state().kinematic_steps == 200u);
  BOOST_TEST((w.state().q - target).cwiseAbs().maxCoeff() < 1e-3);
}

BOOST_AUTO_TEST_CASE(hybrid_arm_turns_dynamic_in_contact) {
  // Pressed down onto the table the arm must be driven by its force-limited
  // motors (guarded moves stall), not kinematically through the table.
  const sw::SceneConfig c = withArm(config, "hybrid");
  sw::World w(robot, c);
  w.reset(3);
  const Vector7d down = pressedIntoTable(w.state().q);
  w.setArmTarget(down);
  std::uint64_t kinematic_in_contact = 0, contact_steps = 0;
  for (int i = 0; i < 750; ++i) {
    const std::uint64_t before = w.state().kinematic_steps;
    const bool robot_touching = [&] {
      for (const auto& [a, b] : w.touching())
        if (w.isRobotPart(a) != w.isRobotPart(b)) return true;
      return false;
    }();
    w.step();
    if (robot_touching) {
      ++contact_steps;
      kinematic_in_contact += w.state().kinematic_steps - before;
    }
  }
  BOOST_TEST(contact_steps > 50u);
  BOOST_TEST(kinematic_in_contact == 0u);
  BOOST_TEST(!w.state().diverged);
  // The motors stall on the table: the arm stays short of its target.
  BOOST_TEST((w.state().q - down).cwiseAbs().maxCoeff() > 0.05);
}

BOOST_AUTO_TEST_CASE(in_contact_only_the_wrist_is_dynamic_unless_the_whole_arm_is_asked_for) {
  // physics.contact_dynamic_links 3: pressed onto the table, the links up to
  // the elbow land exactly on the servo law (kinematic) and the wrist's
  // force-limited motors take the load; setWholeArmCompliance (guarded moves)
  // makes every link dynamic, until reset().
  sw::SceneConfig c = withArm(config, "hybrid");
  c.physics.contact_dynamic_links = 3;
  sw::World w(robot, c);
  for (const char* run : {"wrist", "whole arm", "after reset"}) {
    BOOST_TEST_CONTEXT(run) {
      const bool whole = std::string(run) == "whole arm";
      w.reset(3);
      w.setWholeArmCompliance(whole);
      const Vector7d down = pressedIntoTable(w.state().q);
      w.setArmTarget(down);
      int contact_steps = 0;
      std::set<int> kinematic_links;  // on contact steps
      double servo_error = 0.0;       // of the kinematic joints, against the servo law
      for (int i = 0; i < 750; ++i) {
        const Vector7d q = w.jointPositions();
        w.step();
        const sw::WorldState s = w.state();
        if (s.kinematic_links == 7) continue;  // nothing touched
        ++contact_steps;
        kinematic_links.insert(s.kinematic_links);
        for (int j = 0; j < s.kinematic_links; ++j)
          servo_error = std::max(servo_error, std::abs(s.q[j] - servoStep(*robot, c, q, down, j)));
      }
      BOOST_TEST(contact_steps > 50);
      BOOST_TEST((kinematic_links == std::set<int>{whole ? 0 : 4}));
      BOOST_TEST(servo_error < 1e-6);
      BOOST_TEST(!w.state().diverged);
      BOOST_TEST((w.state().q - down).cwiseAbs().maxCoeff() > 0.05);  // the dynamic joints stall
    }
  }
}

BOOST_AUTO_TEST_CASE(broad_phases_and_arm_modes_agree_on_a_resting_scene) {
  // Every physics.broad_phase and physics.arm value builds and holds the
  // scene still; only the cost differs (README, Performance).
  for (const char* broad : {"simple", "hash", "sap"}) {
    for (const char* arm : {"hybrid", "dynamic", "kinematic"}) {
      BOOST_TEST_CONTEXT(broad << " / " << arm) {
        sw::SceneConfig c = config;
        c.physics.broad_phase = broad;
        c.physics.arm = arm;
        sw::World w(robot, c);
        w.reset(3);
        const Eigen::Vector3d block0 = w.state().blocks[0].X_WB.translation();
        w.step(250);
        BOOST_TEST(!w.state().diverged);
        BOOST_TEST((w.state().q - home(c)).cwiseAbs().maxCoeff() < 2e-3);
        BOOST_TEST((w.state().blocks[0].X_WB.translation() - block0).norm() < 2e-3);
        BOOST_TEST(sw::touching(w.state(), w.partIds().blocks[0], w.partIds().table));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(a_sleeping_block_wakes_for_an_applied_force) {
  // Regression: with auto-disable on, a block at rest falls asleep and ignored
  // dBodyAddForce (ODE does not wake a body for a force).
  sw::SceneConfig c = config;
  c.physics.auto_disable = true;
  sw::World w(robot, c);
  w.reset(3);
  w.step(500);  // 2 s at rest: asleep
  const Eigen::Vector3d p0 = w.state().blocks[0].X_WB.translation();
  for (int i = 0; i < 100; ++i) {
    w.applyForce(w.partIds().blocks[0], Eigen::Vector3d(0, 2.0, 0));
    w.step();
  }
  BOOST_TEST(w.state().blocks[0].X_WB.translation().y() - p0.y() > 0.01);
}

BOOST_AUTO_TEST_CASE(seeds_give_different_layouts_within_the_ranges) {
  sw::World w(robot, config);
  const auto& r = config.randomization;
  std::vector<double> xs;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    w.reset(seed);
    const sw::SceneLayout& l = w.layout();
    BOOST_TEST(l.drawers[0].front_x >= r.cabinet_front_x[0]);
    BOOST_TEST(l.drawers[0].front_x <= r.cabinet_front_x[1]);
    BOOST_TEST(l.blocks[0].x >= r.block_x[0]);
    BOOST_TEST(l.blocks[0].x <= r.block_x[1]);
    BOOST_TEST(l.blocks[0].y >= r.block_y[0]);
    BOOST_TEST(l.blocks[0].y <= r.block_y[1]);
    xs.push_back(l.blocks[0].x);
    // The handle sits at the documented place relative to the cabinet front.
    const sw::WorldState s = w.state();
    BOOST_TEST(s.drawers[0].handle.x() == l.drawers[0].front_x - config.handle.offset, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(s.drawers[0].handle.z() == config.table.top_z + config.drawer.centre_z, boost::test_tools::tolerance(1e-6));
  }
  std::sort(xs.begin(), xs.end());
  const long distinct = std::unique(xs.begin(), xs.end()) - xs.begin();
  BOOST_TEST(distinct == 50);
}

BOOST_AUTO_TEST_CASE(scene_shapes_name_every_environment_part) {
  sw::World w(robot, config);
  w.reset(2);
  const auto shapes = w.sceneShapes();
  const sw::PartIds& p = w.partIds();
  auto count = [&](int part) {
    return std::count_if(shapes.begin(), shapes.end(), [&](const sw::SceneShape& s) { return s.part == part; });
  };
  BOOST_TEST(count(p.table) == 1);
  BOOST_TEST(count(p.drawers[0].cabinet) == 5);
  BOOST_TEST(count(p.drawers[0].drawer) == 5);
  BOOST_TEST(count(p.drawers[0].handle) == 3);
  BOOST_TEST(count(p.blocks[0]) == 1);
  BOOST_TEST(w.partIndex("block") == p.blocks[0]);
  BOOST_TEST(w.partIndex("handle") == p.drawers[0].handle);
  BOOST_TEST(w.partIndex("cabinet") == p.drawers[0].cabinet);
  BOOST_CHECK_THROW(w.partIndex("sofa"), skillseq::Error);
}

BOOST_AUTO_TEST_SUITE_END()
