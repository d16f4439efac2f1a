#include "world/scene_config.h"

#include <cstdlib>
#include <filesystem>

#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::world {
namespace {

void readRange(ConfigMap& map, std::string_view key, std::array<double, 2>& range) {
  map.read(key, range);
  if (!(range[0] <= range[1])) map.fail(key, "expected [low, high] with low <= high");
}

void readPositive(ConfigMap& map, std::string_view key, double& value, double hi = 10.0) {
  map.read(key, value, 1e-9, hi);
}

}  // namespace

SceneConfig SceneConfig::read(ConfigMap& top) {
  SceneConfig c;
  top.read("robot", c.robot);
  if (c.robot.empty()) top.fail("robot", "expected the path of the robot URDF");

  ConfigMap table = top.section("table");
  table.read("top_z", c.table.top_z, -0.5, 0.2);
  readPositive(table, "thickness", c.table.thickness, 0.5);
  readRange(table, "x", c.table.x);
  readRange(table, "y", c.table.y);

  ConfigMap cabinet = top.section("cabinet");
  readPositive(cabinet, "width", c.cabinet.width, 1.0);
  readPositive(cabinet, "depth", c.cabinet.depth, 1.0);
  readPositive(cabinet, "height", c.cabinet.height, 1.0);
  readPositive(cabinet, "side_wall", c.cabinet.side_wall, 0.1);
  readPositive(cabinet, "top", c.cabinet.top, 0.1);
  readPositive(cabinet, "bottom", c.cabinet.bottom, 0.2);

  ConfigMap drawer = top.section("drawer");
  readPositive(drawer, "width", c.drawer.width, 1.0);
  readPositive(drawer, "depth", c.drawer.depth, 1.0);
  readPositive(drawer, "height", c.drawer.height, 1.0);
  readPositive(drawer, "wall", c.drawer.wall, 0.1);
  readPositive(drawer, "bottom", c.drawer.bottom, 0.1);
  readPositive(drawer, "centre_z", c.drawer.centre_z, 1.0);
  drawer.read("back_gap", c.drawer.back_gap, 0.0, 0.2);
  readPositive(drawer, "travel", c.drawer.travel, 1.0);
  readPositive(drawer, "mass", c.drawer.mass, 20.0);
  drawer.read("damping", c.drawer.damping, 0.0, 1000.0);
  drawer.read("friction", c.drawer.friction, 0.0, 100.0);

  ConfigMap handle = top.section("handle");
  readPositive(handle, "radius", c.handle.radius, 0.05);
  readPositive(handle, "length", c.handle.length, 0.5);
  readPositive(handle, "offset", c.handle.offset, 0.3);
  readPositive(handle, "mass", c.handle.mass, 5.0);

  ConfigMap block = top.section("block");
  readPositive(block, "size", c.block.size, 0.2);
  readPositive(block, "mass", c.block.mass, 5.0);

  ConfigMap contact = top.section("contact");
  readPositive(contact, "stiffness", c.contact.stiffness, 1e9);
  contact.read("damping", c.contact.damping, 0.0, 1e6);
  contact.read("mu_gripper", c.contact.mu_gripper, 0.0, 100.0);
  contact.read("mu_default", c.contact.mu_default, 0.0, 100.0);
  contact.read("max_contacts", c.contact.max_contacts, 1, 16);

  ConfigMap physics = top.section("physics");
  physics.read("dt", c.physics.dt, 1e-4, 0.01);
  physics.readChoice("stepper", c.physics.stepper, {"dantzig", "quickstep"});
  physics.read("quickstep_iterations", c.physics.quickstep_iterations, 1, 1000);
  physics.read("erp", c.physics.erp, 0.0, 1.0);
  physics.read("cfm", c.physics.cfm, 0.0, 1.0);
  physics.read("gravity", c.physics.gravity, -100.0, 0.0);
  physics.read("arm_gravity_compensation", c.physics.arm_gravity_compensation);
  readPositive(physics, "max_speed", c.physics.max_speed, 1e4);
  physics.read("max_solver_messages", c.physics.max_solver_messages, 1, 1000000);
  physics.readChoice("broad_phase", c.physics.broad_phase, {"simple", "hash", "sap"});
  physics.readChoice("arm", c.physics.arm, {"hybrid", "dynamic", "kinematic"});
  physics.read("contact_dynamic_links", c.physics.contact_dynamic_links, 1, 7);
  physics.read("auto_disable", c.physics.auto_disable);
  physics.readChoice("free_motion", c.physics.free_motion, {"skip", "step", "dynamic"});
  physics.readChoice("carry", c.physics.carry, {"dynamic", "rigid"});
  physics.read("carry_settle_steps", c.physics.carry_settle_steps, 1, 10000);
  readPositive(physics, "carry_still_speed", c.physics.carry_still_speed, 1.0);

  ConfigMap control = top.section("control");
  readPositive(control, "arm_gain", c.control.arm_gain, 1000.0);
  readPositive(control, "finger_gain", c.control.finger_gain, 1000.0);
  readPositive(control, "finger_max_speed", c.control.finger_max_speed, 5.0);
  readPositive(control, "finger_force", c.control.finger_force, 1000.0);
  readPositive(control, "mimic_gain", c.control.mimic_gain, 1000.0);
  readPositive(control, "mimic_max_speed", c.control.mimic_max_speed, 5.0);
  readPositive(control, "mimic_force", c.control.mimic_force, 1000.0);
  control.read("finger_inset", c.control.finger_inset, 0.0, 0.005);
  control.read("home", c.control.home);
  if (c.control.mimic_force <= c.control.finger_force)
    control.fail("mimic_force", "must exceed control.finger_force");

  ConfigMap random = top.section("randomization");
  readRange(random, "cabinet_front_x", c.randomization.cabinet_front_x);
  readRange(random, "cabinet_y", c.randomization.cabinet_y);
  readRange(random, "block_x", c.randomization.block_x);
  readRange(random, "block_y", c.randomization.block_y);
  readRange(random, "block_yaw", c.randomization.block_yaw);

  ConfigMap reach = top.section("reach");
  readRange(reach, "cabinet_front_x", c.reach.cabinet_front_x);
  readRange(reach, "cabinet_y", c.reach.cabinet_y);

  ConfigMap stages = top.section("stages");
  stages.read("drawer_open", c.stages.drawer_open, 0.0, 1.0);
  stages.read("drawer_closed", c.stages.drawer_closed, 0.0, 1.0);
  stages.read("lift_height", c.stages.lift_height, 0.0, 1.0);
  stages.read("inside_margin", c.stages.inside_margin, 0.0, 0.05);
  stages.read("off_table_drop", c.stages.off_table_drop, 0.0, 1.0);
  stages.read("rest_speed", c.stages.rest_speed, 0.0, 10.0);
  stages.read("support_tolerance", c.stages.support_tolerance, 0.0, 0.05);
  stages.readChoice("lift_from", c.stages.lift_from, {"table", "support"});

  // Cross-field checks: the geometry must be buildable.
  if (c.stages.drawer_open > c.drawer.travel)
    stages.fail("drawer_open", "must not exceed drawer.travel");
  if (c.stages.drawer_closed >= c.stages.drawer_open)
    stages.fail("drawer_closed", "must be below stages.drawer_open");
  if (c.drawer.width + 0.002 > c.cabinet.width - 2 * c.cabinet.side_wall)
    drawer.fail("width", "the drawer must fit between the cabinet side walls");
  if (c.drawer.depth + c.drawer.back_gap > c.cabinet.depth - c.cabinet.side_wall + 1e-12)
    drawer.fail("depth", "drawer.depth + drawer.back_gap must fit inside the cabinet depth");
  if (c.drawer.centre_z - c.drawer.height / 2 < c.cabinet.bottom ||
      c.drawer.centre_z + c.drawer.height / 2 > c.cabinet.height - c.cabinet.top)
    drawer.fail("centre_z", "the drawer must fit between the cabinet bottom and top plates");
  if (c.block.size >= c.drawer.width - 2 * c.drawer.wall)
    block.fail("size", "the block must fit inside the drawer");
  if (c.randomization.cabinet_front_x[0] - c.drawer.travel - c.handle.offset < c.table.x[0])
    random.fail("cabinet_front_x", "the opened drawer's handle would leave the table");
  c.objects = defaultObjects(c);
  return c;
}

SceneConfig SceneConfig::load(const std::string& path, const ConfigMap* overrides) {
  ConfigMap map = overrides ? ConfigMap::layered(ConfigMap::loadFile(path), *overrides) : ConfigMap::loadFile(path);
  SceneConfig config = read(map);
  map.finish();
  std::filesystem::path robot(config.robot);
  // Relative to the file that names it (the scene, or a task's scene_overrides).
  const std::string& file = map.fileOf("robot");
  if (robot.is_relative())
    config.robot = (std::filesystem::path(file).parent_path() / robot).lexically_normal().string();
  config.source = path;
  return config;
}

std::string dataDir() {
  if (const char* env = std::getenv("SKILLSEQ_DATA"); env && *env) return env;
  return SKILLSEQ_DATA_DIR;
}

std::string defaultScenePath() { return dataDir() + "/scenes/drawer.yaml"; }

}  // namespace skillseq::world
