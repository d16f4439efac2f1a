// The task predicates (world/predicates.h): each a pure function of a world
// state, tested alone on hand-made states; their parser; and a scene built
// from an object list (two drawers, three blocks) with its own parts.
#define BOOST_TEST_MODULE predicates_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "world/error.h"
#include "world/predicates.h"
#include "world/scene_config.h"
#include "world/world.h"

namespace sw = skillseq::world;

namespace {

struct SceneFixture {
  sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  std::shared_ptr<const sw::RobotModel> robot =
      std::make_shared<const sw::RobotModel>(sw::RobotModel::fromUrdfFile(config.robot));
};

// A state with the drawer of the default layout at `opening`, the block at `p`.
/// Height of drawer 0's floor in `s` (its centre, less half its height, plus the bottom's thickness).
double drawerFloorZ(const sw::WorldState& s, const sw::SceneConfig& c) {
  return s.drawers[0].X_WDrawer.translation().z() - c.drawer.height / 2 + c.drawer.bottom;
}

sw::WorldState stateWith(const sw::World& w, double opening, const Eigen::Vector3d& p) {
  sw::WorldState s = w.state();
  const Eigen::Vector3d shift(-opening - s.drawers[0].opening, 0, 0);
  s.drawers[0].opening = opening;
  s.drawers[0].X_WDrawer.translation() += shift;
  s.drawers[0].handle += shift;
  s.blocks[0].X_WB = Eigen::Isometry3d::Identity();
  s.blocks[0].X_WB.translation() = p;
  s.blocks[0].velocity.setZero();
  s.touching.clear();
  return s;
}

void touch(sw::WorldState& s, int a, int b) {
  s.touching.push_back({std::min(a, b), std::max(a, b)});
  std::sort(s.touching.begin(), s.touching.end());
}

// Two blocks ("red", "blue"), one drawer and a region "left" in the scene.
sw::SceneConfig twoBlocks(sw::SceneConfig c) {
  c.objects.blocks[0].name = "red";
  sw::BlockObject blue;
  blue.name = "blue";
  blue.x = {0.50, 0.52};
  blue.y = {0.02, 0.04};
  c.objects.blocks.push_back(blue);
  c.objects.regions.push_back(sw::TableRegion{"left", {0.40, 0.60}, {0.0, 0.08}});
  return c;
}

}  // namespace

BOOST_FIXTURE_TEST_SUITE(stage_predicates, SceneFixture)

BOOST_AUTO_TEST_CASE(drawer_open_and_closed_thresholds) {
  sw::World w(robot, config);
  const Eigen::Vector3d on_table(0.55, -0.1, config.table.top_z + 0.02);
  BOOST_TEST(!sw::drawerOpen(stateWith(w, 0.10, on_table), config, 0));
  BOOST_TEST(sw::drawerOpen(stateWith(w, 0.16, on_table), config, 0));
  BOOST_TEST(sw::drawerClosed(stateWith(w, 0.005, on_table), config, 0));
  BOOST_TEST(!sw::drawerClosed(stateWith(w, 0.02, on_table), config, 0));
}

BOOST_AUTO_TEST_CASE(holding_needs_both_fingers_lift_and_the_tool_point) {
  sw::World w(robot, config);
  const sw::PartIds& p = w.partIds();
  sw::WorldState s = stateWith(w, 0.0, Eigen::Vector3d(0.55, -0.1, config.table.top_z + 0.12));
  s.X_WT.translation() = s.blocks[0].X_WB.translation() + Eigen::Vector3d(0, 0, 0.01);
  touch(s, p.blocks[0], p.finger_left);
  touch(s, p.blocks[0], p.finger_right);
  BOOST_TEST(sw::holding(s, config, p, 0));
  sw::WorldState one_finger = s;
  one_finger.touching.pop_back();
  BOOST_TEST(!sw::holding(one_finger, config, p, 0));
  sw::WorldState low = s;
  low.blocks[0].X_WB.translation().z() = config.table.top_z + 0.03;
  BOOST_TEST(!sw::holding(low, config, p, 0));
  sw::WorldState far = s;
  far.X_WT.translation() += Eigen::Vector3d(0.1, 0, 0);
  BOOST_TEST(!sw::holding(far, config, p, 0));
}

BOOST_AUTO_TEST_CASE(holding_from_the_support_needs_a_lift_off_the_drawer_floor) {
  // Regression of the paper's predicate: a block resting on the drawer's floor
  // between two touching fingers is 5.75 cm above the table, so it counted as
  // lifted; stages.lift_from: support measures from the floor.
  sw::World w(robot, config);
  const sw::PartIds& p = w.partIds();
  sw::WorldState s = stateWith(w, 0.2, Eigen::Vector3d::Zero());
  const double floor_z = drawerFloorZ(s, config);
  s.blocks[0].X_WB.translation() = s.drawers[0].X_WDrawer.translation();
  s.blocks[0].X_WB.translation().z() = floor_z + config.block.size / 2 - 0.0005;  // sunk into the contact
  s.X_WT.translation() = s.blocks[0].X_WB.translation();
  touch(s, p.blocks[0], p.finger_left);
  touch(s, p.blocks[0], p.finger_right);
  BOOST_TEST(sw::holding(s, config, p, 0));  // lift_from: table
  sw::SceneConfig support = config;
  support.stages.lift_from = "support";
  BOOST_TEST(sw::supportHeight(s, support, s.blocks[0].X_WB.translation().x(), s.blocks[0].X_WB.translation().y(),
                               floor_z - 0.0005, 0) == floor_z);
  BOOST_TEST(!sw::holding(s, support, p, 0));
  s.blocks[0].X_WB.translation().z() += support.stages.lift_height + 0.001;
  s.X_WT.translation() = s.blocks[0].X_WB.translation();
  BOOST_TEST(sw::holding(s, support, p, 0));
}

BOOST_AUTO_TEST_CASE(block_in_drawer_needs_every_corner_inside_and_rest) {
  sw::World w(robot, config);
  const sw::PartIds& p = w.partIds();
  sw::WorldState open = stateWith(w, 0.2, Eigen::Vector3d::Zero());
  const double floor_z = drawerFloorZ(open, config);
  open.blocks[0].X_WB.translation() = open.drawers[0].X_WDrawer.translation();
  open.blocks[0].X_WB.translation().z() = floor_z + config.block.size / 2;
  BOOST_TEST(sw::blockIn(open, config, p, 0, 0));
  BOOST_TEST(!sw::drawerClosed(open, config, 0));  // still open
  // Closing carries the block along: same relative pose, drawer shut.
  sw::WorldState closed = open;
  const Eigen::Vector3d shift(0.2, 0, 0);
  closed.drawers[0].opening = 0.0;
  closed.drawers[0].X_WDrawer.translation() += shift;
  closed.blocks[0].X_WB.translation() += shift;
  BOOST_TEST(sw::blockIn(closed, config, p, 0, 0));
  BOOST_TEST(sw::drawerClosed(closed, config, 0));
  // On the rim, or held by a finger, is not "in".
  sw::WorldState outside = open;
  outside.blocks[0].X_WB.translation().x() += config.drawer.depth / 2;
  BOOST_TEST(!sw::blockIn(outside, config, p, 0, 0));
  sw::WorldState held = open;
  touch(held, p.blocks[0], p.finger_left);
  BOOST_TEST(!sw::blockIn(held, config, p, 0, 0));

  // Regression: only the centre had to be below the rims (README: every corner).
  // A block tilted 45 deg about x with its centre 2 mm below the rim has its
  // upper edge 2.6 cm above it: not in.
  sw::WorldState tilted = open;
  const double rim_z = open.drawers[0].X_WDrawer.translation().z() + config.drawer.height / 2;
  tilted.blocks[0].X_WB.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tilted.blocks[0].X_WB.translation().z() = rim_z - 0.002;
  BOOST_TEST(!sw::blockIn(tilted, config, p, 0, 0));
  // Upright, top face 1 mm below the rim: in; 1 mm above it: not.
  sw::WorldState high = open;
  high.blocks[0].X_WB.translation().z() = rim_z - config.block.size / 2 - 0.001;
  BOOST_TEST(sw::blockIn(high, config, p, 0, 0));
  high.blocks[0].X_WB.translation().z() = rim_z - config.block.size / 2 + 0.001;
  BOOST_TEST(!sw::blockIn(high, config, p, 0, 0));

  // At rest: in() needs the block slower than stages.rest_speed.
  BOOST_TEST(config.stages.rest_speed == 0.05);
  sw::WorldState moving = open;
  moving.blocks[0].velocity = Eigen::Vector3d(0.0, 0.0, -0.2);  // still falling
  BOOST_TEST(!sw::blockIn(moving, config, p, 0, 0));
  moving.blocks[0].velocity = Eigen::Vector3d(0.03, 0.0, 0.03);  // |v| = 0.042 < 0.05
  BOOST_TEST(sw::blockIn(moving, config, p, 0, 0));
}

BOOST_AUTO_TEST_CASE(off_the_table_is_a_state) {
  sw::World w(robot, config);
  BOOST_TEST(sw::blockOffTable(stateWith(w, 0.0, Eigen::Vector3d(0.55, -0.1, config.table.top_z - 0.2)), config, 0));
  BOOST_TEST(!sw::anyBlockOffTable(stateWith(w, 0.0, Eigen::Vector3d(0.55, -0.1, config.table.top_z + 0.02)), config));
}

BOOST_AUTO_TEST_CASE(on_needs_contact_the_top_face_and_rest) {
  const sw::SceneConfig c = twoBlocks(config);
  sw::World w(robot, c);
  const sw::PartIds& p = w.partIds();
  sw::WorldState s = w.state();
  const double t = c.table.top_z;
  s.blocks[1].X_WB = Eigen::Isometry3d::Identity();
  s.blocks[1].X_WB.translation() = Eigen::Vector3d(0.5, 0.03, t + 0.02);
  s.blocks[0].X_WB = Eigen::Isometry3d::Identity();
  s.blocks[0].X_WB.translation() = Eigen::Vector3d(0.505, 0.03, t + 0.06);
  s.blocks[0].velocity.setZero();
  s.touching.clear();
  BOOST_TEST(!sw::blockOn(s, c, p, 0, 1));  // not touching
  touch(s, p.blocks[0], p.blocks[1]);
  BOOST_TEST(sw::blockOn(s, c, p, 0, 1));
  BOOST_TEST(!sw::blockOn(s, c, p, 1, 0));  // the lower one is not on the upper one
  sw::WorldState aside = s;
  aside.blocks[0].X_WB.translation().x() += 0.025;  // centre past the top face's edge
  BOOST_TEST(!sw::blockOn(aside, c, p, 0, 1));
  sw::WorldState gap = s;
  gap.blocks[0].X_WB.translation().z() += 0.02;
  BOOST_TEST(!sw::blockOn(gap, c, p, 0, 1));
  sw::WorldState held = s;
  touch(held, p.blocks[0], p.finger_right);
  BOOST_TEST(!sw::blockOn(held, c, p, 0, 1));
  // The block below's top is what the upper block rests on.
  BOOST_TEST(sw::supportHeight(s, c, 0.505, 0.03, t + 0.04, 0) == t + 0.04, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(at_needs_the_centre_in_the_region_on_the_table) {
  const sw::SceneConfig c = twoBlocks(config);
  sw::World w(robot, c);
  const sw::PartIds& p = w.partIds();
  sw::WorldState s = w.state();
  s.touching.clear();
  s.blocks[1].X_WB = Eigen::Isometry3d::Identity();
  s.blocks[1].X_WB.translation() = Eigen::Vector3d(0.5, 0.03, c.table.top_z + 0.02);
  s.blocks[1].velocity.setZero();
  BOOST_TEST(sw::blockAt(s, c, p, 1, 0));
  sw::WorldState out = s;
  out.blocks[1].X_WB.translation().y() = 0.09;
  BOOST_TEST(!sw::blockAt(out, c, p, 1, 0));
  sw::WorldState lifted = s;
  lifted.blocks[1].X_WB.translation().z() += 0.05;
  BOOST_TEST(!sw::blockAt(lifted, c, p, 1, 0));
  sw::WorldState sliding = s;
  sliding.blocks[1].velocity = Eigen::Vector3d(0.1, 0, 0);
  BOOST_TEST(!sw::blockAt(sliding, c, p, 1, 0));
}

BOOST_AUTO_TEST_CASE(holds_dispatches_to_each_predicate) {
  const sw::SceneConfig c = twoBlocks(config);
  sw::World w(robot, c);
  const sw::WorldState s = w.state();  // reset: drawer closed, blocks on the table
  const sw::PartIds& p = w.partIds();
  BOOST_TEST(sw::holds(sw::parsePredicate("closed(drawer)", c.objects), s, c, p));
  BOOST_TEST(!sw::holds(sw::parsePredicate("open(drawer)", c.objects), s, c, p));
  BOOST_TEST(!sw::holds(sw::parsePredicate("holding(red)", c.objects), s, c, p));
  BOOST_TEST(!sw::holds(sw::parsePredicate("in(red, drawer)", c.objects), s, c, p));
  BOOST_TEST(!sw::holds(sw::parsePredicate("on(red, blue)", c.objects), s, c, p));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(predicate_parser, SceneFixture)

BOOST_AUTO_TEST_CASE(parses_names_and_round_trips) {
  const sw::SceneConfig c = twoBlocks(config);
  for (const char* text : {"open(drawer)", "closed(drawer)", "holding(blue)", "in(red, drawer)", "on(red, blue)",
                           "at(blue, left)"}) {
    const sw::Predicate p = sw::parsePredicate(text, c.objects);
    BOOST_TEST(sw::toString(p, c.objects) == text);
  }
  const sw::Predicate in = sw::parsePredicate("  in( blue ,drawer ) ", c.objects);
  BOOST_TEST(in.a == 1);
  BOOST_TEST(in.b == 0);
}

BOOST_AUTO_TEST_CASE(each_bad_predicate_gets_its_own_message) {
  const sw::SceneConfig c = twoBlocks(config);
  const auto fails = [&](const char* text, const char* expect) {
    try {
      sw::parsePredicate(text, c.objects);
    } catch (const skillseq::Error& e) {
      BOOST_TEST(std::string(e.what()).find(expect) != std::string::npos, text << ": " << e.what());
      return;
    }
    BOOST_ERROR(text << " was accepted");
  };
  fails("opened(drawer)", "unknown predicate 'opened'");
  fails("open(cupboard)", "unknown object 'cupboard'");
  fails("open(red)", "'red' is a block, expected a drawer");
  fails("in(drawer, red)", "'drawer' is a drawer, expected a block");
  fails("at(red, drawer)", "'drawer' is a drawer, expected a region");
  fails("in(red)", "in takes a block and a drawer");
  fails("on(red, red)", "cannot be on itself");
  fails("open drawer", "expected a predicate");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_FIXTURE_TEST_SUITE(object_lists, SceneFixture)

BOOST_AUTO_TEST_CASE(a_scene_of_two_drawers_and_three_blocks_has_their_parts_and_states) {
  sw::SceneConfig c = config;
  c.table.y = {-0.85, 0.15};
  c.objects.drawers = {sw::DrawerObject{"right", {0.76, 0.78}, {-0.66, -0.64}},
                       sw::DrawerObject{"left", {0.76, 0.78}, {-0.34, -0.32}, true}};
  c.objects.blocks.clear();
  for (const char* name : {"a", "b", "c"}) {
    sw::BlockObject b;
    b.name = name;
    b.x = {0.45 + 0.06 * static_cast<double>(c.objects.blocks.size()), 0.45 + 0.06 * static_cast<double>(c.objects.blocks.size())};
    b.y = {0.05, 0.05};
    c.objects.blocks.push_back(b);
  }
  sw::World w(robot, c);
  const sw::PartIds& p = w.partIds();
  BOOST_TEST(p.drawers.size() == 2u);
  BOOST_TEST(p.blocks.size() == 3u);
  BOOST_TEST(w.partIndex("left_handle") == p.drawers[1].handle);
  BOOST_TEST(w.partIndex("c") == p.blocks[2]);
  const sw::WorldState s = w.state();
  BOOST_TEST(s.drawers.size() == 2u);
  BOOST_TEST(s.blocks.size() == 3u);
  BOOST_TEST(s.drawers[0].opening == 0.0);
  BOOST_TEST(s.drawers[1].opening == c.drawer.travel, boost::test_tools::tolerance(1e-9));  // starts open
  BOOST_TEST(s.blocks[2].X_WB.translation().x() == 0.57, boost::test_tools::tolerance(1e-9));
  // The scene settles: nothing falls, every block rests on the table, the hash repeats.
  w.step(300);
  const sw::WorldState after = w.state();
  BOOST_TEST(!after.diverged);
  for (int b = 0; b < 3; ++b)
    BOOST_TEST(std::abs(after.blocks[static_cast<std::size_t>(b)].X_WB.translation().z() - (c.table.top_z + 0.02)) < 2e-3);
  sw::World again(robot, c);
  again.step(300);
  BOOST_TEST(again.stateHash() == w.stateHash());
  // A layout with the wrong counts is refused.
  sw::SceneLayout bad = w.layout();
  bad.blocks.pop_back();
  BOOST_CHECK_THROW(w.reset(bad, 1, s.q), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(blocks_start_in_a_drawer_and_on_each_other) {
  sw::SceneConfig c = twoBlocks(config);
  c.objects.blocks[0].support = sw::BlockSupport::kDrawer;  // red in the drawer, at its centre
  c.objects.blocks[0].on = 0;
  c.objects.blocks[0].x = {0.0, 0.0};
  c.objects.blocks[0].y = {0.0, 0.0};
  sw::BlockObject green;
  green.name = "green";
  green.support = sw::BlockSupport::kBlock;  // green on blue
  green.on = 1;
  green.x = {0.0, 0.0};
  green.y = {0.0, 0.0};
  green.yaw = {0.0, 0.0};
  c.objects.blocks.push_back(green);
  sw::World w(robot, c);
  const sw::WorldState s = w.state();
  const Eigen::Vector3d d = s.drawers[0].X_WDrawer.translation();
  const double floor_z = drawerFloorZ(s, c);
  BOOST_TEST(s.blocks[0].X_WB.translation().x() == d.x(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.blocks[0].X_WB.translation().z() == floor_z + 0.02, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.blocks[2].X_WB.translation().x() == s.blocks[1].X_WB.translation().x(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.blocks[2].X_WB.translation().z() == s.blocks[1].X_WB.translation().z() + 0.04,
             boost::test_tools::tolerance(1e-12));
  w.step(400);
  const sw::WorldState after = w.state();
  const sw::PartIds& p = w.partIds();
  BOOST_TEST(sw::blockIn(after, c, p, 0, 0));
  BOOST_TEST(sw::blockOn(after, c, p, 2, 1));
  BOOST_TEST(sw::blockAt(after, c, p, 1, 0));
}

BOOST_AUTO_TEST_SUITE_END()
