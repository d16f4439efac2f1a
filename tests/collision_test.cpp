// Tests of the FCL collision model: robot, scene sync, self-collision, attached
// objects, allowed contacts, agreement with ODE's contacts, determinism.
// Run with --log_level=message to see the agreement counts and timings.
#define BOOST_TEST_MODULE collision_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "planning/collision_model.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/rng.h"
#include "world/scene_config.h"
#include "world/world.h"

namespace sw = skillseq::world;
namespace sp = skillseq::planning;
using sp::Vector7d;

namespace {

Vector7d home(const sw::SceneConfig& c) {
  Vector7d q;
  for (int j = 0; j < 7; ++j) q[j] = c.control.home[static_cast<std::size_t>(j)];
  return q;
}

bool hasPair(const sp::CollisionReport& r, const std::string& a, const std::string& b) {
  return std::any_of(r.pairs.begin(), r.pairs.end(), [&](const sp::CollisionPair& p) {
    return (p.a == a && p.b == b) || (p.a == b && p.b == a);
  });
}

std::string describe(const sp::CollisionReport& r) {
  std::string s;
  for (const auto& p : r.pairs) s += " [" + p.a + " - " + p.b + "]";
  return s.empty() ? " (none)" : s;
}

Vector7d uniformQ(const sw::RobotModel& robot, skillseq::Rng& rng) {
  Vector7d q;
  for (int j = 0; j < 7; ++j) {
    const sw::Link& l = robot.link(robot.arm().joints[static_cast<std::size_t>(j)]);
    q[j] = rng.uniform(l.lower, l.upper);
  }
  return q;
}

// Damped least-squares IK on the TCP pose with a finite-difference Jacobian of
// RobotModel::linkPoses (a test helper, independent of planning/ik).
std::optional<Vector7d> solveTcp(const sw::RobotModel& robot, const Eigen::Isometry3d& goal,
                                 Vector7d q) {
  const auto tcp = static_cast<std::size_t>(robot.arm().tcp);
  auto error = [&](const Vector7d& x) {
    const Eigen::Isometry3d X = robot.linkPoses(x, 0.0)[tcp];
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = goal.translation() - X.translation();
    const Eigen::AngleAxisd aa(goal.linear() * X.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    return e;
  };
  for (int it = 0; it < 300; ++it) {
    const Eigen::Matrix<double, 6, 1> e = error(q);
    if (e.norm() < 1e-9) return q;
    Eigen::Matrix<double, 6, 7> J;
    for (int j = 0; j < 7; ++j) {
      Vector7d dq = q;
      dq[j] += 1e-7;
      J.col(j) = (e - error(dq)) / 1e-7;
    }
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    Vector7d step = J.transpose() * A.ldlt().solve(e);
    const double m = step.cwiseAbs().maxCoeff();
    if (m > 0.2) step *= 0.2 / m;
    q += step;
    for (int j = 0; j < 7; ++j) {
      const sw::Link& l = robot.link(robot.arm().joints[static_cast<std::size_t>(j)]);
      q[j] = std::clamp(q[j], l.lower, l.upper);
    }
  }
  return error(q).norm() < 1e-6 ? std::optional<Vector7d>(q) : std::nullopt;
}

struct SceneFixture {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  sw::World world{config};
  std::shared_ptr<const sw::RobotModel> robot = world.robotPtr();
  double open = world.fingerTravel() - config.control.finger_inset;  ///< Reset opening [m].

  SceneFixture() { world.reset(0); }

  Eigen::Isometry3d tcpAt(const Vector7d& q) const {
    return robot->linkPoses(q, 0.0)[static_cast<std::size_t>(robot->arm().tcp)];
  }
  // TCP straight below its home pose (same orientation), at height z.
  Vector7d homeLoweredTo(double z) const {
    Eigen::Isometry3d goal = tcpAt(home(config));
    goal.translation().z() = z;
    const auto q = solveTcp(*robot, goal, home(config));
    BOOST_REQUIRE(q.has_value());
    return *q;
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(config)

BOOST_AUTO_TEST_CASE(defaults_validate_and_file_keys_are_read) {
  sp::CollisionConfig c;
  BOOST_CHECK_NO_THROW(c.validate());
  BOOST_TEST(c.padding == 0.0);
  BOOST_TEST(c.allowed_self_pairs == sp::defaultAllowedSelfPairs());

  auto map = skillseq::ConfigMap::fromString(
      "padding: 0.01\nallowed_self_pairs: \"torso right_lower_shoulder;  right_hand  right_wrist ;\"\n",
      "test.yaml");
  const sp::CollisionConfig r = sp::CollisionConfig::read(map);
  BOOST_CHECK_NO_THROW(map.finish());
  BOOST_TEST(r.padding == 0.01);
  BOOST_REQUIRE(r.allowed_self_pairs.size() == 2u);
  BOOST_TEST(r.allowed_self_pairs[1].first == "right_hand");
  BOOST_TEST(r.allowed_self_pairs[1].second == "right_wrist");
}

BOOST_AUTO_TEST_CASE(bad_values_throw_naming_the_field) {
  sp::CollisionConfig c;
  c.padding = -0.01;
  BOOST_CHECK_EXCEPTION(c.validate(), skillseq::ConfigError, [](const skillseq::ConfigError& e) {
    return std::string(e.what()).find("collision.padding") != std::string::npos;
  });
  c = {};
  c.allowed_self_pairs = {{"torso", "torso"}};
  BOOST_CHECK_THROW(c.validate(), skillseq::ConfigError);

  auto bad_pad = skillseq::ConfigMap::fromString("padding: 0.2\n", "test.yaml");
  BOOST_CHECK_THROW(sp::CollisionConfig::read(bad_pad), skillseq::ConfigError);
  auto bad_pairs = skillseq::ConfigMap::fromString("allowed_self_pairs: \"torso\"\n", "test.yaml");
  BOOST_CHECK_THROW(sp::CollisionConfig::read(bad_pairs), skillseq::ConfigError);

  const sw::SceneConfig scene = sw::SceneConfig::load(sw::defaultScenePath());
  auto robot = std::make_shared<const sw::RobotModel>(sw::RobotModel::fromUrdfFile(scene.robot));
  sp::CollisionConfig unknown;
  unknown.allowed_self_pairs = {{"torso", "right_elbow"}};
  BOOST_CHECK_EXCEPTION(sp::CollisionModel(robot, unknown), skillseq::ConfigError,
                        [](const skillseq::ConfigError& e) {
                          return std::string(e.what()).find("'right_elbow'") != std::string::npos;
                        });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(collision_model, SceneFixture)

BOOST_AUTO_TEST_CASE(checked_self_pairs_exclude_adjacent_and_allowed_links) {
  const sp::CollisionModel model(robot);
  const auto pairs = model.checkedSelfPairs();
  auto checked = [&](const std::string& a, const std::string& b) {
    return std::find(pairs.begin(), pairs.end(), std::pair(std::min(a, b), std::max(a, b))) != pairs.end();
  };
  BOOST_TEST(!checked("right_upper_shoulder", "torso"));    // adjacent
  BOOST_TEST(!checked("right_lower_shoulder", "torso"));    // allowed: guessed torso box
  BOOST_TEST(!checked("right_hand", "right_wrist"));        // one rigid body
  BOOST_TEST(!checked("r_gripper_l_finger", "right_wrist"));  // adjacent bodies
  BOOST_TEST(!checked("pedestal", "torso"));                // both static
  BOOST_TEST(checked("right_upper_elbow", "torso"));
  BOOST_TEST(checked("right_hand", "pedestal"));
  BOOST_TEST(!checked("right_lower_shoulder", "right_upper_forearm"));  // allowed: elbow fold
  BOOST_TEST(checked("right_lower_shoulder", "right_lower_forearm"));
  BOOST_TEST(checked("r_gripper_l_finger", "r_gripper_r_finger"));
  BOOST_TEST(checked("right_hand", "right_upper_shoulder"));
}

BOOST_AUTO_TEST_CASE(home_is_collision_free_for_several_seeds) {
  sp::CollisionModel model(robot);
  for (std::uint64_t seed : {0u, 1u, 2u, 3u, 4u, 17u}) {
    world.reset(seed);
    model.syncScene(world);
    const sp::CollisionReport r = model.check(home(config), open);
    BOOST_TEST_CONTEXT("seed " << seed << ":" << describe(r)) {
      BOOST_TEST(!r.in_collision);
      BOOST_TEST(model.isValid(home(config), open));
      BOOST_TEST(model.isValid(home(config), 0.0));
      // workspace.md: home is 0.285 m above the table; the fingertips are the lowest point.
      BOOST_TEST(model.clearance(home(config), open, world.partIds().table) > 0.25);
      BOOST_TEST(model.clearance(home(config), open) > 0.05);
    }
  }
}

// The w0 cylinder meets the upper-arm tube for e1 > 1.97 rad, so the default
// allows that pair (the elbow's joint limit stops the real fold). With the pair
// checked, a configuration folding the forearm onto the upper arm (e1 at 2.6 rad)
// is invalid even without a scene; straightening the elbow makes it valid.
BOOST_AUTO_TEST_CASE(folding_the_forearm_into_the_upper_arm_is_a_self_collision) {
  sp::CollisionConfig strict;
  std::erase(strict.allowed_self_pairs, std::make_pair(std::string("right_upper_forearm"),
                                                       std::string("right_lower_shoulder")));
  BOOST_TEST(strict.allowed_self_pairs.size() + 1 == sp::defaultAllowedSelfPairs().size());
  const sp::CollisionModel model(robot, strict);
  Vector7d folded = home(config);
  folded[3] = 2.3;
  BOOST_TEST(sp::CollisionModel(robot).isValid(folded, open));  // default: allowed
  Vector7d q = home(config);
  BOOST_TEST(model.isValid(q, open));
  q[3] = 2.6;
  q[5] = 0.0;
  const sp::CollisionReport r = model.check(q, open);
  BOOST_TEST_INFO("pairs:" << describe(r));
  BOOST_TEST(!model.isValid(q, open));
  BOOST_TEST(hasPair(r, "right_upper_forearm", "right_lower_shoulder"));
  for (const auto& p : r.pairs) BOOST_TEST(p.part == -1);  // no scene synced
  q[3] = 1.5;
  BOOST_TEST(model.isValid(q, open));
  // Swinging the elbow into the torso: the torso is an obstacle from the upper elbow out.
  Vector7d t = home(config);
  t[0] = 1.6;
  const sp::CollisionReport rt = model.check(t, open);
  BOOST_TEST_INFO("pairs:" << describe(rt));
  BOOST_TEST(rt.in_collision);
  for (const auto& p : rt.pairs)
    BOOST_TEST((p.a != "right_lower_shoulder" && p.a != "right_upper_shoulder"));
}

BOOST_AUTO_TEST_CASE(padding_inflates_the_robot_against_the_scene_only) {
  // TCP 4 cm above the table: the fingertips (3.5 mm past the TCP) clear it by ~3.65 cm.
  const Vector7d q = homeLoweredTo(config.table.top_z + 0.04);
  sp::CollisionModel bare(robot);
  bare.syncScene(world);
  const double c0 = bare.clearance(q, open, world.partIds().table);
  BOOST_TEST(c0 == 0.0365, boost::test_tools::tolerance(0.02));
  BOOST_TEST(bare.isValid(q, open));

  sp::CollisionConfig padded_config;
  padded_config.padding = 0.045;
  sp::CollisionModel padded(robot, padded_config);
  padded.syncScene(world);
  const double c1 = padded.clearance(q, open, world.partIds().table);
  BOOST_TEST(std::abs(c1 - (c0 - 0.045)) < 5e-4);  // EPA depth is accurate to ~0.1 mm
  const sp::CollisionReport r = padded.check(q, open);
  BOOST_TEST_INFO("pairs:" << describe(r));
  BOOST_TEST(!padded.isValid(q, open));
  BOOST_TEST(hasPair(r, "r_gripper_l_finger", "table"));
  // Home stays valid: self-collision uses the unpadded shapes.
  BOOST_TEST(padded.isValid(home(config), open));
}

BOOST_AUTO_TEST_CASE(attached_block_moves_with_the_tool) {
  sp::CollisionModel model(robot);
  model.syncScene(world);
  const int block = world.partIds().blocks[0];
  const double grip = (config.block.size - 0.016) / 2;  // fingers on the block faces
  // Block centred on the TCP, its faces square to the fingers.
  model.attachObject(block, Eigen::Isometry3d::Identity());
  BOOST_TEST(model.hasAttachedObject());
  BOOST_TEST(model.isValid(home(config), grip));  // carried 0.38 m above the table
  const Vector7d carry = homeLoweredTo(config.table.top_z + 0.10);
  BOOST_TEST(model.isValid(carry, grip));
  // TCP 1 cm above the table: the block's bottom is 1 cm into it, the
  // fingertips (3.5 mm past the TCP) still 6.5 mm above it.
  const Vector7d lower = homeLoweredTo(config.table.top_z + 0.01);
  const sp::CollisionReport r = model.check(lower, grip);
  BOOST_TEST_INFO("pairs:" << describe(r));
  BOOST_TEST(!model.isValid(lower, grip));
  BOOST_TEST(hasPair(r, std::string(sp::kAttachedName), "table"));
  BOOST_TEST(!hasPair(r, "r_gripper_l_finger", "table"));
  // The allowed contact for the attached object (e.g. placing it) lifts that.
  model.setAllowedContacts({{{std::string(sp::kAttachedName)}, world.partIds().table}});
  BOOST_TEST(model.isValid(lower, grip));
  model.clearAllowedContacts();
  BOOST_TEST(!model.isValid(lower, grip));
  model.detachObject();
  BOOST_TEST(!model.hasAttachedObject());
  BOOST_TEST(model.isValid(lower, grip));
}

BOOST_AUTO_TEST_CASE(block_on_the_table_collides_with_the_fingers_until_allowed_or_attached) {
  sp::CollisionModel model(robot);
  model.syncScene(world);
  const sw::WorldState s = world.state();
  // Tool over the block centre, top-down, closed onto the block: the fingers cut into it.
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x_block = s.blocks[0].X_WB.linear().col(0);
  const Eigen::Vector3d down(0, 0, -1);
  goal.linear().col(2) = down;
  goal.linear().col(1) = x_block;  // fingers travel along the block's x
  goal.linear().col(0) = x_block.cross(down);
  goal.translation() = s.blocks[0].X_WB.translation();
  const auto q = solveTcp(*robot, goal, home(config));
  BOOST_REQUIRE(q.has_value());
  const sp::CollisionReport closed = model.check(*q, 0.0);
  BOOST_TEST_INFO("closed:" << describe(closed));
  BOOST_TEST(hasPair(closed, "r_gripper_l_finger", "block"));
  BOOST_TEST(!hasPair(closed, "r_gripper_l_finger", "table"));
  BOOST_TEST(model.isValid(*q, open));  // open fingers straddle the block
  model.setAllowedContacts({{sp::fingerLinks(*robot), world.partIds().blocks[0]}});
  BOOST_TEST(model.isValid(*q, 0.0));
  model.clearAllowedContacts();
  model.attachObject(world.partIds().blocks[0], goal.inverse() * s.blocks[0].X_WB);
  BOOST_TEST(model.isValid(*q, 0.0));  // held: finger contacts with it are not collisions
}

BOOST_AUTO_TEST_CASE(fingers_on_the_handle_are_invalid_until_allowed) {
  sp::CollisionModel model(robot);
  model.syncScene(world);
  const sw::WorldState s = world.state();
  // Handle grasp (workspace.md §0): tool z = +x, fingers closing vertically.
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.linear().col(0) = Eigen::Vector3d(0, 1, 0);
  goal.linear().col(1) = Eigen::Vector3d(0, 0, 1);
  goal.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  goal.translation() = s.drawers[0].handle;
  std::optional<Vector7d> q;
  for (const Eigen::Vector3d& via : {Eigen::Vector3d(-0.1, 0, 0.15), Eigen::Vector3d(-0.1, 0, 0)}) {
    Eigen::Isometry3d pre = goal;
    pre.translation() += via;
    q = solveTcp(*robot, pre, q.value_or(home(config)));
    BOOST_REQUIRE(q.has_value());
  }
  q = solveTcp(*robot, goal, *q);
  BOOST_REQUIRE(q.has_value());
  const sp::CollisionReport closed = model.check(*q, 0.0);  // 16 mm gap on a 22.5 mm bar
  BOOST_TEST_INFO("closed:" << describe(closed));
  BOOST_TEST(!model.isValid(*q, 0.0));
  BOOST_TEST(hasPair(closed, "r_gripper_l_finger", "handle"));
  BOOST_TEST(hasPair(closed, "r_gripper_r_finger", "handle"));
  for (const auto& p : closed.pairs) BOOST_TEST(p.b == "handle");
  const sp::CollisionReport opened = model.check(*q, open);
  BOOST_TEST_INFO("open:" << describe(opened));
  BOOST_TEST(!opened.in_collision);  // the open fingers straddle the bar
  model.setAllowedContacts({{sp::fingerLinks(*robot), world.partIds().drawers[0].handle}});
  BOOST_TEST(model.isValid(*q, 0.0));
  model.setAllowedContacts({{{"r_gripper_l_finger"}, world.partIds().drawers[0].handle}});
  BOOST_TEST(!model.isValid(*q, 0.0));  // the right finger still collides
  model.clearAllowedContacts();
  BOOST_TEST(!model.isValid(*q, 0.0));
  BOOST_CHECK_THROW(model.setAllowedContacts({{{"no_such_link"}, world.partIds().drawers[0].handle}}),
                    skillseq::Error);
  BOOST_CHECK_THROW(model.setAllowedContacts({{sp::fingerLinks(*robot), 999}}), skillseq::Error);
}

// FCL against ODE's contacts at the same posture: ODE contacts deeper than
// 1 mm must be FCL collisions, and FCL clearances above 5 mm must have no ODE
// contact. Samples are biased toward the table and the cabinet.
BOOST_AUTO_TEST_CASE(fcl_agrees_with_ode_contacts_on_table_and_cabinet) {
  sp::CollisionModel model(robot);
  skillseq::Rng rng(20240611);
  const sw::PartIds ids = world.partIds();
  struct Count {
    int samples{0}, ode_deep{0}, ode_deep_fcl_hit{0}, fcl_clear{0}, fcl_clear_ode_none{0};
    int ode_any{0}, fcl_hit{0};
  };
  Count table, cabinet;
  int samples = 0, candidates = 0;
  while (samples < 600) {
    const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(samples);
    if (candidates % 40 == 0) {
      world.reset(sw::layoutForSeed(config, seed), seed, home(config));
      model.syncScene(world);
    }
    ++candidates;
    const Vector7d q = uniformQ(*robot, rng);
    const double ct = model.clearance(q, open, ids.table);
    const double cc = model.clearance(q, open, ids.drawers[0].cabinet);
    // Keep the samples near the cabinet, half of those near the table, and a few far ones.
    const double keep = std::abs(cc) < 0.04 ? 1.0 : std::abs(ct) < 0.04 ? 0.5 : 0.05;
    if (!rng.bernoulli(keep)) continue;
    const sw::SceneLayout layout = world.layout();
    world.reset(layout, seed, q);
    model.syncScene(world);
    const double f = world.state().finger_left;
    const sp::CollisionReport r = model.check(q, f);
    world.step(1);
    double ode_table = -1.0, ode_cabinet = -1.0;  // deepest robot contact, -1 = none
    for (const sw::ContactRecord& c : world.contactLog()) {
      if (!world.isRobotPart(c.a) || world.isRobotPart(c.b)) continue;
      if (c.b == ids.table) ode_table = std::max(ode_table, c.max_depth);
      if (c.b == ids.drawers[0].cabinet) ode_cabinet = std::max(ode_cabinet, c.max_depth);
    }
    auto tally = [&](Count& n, int part, double ode_depth, double clearance) {
      const bool fcl_hit = std::any_of(r.pairs.begin(), r.pairs.end(),
                                       [&](const sp::CollisionPair& p) { return p.part == part; });
      ++n.samples;
      n.ode_any += ode_depth >= 0.0;
      n.fcl_hit += fcl_hit;
      if (ode_depth > 0.001) {
        ++n.ode_deep;
        n.ode_deep_fcl_hit += fcl_hit;
        BOOST_TEST(fcl_hit, "part " << part << " ODE depth " << ode_depth << " q " << q.transpose());
      }
      if (clearance > 0.005) {
        ++n.fcl_clear;
        n.fcl_clear_ode_none += ode_depth < 0.0;
        BOOST_TEST(ode_depth < 0.0, "part " << part << " FCL clearance " << clearance << " q "
                                            << q.transpose());
      }
    };
    tally(table, ids.table, ode_table, model.clearance(q, f, ids.table));
    tally(cabinet, ids.drawers[0].cabinet, ode_cabinet, model.clearance(q, f, ids.drawers[0].cabinet));
    ++samples;
  }
  for (const auto& [name, n] : {std::pair{"table", table}, std::pair{"cabinet", cabinet}}) {
    BOOST_TEST_MESSAGE("FCL/ODE " << name << ": " << n.samples << " samples, ODE contact " << n.ode_any
                                  << ", FCL collision " << n.fcl_hit << "; ODE depth > 1 mm: "
                                  << n.ode_deep_fcl_hit << "/" << n.ode_deep
                                  << " FCL collide; FCL clearance > 5 mm: " << n.fcl_clear_ode_none
                                  << "/" << n.fcl_clear << " no ODE contact");
    // Both cases must occur for the comparison to mean something.
    BOOST_TEST(n.ode_deep >= 10);
    BOOST_TEST(n.fcl_clear >= 10);
  }
  BOOST_TEST_MESSAGE("candidates drawn: " << candidates);
}

BOOST_AUTO_TEST_CASE(same_inputs_give_same_answers_and_checks_are_counted) {
  auto run = [&](std::uint64_t seed) {
    sp::CollisionModel model(robot);
    world.reset(3);
    model.syncScene(world);
    skillseq::Rng rng(seed);
    std::vector<int> out;
    for (int i = 0; i < 300; ++i) {
      const Vector7d q = uniformQ(*robot, rng);
      const double f = rng.uniform(0.0, world.fingerTravel());
      out.push_back(model.isValid(q, f));
      if (i % 10 == 0) out.push_back(static_cast<int>(model.check(q, f).pairs.size()));
    }
    BOOST_TEST(model.checks() == 330u);
    model.clearance(home(config), open);
    BOOST_TEST(model.checks() == 330u);  // clearance is not a check
    model.resetChecks();
    BOOST_TEST(model.checks() == 0u);
    return out;
  };
  const std::vector<int> a = run(5), b = run(5), c = run(6);
  BOOST_TEST(a == b, boost::test_tools::per_element());
  BOOST_TEST((a != c));
  const long valid = std::count(a.begin(), a.end(), 1);
  BOOST_TEST_MESSAGE("uniform samples valid: " << valid);
}

// Reports the cost of isValid on valid configurations (never asserted).
BOOST_AUTO_TEST_CASE(isvalid_timing_is_reported) {
  sp::CollisionModel model(robot);
  model.syncScene(world);
  skillseq::Rng rng(99);
  std::vector<Vector7d> valid;
  while (valid.size() < 2000) {
    Vector7d q = home(config);
    for (int j = 0; j < 7; ++j) q[j] += rng.uniform(-0.6, 0.6);
    if (model.isValid(q, open)) valid.push_back(q);
  }
  std::vector<double> ns;
  for (int rep = 0; rep < 3; ++rep) {
    for (const Vector7d& q : valid) {
      const auto t0 = std::chrono::steady_clock::now();
      const bool ok = model.isValid(q, open);
      const auto t1 = std::chrono::steady_clock::now();
      BOOST_TEST_REQUIRE(ok);
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    }
  }
  std::sort(ns.begin(), ns.end());
  BOOST_TEST_MESSAGE("isValid on " << ns.size() << " valid configurations: median "
                                   << ns[ns.size() / 2] / 1000 << " us, p90 "
                                   << ns[ns.size() * 9 / 10] / 1000 << " us");
}

BOOST_AUTO_TEST_SUITE_END()
