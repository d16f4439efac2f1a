// Tests of planning/kinematics (FK, Jacobian, tool-pose helpers), planning/ik
// (DLS IK with seeded restarts) and planning/cartesian_path (straight tool lines).
#define BOOST_TEST_MODULE kinematics_test
#include <boost/test/unit_test.hpp>

#include "tests/test_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "planning/cartesian_path.h"
#include "planning/ik.h"
#include "planning/kinematics.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/rng.h"
#include "world/robot_model.h"
#include "world/scene_config.h"
#include "world/world.h"

namespace sp = skillseq::planning;
namespace sw = skillseq::world;
using skillseq::Rng;
using sp::Vector7d;

namespace {

constexpr double kTableZ = -0.155;  // workspace.md §0; also the scene default.

struct KinFixture {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  std::shared_ptr<const sw::RobotModel> robot =
      std::make_shared<const sw::RobotModel>(sw::RobotModel::fromUrdfFile(config.robot));
  sp::Kinematics kin{robot};
  sp::IkConfig ik;

  Vector7d home() const {
    Vector7d q;
    for (int j = 0; j < 7; ++j) q[j] = config.control.home[static_cast<std::size_t>(j)];
    return q;
  }
  /// Uniform within the limits shrunk by `margin` [rad].
  Vector7d randomQ(Rng& rng, double margin = 0.0) const {
    Vector7d q;
    for (int j = 0; j < 7; ++j) q[j] = rng.uniform(kin.lower()[j] + margin, kin.upper()[j] - margin);
    return q;
  }
};

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

Eigen::Isometry3d randomTopDownGrasp(Rng& rng) {
  const Eigen::Vector3d p(rng.uniform(0.47, 0.65), rng.uniform(-0.22, -0.02),
                          kTableZ + rng.uniform(0.02, 0.30));
  return sp::topDownToolPose(p, rng.uniform(-std::numbers::pi, std::numbers::pi));
}

}  // namespace

BOOST_FIXTURE_TEST_SUITE(forward_kinematics, KinFixture)

BOOST_AUTO_TEST_CASE(limits_come_from_the_urdf) {
  for (int j = 0; j < 7; ++j) {
    const sw::Link& l = robot->link(robot->arm().joints[static_cast<std::size_t>(j)]);
    BOOST_TEST(kin.lower()[j] == l.lower);
    BOOST_TEST(kin.upper()[j] == l.upper);
    BOOST_TEST(kin.velocityLimits()[j] == l.velocity);
    BOOST_TEST(kin.effortLimits()[j] == l.effort);
  }
  BOOST_TEST(&kin.robot() == robot.get());
}

BOOST_AUTO_TEST_CASE(zero_configuration_matches_the_fact_sheet_table) {
  const auto& rows = skillseq::test::zeroConfigurationOrigins();
  const double r = std::sqrt(0.5);
  const Eigen::Vector3d axes[7] = {{0, 0, 1}, {r, r, 0}, {r, -r, 0}, {r, r, 0},
                                   {r, -r, 0}, {r, r, 0}, {r, -r, 0}};
  std::vector<Eigen::Isometry3d> X;
  kin.linkPoses(Vector7d::Zero(), 0.0, X);
  for (const auto& [link, origin] : rows) {
    BOOST_TEST_CONTEXT(link) {
      const int i = robot->linkIndex(link);
      BOOST_TEST((X[static_cast<std::size_t>(i)].translation() - origin).norm() < 1e-4);
    }
  }
  for (std::size_t j = 0; j < 7; ++j) {
    const Eigen::Vector3d z = X[static_cast<std::size_t>(robot->arm().joints[j])].linear().col(2);
    BOOST_TEST((z - axes[j]).norm() < 1e-4, "joint " << j << " axis " << z.transpose());
  }
  const Eigen::Matrix3d R_hand = X[static_cast<std::size_t>(robot->linkIndex("right_hand"))].linear();
  BOOST_TEST((R_hand.col(2) - Eigen::Vector3d(r, -r, 0)).norm() < 1e-4);
  BOOST_TEST((R_hand.col(0) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-4);
  BOOST_TEST((kin.tcpPose(Vector7d::Zero()).translation() - rows.back().second).norm() < 1e-4);
}

BOOST_AUTO_TEST_CASE(fk_equals_the_reference_model_and_the_tcp_link) {
  Rng rng(11);
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k < 50; ++k) {
    const Vector7d q = randomQ(rng);
    const double finger = rng.uniform(0.0, 0.020833);
    kin.linkPoses(q, finger, X);
    const std::vector<Eigen::Isometry3d> ref = robot->linkPoses(q, finger);
    BOOST_REQUIRE(X.size() == ref.size());
    for (std::size_t i = 0; i < X.size(); ++i) {
      BOOST_TEST((X[i].translation() - ref[i].translation()).norm() < 1e-12);
      BOOST_TEST((X[i].linear() - ref[i].linear()).norm() < 1e-12);
    }
    const Eigen::Isometry3d X_WT = kin.tcpPose(q);
    const Eigen::Isometry3d& X_tcp = X[static_cast<std::size_t>(robot->arm().tcp)];
    BOOST_TEST((X_WT.translation() - X_tcp.translation()).norm() < 1e-12);
    BOOST_TEST((X_WT.linear() - X_tcp.linear()).norm() < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(fk_equals_the_ode_body_poses) {
  sw::World w(config);
  Rng rng(2024);
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k < 24; ++k) {
    const Vector7d q = randomQ(rng);
    w.reset(w.layout(), 1, q);
    const std::vector<Eigen::Isometry3d> ode = w.linkPoses();
    kin.linkPoses(q, w.state().finger_left, X);
    BOOST_REQUIRE(ode.size() == X.size());
    for (std::size_t i = 0; i < X.size(); ++i) {
      BOOST_TEST_CONTEXT("config " << k << " link " << robot->links()[i].name) {
        BOOST_TEST((X[i].translation() - ode[i].translation()).norm() < 1e-6);
        BOOST_TEST(angleBetween(X[i].linear(), ode[i].linear()) < 1e-6);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(jacobian_equals_central_differences) {
  Rng rng(5);
  const double h = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Vector7d q = randomQ(rng);
    const sp::Matrix67d J = kin.jacobian(q);
    const Eigen::Isometry3d X = kin.tcpPose(q);
    sp::Matrix67d J_fd;
    for (int j = 0; j < 7; ++j) {
      Vector7d qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Eigen::Isometry3d Xp = kin.tcpPose(qp), Xm = kin.tcpPose(qm);
      J_fd.block<3, 1>(0, j) = (Xp.translation() - Xm.translation()) / (2 * h);
      // ω from the rotation difference, expressed in the world frame.
      J_fd.block<3, 1>(3, j) = (sp::poseError(X, Xp).tail<3>() - sp::poseError(X, Xm).tail<3>()) / (2 * h);
    }
    BOOST_TEST((J - J_fd).cwiseAbs().maxCoeff() < 1e-6, "config " << k);
  }
}

BOOST_AUTO_TEST_CASE(pose_helpers_follow_the_documented_axes) {
  const double yaw = 0.4;
  const Eigen::Isometry3d X = sp::topDownToolPose(Eigen::Vector3d(0.5, -0.1, 0.0), yaw);
  const Eigen::Matrix3d R = X.linear();
  BOOST_TEST((R.col(2) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  BOOST_TEST((R.col(0) - Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)).norm() < 1e-12);
  BOOST_TEST((R.col(1) + Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0)).norm() < 1e-12);
  BOOST_TEST((X.translation() - Eigen::Vector3d(0.5, -0.1, 0.0)).norm() == 0.0);

  const Eigen::Matrix3d F0 = sp::forwardToolPose(Eigen::Vector3d::Zero(), 0.0).linear();
  BOOST_TEST((F0.col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  BOOST_TEST((F0.col(0) + Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  BOOST_TEST((F0.col(1) - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  const Eigen::Matrix3d F = sp::forwardToolPose(Eigen::Vector3d::Zero(), sp::kHandleRoll).linear();
  BOOST_TEST((F.col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  BOOST_TEST((F.col(1) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);  // Fingers travel vertically.
  BOOST_TEST((F.col(0) - Eigen::Vector3d::UnitY()).norm() < 1e-12);

  // The fingers move along the TCP's local y (URDF finger joint axis in the
  // gripper base frame, whose axes equal the TCP's).
  const sw::Link& left = robot->link(robot->arm().finger_left);
  BOOST_TEST((left.axis - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  std::vector<Eigen::Isometry3d> Xl;
  const Vector7d q = home();
  kin.linkPoses(q, 0.01, Xl);
  const Eigen::Isometry3d& X_WT = Xl[static_cast<std::size_t>(robot->arm().tcp)];
  const Eigen::Isometry3d& X_WB = Xl[static_cast<std::size_t>(robot->linkIndex("right_gripper_base"))];
  BOOST_TEST((X_WT.linear() - X_WB.linear()).norm() < 1e-12);

  const sp::Vector6d e = sp::poseError(X, X);
  BOOST_TEST(e.norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(linkposes_does_not_reallocate_a_sized_vector) {
  std::vector<Eigen::Isometry3d> X;
  kin.linkPoses(home(), 0.0, X);
  const Eigen::Isometry3d* data = X.data();
  kin.linkPoses(Vector7d::Zero(), 0.01, X);
  BOOST_TEST(X.data() == data);
  BOOST_TEST(X.size() == robot->links().size());
}

BOOST_AUTO_TEST_CASE(bad_robot_is_an_error) {
  BOOST_CHECK_THROW(sp::Kinematics(nullptr), skillseq::Error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(inverse_kinematics, KinFixture)

BOOST_AUTO_TEST_CASE(config_defaults_validate_and_read) {
  BOOST_CHECK_NO_THROW(ik.validate());
  BOOST_TEST((ik.preferred - home()).norm() == 0.0);
  sp::IkConfig bad = ik;
  bad.max_step = 0.0;
  BOOST_CHECK_THROW(bad.validate(), skillseq::ConfigError);
  bad = ik;
  bad.nullspace_gain = 2.0;
  BOOST_CHECK_THROW(bad.validate(), skillseq::ConfigError);

  skillseq::ConfigMap map = skillseq::ConfigMap::fromString(
      "restarts: 5\nposition_tolerance: 2.0e-4\npreferred: [0, 0, 0, 1, 0, 1, 0]\n", "ik.yaml");
  const sp::IkConfig read = sp::IkConfig::read(map);
  map.finish();
  BOOST_TEST(read.restarts == 5);
  BOOST_TEST(read.position_tolerance == 2e-4);
  BOOST_TEST(read.max_iterations == 100);
  BOOST_TEST(read.preferred[3] == 1.0);
  skillseq::ConfigMap bad_map = skillseq::ConfigMap::fromString("restarts: -1\n", "ik.yaml");
  BOOST_CHECK_THROW(sp::IkConfig::read(bad_map), skillseq::ConfigError);
  skillseq::ConfigMap short_map = skillseq::ConfigMap::fromString("preferred: [0, 1]\n", "ik.yaml");
  BOOST_CHECK_THROW(sp::IkConfig::read(short_map), skillseq::ConfigError);

  BOOST_TEST(sp::toString(sp::IkStatus::kSolved) == "solved");
  BOOST_TEST(sp::toString(sp::IkStatus::kUnreachable) == "unreachable");
  BOOST_TEST(sp::toString(sp::IkStatus::kLimits) == "limits");
}

BOOST_AUTO_TEST_CASE(round_trip_on_random_reachable_poses) {
  Rng sample(101);
  Rng rng(102);
  int solved = 0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d goal = kin.tcpPose(randomQ(sample, 0.1));
    const sp::IkResult r = sp::solveIk(kin, goal, home(), ik, rng);
    if (!r.solved()) continue;
    ++solved;
    const Eigen::Isometry3d X = kin.tcpPose(r.q);
    BOOST_TEST((X.translation() - goal.translation()).norm() < 1e-3);
    BOOST_TEST(angleBetween(X.linear(), goal.linear()) < 1e-2);
    BOOST_TEST(kin.withinLimits(r.q));
    BOOST_TEST(r.position_error < ik.position_tolerance);
    BOOST_TEST(r.orientation_error < ik.orientation_tolerance);
  }
  BOOST_TEST_MESSAGE("random reachable poses solved: " << solved << "/" << n);
  BOOST_TEST(solved >= 196);  // >= 98 %
}

BOOST_AUTO_TEST_CASE(top_down_grasp_poses_over_the_block_region) {
  Rng sample(201);
  Rng rng(202);
  int solved = 0;
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d goal = randomTopDownGrasp(sample);
    const sp::IkResult r = sp::solveIk(kin, goal, home(), ik, rng);
    if (!r.solved()) continue;
    ++solved;
    const Eigen::Isometry3d X = kin.tcpPose(r.q);
    BOOST_TEST((X.translation() - goal.translation()).norm() < 1e-3);
    BOOST_TEST(angleBetween(X.linear(), goal.linear()) < 1e-2);
  }
  BOOST_TEST_MESSAGE("top-down grasp poses solved: " << solved << "/" << n);
  BOOST_TEST(solved >= 297);  // >= 99 %
}

BOOST_AUTO_TEST_CASE(forward_poses_at_the_handle) {
  Rng sample(301);
  Rng rng(302);
  for (const double roll : {sp::kHandleRoll, -sp::kHandleRoll}) {
    int solved = 0;
    const int n = 100;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d p(sample.uniform(0.45, 0.72), sample.uniform(-0.56, -0.48), -0.0425);
      const Eigen::Isometry3d goal = sp::forwardToolPose(p, roll);
      const sp::IkResult r = sp::solveIk(kin, goal, home(), ik, rng);
      solved += r.solved();
      BOOST_TEST(r.solved(), "handle pose " << p.transpose() << " roll " << roll << ": "
                                            << sp::toString(r.status));
    }
    BOOST_TEST_MESSAGE("handle poses, roll " << roll << ": " << solved << "/" << n);
  }
}

BOOST_AUTO_TEST_CASE(same_seed_gives_bitwise_identical_solutions) {
  // Start far from the goal so that restarts (and hence rng draws) are needed.
  Rng sample(401);
  int with_restarts = 0;
  for (int k = 0; k < 20 && with_restarts < 3; ++k) {
    const Eigen::Isometry3d goal = randomTopDownGrasp(sample);
    const Vector7d seed = kin.lower();
    Rng a(7), b(7), c(8);
    const sp::IkResult ra = sp::solveIk(kin, goal, seed, ik, a);
    const sp::IkResult rb = sp::solveIk(kin, goal, seed, ik, b);
    BOOST_TEST((ra.q.array() == rb.q.array()).all());
    BOOST_TEST(ra.iterations == rb.iterations);
    BOOST_TEST(ra.attempts == rb.attempts);
    BOOST_TEST(ra.position_error == rb.position_error);
    BOOST_TEST(a.state() == b.state());
    if (ra.attempts > 1) {
      ++with_restarts;
      const sp::IkResult rc = sp::solveIk(kin, goal, seed, ik, c);
      BOOST_TEST(((ra.q.array() != rc.q.array()).any() || ra.attempts != rc.attempts));
    }
  }
  BOOST_TEST(with_restarts >= 1);
}

BOOST_AUTO_TEST_CASE(unreachable_pose_is_a_status_not_an_exception) {
  Rng rng(9);
  const Eigen::Isometry3d goal = sp::topDownToolPose(Eigen::Vector3d(2.0, -0.3, 0.0), 0.0);
  sp::IkResult r;
  BOOST_CHECK_NO_THROW(r = sp::solveIk(kin, goal, home(), ik, rng));
  BOOST_TEST(sp::toString(r.status) == "unreachable");
  BOOST_TEST(r.position_error > 0.5);
  BOOST_TEST(r.attempts >= 1);
  BOOST_TEST(kin.withinLimits(r.q));

  // Inside the reach bound, but pointing the tool back at the torso from behind it.
  Eigen::Isometry3d behind = sp::forwardToolPose(Eigen::Vector3d(-0.45, -0.3, 0.2), 0.0);
  sp::IkResult rb;
  BOOST_CHECK_NO_THROW(rb = sp::solveIk(kin, behind, home(), ik, rng));
  BOOST_TEST(!rb.solved());
  BOOST_TEST(rb.attempts == 1 + ik.restarts);
  BOOST_TEST(kin.withinLimits(rb.q));

  // Bad input (not an outcome) is an error.
  Eigen::Isometry3d nan_goal = goal;
  nan_goal.translation().x() = std::nan("");
  BOOST_CHECK_THROW(sp::solveIk(kin, nan_goal, home(), ik, rng), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(accept_filters_solutions_and_restarts_continue) {
  Rng rng(13);
  const Eigen::Isometry3d goal = sp::topDownToolPose(Eigen::Vector3d(0.55, -0.12, kTableZ + 0.05), 0.3);
  const sp::IkResult none = sp::solveIk(kin, goal, home(), ik, rng, [](const Vector7d&) { return false; });
  BOOST_TEST(!none.solved());
  BOOST_TEST(none.rejected >= 1);
  BOOST_TEST(none.attempts == 1 + ik.restarts);

  // Accept only solutions far from the seeded one: a restart must find another.
  const sp::IkResult first = sp::solveIk(kin, goal, home(), ik, rng);
  BOOST_REQUIRE(first.solved());
  const auto far = [&](const Vector7d& q) { return (q - first.q).lpNorm<Eigen::Infinity>() > 0.3; };
  const sp::IkResult other = sp::solveIk(kin, goal, home(), ik, rng, far);
  BOOST_TEST(other.solved());
  BOOST_TEST(far(other.q));
  BOOST_TEST(other.attempts > 1);
}

BOOST_AUTO_TEST_CASE(solution_pinned_at_a_limit_reports_limits) {
  Rng rng(17);
  Vector7d q = home();
  q[3] = kin.lower()[3];  // Elbow e1 exactly at its lower limit.
  const Eigen::Isometry3d goal = kin.tcpPose(q);
  sp::IkConfig one = ik;
  one.restarts = 0;
  const sp::IkResult r = sp::solveIk(kin, goal, q, one, rng);
  BOOST_TEST(sp::toString(r.status) == "limits");
  BOOST_TEST(r.position_error < ik.position_tolerance);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(cartesian_lines, KinFixture)

BOOST_AUTO_TEST_CASE(config_validates_and_reads) {
  sp::CartesianConfig c;
  BOOST_CHECK_NO_THROW(c.validate());
  c.step = -1.0;
  BOOST_CHECK_THROW(c.validate(), skillseq::ConfigError);
  skillseq::ConfigMap map = skillseq::ConfigMap::fromString("step: 0.01\nmax_joint_jump: 0.2\n", "c.yaml");
  const sp::CartesianConfig read = sp::CartesianConfig::read(map);
  BOOST_TEST(read.step == 0.01);
  BOOST_TEST(read.max_joint_jump == 0.2);
  BOOST_TEST(sp::toString(sp::CartesianPath::Status::kJointJump) == "joint_jump");
}

BOOST_AUTO_TEST_CASE(vertical_lift_from_a_grasp_is_continuous) {
  Rng rng(21);
  Rng sample(22);
  const sp::CartesianConfig cc;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d p(sample.uniform(0.47, 0.65), sample.uniform(-0.22, -0.02), kTableZ + 0.02);
    const Eigen::Isometry3d grasp = sp::topDownToolPose(p, sample.uniform(-1.5, 1.5));
    const sp::IkResult g = sp::solveIk(kin, grasp, home(), ik, rng);
    BOOST_REQUIRE(g.solved());
    Eigen::Isometry3d lifted = grasp;
    lifted.translation().z() += 0.15;
    const sp::CartesianPath path = sp::planCartesianLine(kin, g.q, lifted, cc, ik, rng);
    BOOST_TEST_CONTEXT("grasp " << p.transpose()) {
      BOOST_TEST(path.ok(), path.detail);
      BOOST_TEST(path.fraction == 1.0);
      BOOST_TEST(path.detail.empty());
      BOOST_TEST(path.waypoints.size() == 31u);  // q_start + 0.15 / 0.005 points.
      double max_jump = 0.0;
      for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
        max_jump = std::max(max_jump, (path.waypoints[i] - path.waypoints[i - 1]).lpNorm<Eigen::Infinity>());
        const Eigen::Isometry3d X = kin.tcpPose(path.waypoints[i]);
        const Eigen::Vector3d d = X.translation() - grasp.translation();
        BOOST_TEST(Eigen::Vector2d(d.x(), d.y()).norm() < 2e-4);  // On the vertical line.
        BOOST_TEST(angleBetween(X.linear(), grasp.linear()) < 2e-3);
      }
      BOOST_TEST(max_jump < 0.1);
      BOOST_TEST((kin.tcpPose(path.waypoints.back()).translation() - lifted.translation()).norm() < 1e-4);
    }
  }
}

BOOST_AUTO_TEST_CASE(line_through_an_unreachable_point_fails_with_a_status) {
  Rng rng(31);
  const Eigen::Isometry3d start = sp::topDownToolPose(Eigen::Vector3d(0.55, -0.2, kTableZ + 0.05), 0.0);
  const sp::IkResult s = sp::solveIk(kin, start, home(), ik, rng);
  BOOST_REQUIRE(s.solved());
  const Eigen::Isometry3d far = sp::topDownToolPose(Eigen::Vector3d(1.4, -0.2, kTableZ + 0.05), 0.0);
  sp::CartesianPath path;
  BOOST_CHECK_NO_THROW(path = sp::planCartesianLine(kin, s.q, far, {}, ik, rng));
  BOOST_TEST(!path.ok());
  BOOST_TEST((path.status == sp::CartesianPath::Status::kIkFailed ||
              path.status == sp::CartesianPath::Status::kJointJump));
  BOOST_TEST(path.fraction > 0.0);
  BOOST_TEST(path.fraction < 1.0);
  BOOST_TEST(!path.detail.empty());
  BOOST_TEST(path.waypoints.size() >= 2u);
  BOOST_TEST_MESSAGE("unreachable line: " << path.detail);

  // A validity check that forbids the TCP above table + 0.10 stops a lift there.
  const double ceiling = kTableZ + 0.10;
  Eigen::Isometry3d up = start;
  up.translation().z() += 0.15;
  const auto below = [&](const Vector7d& q) { return kin.tcpPose(q).translation().z() < ceiling; };
  const sp::CartesianPath stopped = sp::planCartesianLine(kin, s.q, up, {}, ik, rng, below);
  BOOST_TEST(sp::toString(stopped.status) == "invalid");
  BOOST_TEST(std::abs(stopped.fraction - 0.05 / 0.15) < 0.05);
  for (std::size_t i = 1; i < stopped.waypoints.size(); ++i) BOOST_TEST(below(stopped.waypoints[i]));

  // A jump limit below the per-point motion trips kJointJump.
  sp::CartesianConfig tight;
  tight.max_joint_jump = 1e-4;
  const sp::CartesianPath jumped = sp::planCartesianLine(kin, s.q, up, tight, ik, rng);
  BOOST_TEST(sp::toString(jumped.status) == "joint_jump");
  BOOST_TEST(jumped.waypoints.size() == 1u);
}

BOOST_AUTO_TEST_SUITE_END()

// Timings are reported, never asserted (run with --log_level=message to see them).
BOOST_FIXTURE_TEST_CASE(timing_report, KinFixture) {
  using Clock = std::chrono::steady_clock;
  Rng rng(999);
  Vector7d q = home();
  volatile double sink = 0.0;
  const int n_fk = 20000;
  auto t0 = Clock::now();
  for (int k = 0; k < n_fk; ++k) {
    q[0] = 0.177 + 1e-6 * k;
    sink = sink + kin.tcpPose(q).translation().x();
  }
  const double fk_ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / n_fk;
  std::vector<Eigen::Isometry3d> X;
  t0 = Clock::now();
  for (int k = 0; k < n_fk; ++k) {
    q[0] = 0.177 + 1e-6 * k;
    kin.linkPoses(q, 0.01, X);
    sink = sink + X.back().translation().x();
  }
  const double links_ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / n_fk;
  t0 = Clock::now();
  for (int k = 0; k < n_fk / 10; ++k) {
    q[0] = 0.177 + 1e-6 * k;
    sink = sink + robot->linkPoses(q, 0.01).back().translation().x();
  }
  const double ref_ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / (n_fk / 10);

  Rng sample(1000);
  std::vector<double> times;
  int solved = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Isometry3d goal = randomTopDownGrasp(sample);
    t0 = Clock::now();
    const sp::IkResult r = sp::solveIk(kin, goal, home(), ik, rng);
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    solved += r.solved();
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  BOOST_TEST_MESSAGE("tcpPose " << fk_ns << " ns, linkPoses " << links_ns << " ns (RobotModel::linkPoses "
                                << ref_ns << " ns); top-down IK median " << median(times)
                                << " us, p90 " << sorted[900] << " us, solved " << solved << "/1000");
  const double s = sink;
  BOOST_TEST(std::isfinite(s));
}
