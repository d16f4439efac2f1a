#include "skills/task_config.h"

#include <filesystem>

#include "planning/planner_registry.h"
#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::skills {
namespace {

void readPositive(ConfigMap& map, std::string_view key, double& value, double hi) {
  map.read(key, value, 1e-9, hi);
}

void readBounds(ConfigMap& map, ParamBounds& b) {
  map.read("x", b.x);
  map.read("y", b.y);
  if (!(b.x[0] < b.x[1])) map.fail("x", "expected [low, high] with low < high");
  if (!(b.y[0] < b.y[1])) map.fail("y", "expected [low, high] with low < high");
}

std::string resolve(const std::string& dir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(dir) / p;
  return p.lexically_normal().string();
}

}  // namespace

planning::PlannerConfig defaultTaskPlanner() {
  planning::PlannerConfig p;
  p.check_resolution = 0.001;
  return p;
}

planning::CollisionConfig defaultTaskCollision() {
  planning::CollisionConfig c;
  c.padding = 0.01;
  return c;
}

std::array<ParamBounds, kNumSkills> defaultTaskBounds() {
  std::array<ParamBounds, kNumSkills> b{};
  b[static_cast<std::size_t>(SkillId::kPull)] = {{0.60, 0.80}, {-0.64, -0.40}};
  b[static_cast<std::size_t>(SkillId::kGrasp)] = {{0.44, 0.68}, {-0.26, 0.02}};
  b[static_cast<std::size_t>(SkillId::kPush)] = {{0.40, 0.62}, {-0.64, -0.40}};
  b[static_cast<std::size_t>(SkillId::kPut)] = {{0.56, 0.76}, {-0.64, -0.40}};
  return b;
}

std::array<ParamBounds, kNumSkills> defaultRelativeBounds() {
  std::array<ParamBounds, kNumSkills> b{};
  // Relative regions (object frame): centred where the oracle aims (Push 2.1 cm
  // in front of the bar), a few times each skill's measured tolerance wide. The
  // centring is prior knowledge (an untrained network outputs about the centre).
  b[static_cast<std::size_t>(SkillId::kPull)] = {{-0.05, 0.05}, {-0.06, 0.06}};
  b[static_cast<std::size_t>(SkillId::kGrasp)] = {{-0.05, 0.05}, {-0.05, 0.05}};
  b[static_cast<std::size_t>(SkillId::kPush)] = {{-0.08, 0.04}, {-0.06, 0.06}};
  b[static_cast<std::size_t>(SkillId::kPut)] = {{-0.07, 0.07}, {-0.07, 0.07}};
  return b;
}

TaskConfig TaskConfig::read(ConfigMap& top, const std::string& dir) {
  TaskConfig c;
  std::string scene = "scenes/drawer.yaml";
  top.read("scene", scene);
  if (!std::filesystem::is_regular_file(resolve(dir, scene)))
    top.fail("scene", "no such scene file '" + resolve(dir, scene) + "'");
  c.scene = world::SceneConfig::load(resolve(dir, scene));

  ConfigMap planner = top.section("planner");
  c.planner = planning::PlannerConfig::read(planner, c.planner);
  {
    // An unknown planner would otherwise surface only when the first skill plans.
    planning::PlannerRegistry registry;
    planning::addDefaultPlanners(registry);
    if (!registry.contains(c.planner.planner)) {
      std::string known;
      for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
      planner.fail("planner", "unknown planner '" + c.planner.planner + "'; known: " + known);
    }
  }
  // The posture IK prefers is the scene's home posture unless ik.preferred says otherwise.
  c.ik.preferred = Eigen::Map<const planning::Vector7d>(c.scene.control.home.data());
  ConfigMap ik = top.section("ik");
  c.ik = planning::IkConfig::read(ik, c.ik);
  ConfigMap collision = top.section("collision");
  c.collision = planning::CollisionConfig::read(collision, c.collision);
  ConfigMap cartesian = top.section("cartesian");
  c.cartesian = planning::CartesianConfig::read(cartesian, c.cartesian);

  ConfigMap m = top.section("motion");
  m.read("velocity_scale", c.motion.velocity_scale, 0.01, 1.0);
  readPositive(m, "acceleration", c.motion.acceleration, 100.0);
  readPositive(m, "line_speed", c.motion.line_speed, 2.0);
  readPositive(m, "line_acceleration", c.motion.line_acceleration, 20.0);
  readPositive(m, "contact_speed", c.motion.contact_speed, 1.0);
  m.read("settle_time", c.motion.settle_time, 0.0, 5.0);
  readPositive(m, "tracking_limit", c.motion.tracking_limit, 3.0);
  readPositive(m, "guard_limit", c.motion.guard_limit, 3.0);
  readPositive(m, "gripper_close_time", c.motion.gripper_close_time, 5.0);
  readPositive(m, "gripper_open_time", c.motion.gripper_open_time, 5.0);
  m.read("gripper_settle", c.motion.gripper_settle, 0.0, 5.0);
  readPositive(m, "gripper_still_speed", c.motion.gripper_still_speed, 1.0);
  m.read("return_home", c.motion.return_home);
  if (c.motion.guard_limit >= c.motion.tracking_limit)
    m.fail("guard_limit", "must be below motion.tracking_limit");

  ConfigMap pull = top.section("pull");
  readPositive(pull, "approach", c.pull.approach, 0.5);
  readPositive(pull, "stroke", c.pull.stroke, 0.5);
  pull.read("back_off", c.pull.back_off, 0.0, 0.5);
  pull.read("lift", c.pull.lift, 0.0, 0.5);
  pull.read("stroke_step_multiple", c.pull.stroke_step_multiple, 1, 8);
  if (c.pull.stroke > c.scene.drawer.travel)
    pull.fail("stroke", "must not exceed the drawer's travel (drawer.travel in the scene)");

  ConfigMap grasp = top.section("grasp");
  grasp.readChoice("mode", c.grasp.mode, {"friction", "attach"});
  readPositive(grasp, "pregrasp_height", c.grasp.pregrasp_height, 1.0);
  grasp.read("grasp_height", c.grasp.grasp_height, 0.0, 0.2);
  readPositive(grasp, "lift_height", c.grasp.lift_height, 1.0);
  grasp.read("yaw_search_radius", c.grasp.yaw_search_radius, 0.0, 1.0);
  grasp.read("lift_step_multiple", c.grasp.lift_step_multiple, 1, 8);
  if (c.grasp.pregrasp_height <= c.grasp.grasp_height)
    grasp.fail("pregrasp_height", "must be above grasp.grasp_height");

  ConfigMap push = top.section("push");
  readPositive(push, "approach", c.push.approach, 0.5);
  readPositive(push, "stroke", c.push.stroke, 0.5);
  push.read("back_off", c.push.back_off, 0.0, 0.5);
  push.read("stroke_step_multiple", c.push.stroke_step_multiple, 1, 8);

  ConfigMap put = top.section("put");
  readPositive(put, "carry_height", c.put.carry_height, 1.0);
  readPositive(put, "release_height", c.put.release_height, 1.0);
  put.read("carry_step_multiple", c.put.carry_step_multiple, 1, 8);
  if (c.put.release_height > c.put.carry_height)
    put.fail("release_height", "must not be above put.carry_height");

  ConfigMap bounds = top.section("bounds");
  for (SkillId s : kAllSkills) {
    ConfigMap b = bounds.section(toString(s));
    readBounds(b, c.bounds[static_cast<std::size_t>(s)]);
  }
  ConfigMap relative = top.section("relative_bounds");
  for (SkillId s : kAllSkills) {
    ConfigMap b = relative.section(toString(s));
    readBounds(b, c.relative_bounds[static_cast<std::size_t>(s)]);
  }

  ConfigMap env = top.section("env");
  env.read("max_steps", c.env.max_steps, 1, 1000);
  ConfigMap rewards = env.section("rewards");
  rewards.read("stage", c.env.rewards.stage);
  rewards.read("invalid", c.env.rewards.invalid);
  rewards.read("collision", c.env.rewards.collision);
  env.read("observe_block_yaw", c.env.observe_block_yaw);
  return c;
}

TaskConfig TaskConfig::load(const std::string& path) {
  ConfigMap map = ConfigMap::loadFile(path);
  TaskConfig c = read(map, std::filesystem::path(path).parent_path().string());
  map.finish();
  c.source = path;
  return c;
}

std::string defaultTaskPath() { return world::dataDir() + "/task.yaml"; }

}  // namespace skillseq::skills
