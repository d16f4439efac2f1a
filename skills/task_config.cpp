#include "skills/task_config.h"

#include <algorithm>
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

// The directory a relative path under `key` is relative to: its file's, or
// `dir` when the key came from no file (overrides).
std::string dirOf(const ConfigMap& map, std::string_view key, const std::string& dir) {
  const std::string& file = map.fileOf(key);
  return std::filesystem::is_regular_file(file) ? std::filesystem::path(file).parent_path().string() : dir;
}

// Reads bounds: or relative_bounds: (section `m`): keys are skill names (the
// per-skill boxes) or skill instance names of the task.
void readBoundsSection(ConfigMap& m, const TaskDefinition& task, std::array<ParamBounds, kNumSkills>& by_skill,
                       std::map<std::string, ParamBounds>& by_instance, const std::vector<std::string>& keys) {
  for (SkillId s : kAllSkills) {
    ConfigMap b = m.section(toString(s));
    readBounds(b, by_skill[static_cast<std::size_t>(s)]);
  }
  for (const std::string& key : keys) {
    if (key.find(':') == std::string::npos) continue;
    if (task.skillIndex(key) < 0) m.fail(key, "the task has no skill '" + key + "'");
    ConfigMap b = m.section(key);
    ParamBounds& box = by_instance[key];
    if (!b.has("x") || !b.has("y")) b.fail(b.has("x") ? "y" : "x", "expected both x and y ranges");
    readBounds(b, box);
  }
}

Span blockSpan(const world::SceneConfig& sc, int i, int depth) {
  const world::BlockObject& b = sc.objects.blocks[static_cast<std::size_t>(i)];
  const double centre = sc.cabinet.depth - sc.cabinet.side_wall - sc.drawer.back_gap - sc.drawer.depth / 2;
  switch (b.support) {
    case world::BlockSupport::kTable:
    case world::BlockSupport::kRegion: return {b.x[0], b.x[1], b.y[0], b.y[1]};
    case world::BlockSupport::kDrawer: {
      const world::DrawerObject& d = sc.objects.drawers[static_cast<std::size_t>(b.on)];
      return {d.front_x[0] + centre - sc.drawer.travel + b.x[0], d.front_x[1] + centre + b.x[1], d.y[0] + b.y[0],
              d.y[1] + b.y[1]};
    }
    case world::BlockSupport::kBlock: {
      SKILLSEQ_DEMAND(depth <= static_cast<int>(sc.objects.blocks.size()));
      const Span u = blockSpan(sc, b.on, depth + 1);
      return {u.x0 + b.x[0], u.x1 + b.x[1], u.y0 + b.y[0], u.y1 + b.y[1]};
    }
  }
  return {0, 0, 0, 0};
}

}  // namespace

Span sampledBlockSpan(const world::SceneConfig& scene, int block) { return blockSpan(scene, block, 0); }

ParamBounds derivedBounds(const TaskConfig& c, SkillIndex i) {
  const SkillInstance& k = c.task.skills[static_cast<std::size_t>(i)];
  const world::SceneConfig& sc = c.scene;
  // Drawer box centre and handle bar centre behind / in front of the case front, closed.
  const double centre = sc.cabinet.depth - sc.cabinet.side_wall - sc.drawer.back_gap - sc.drawer.depth / 2;
  const double handle = centre - sc.drawer.depth / 2 - sc.handle.offset;
  Span span{0, 0, 0, 0};
  switch (k.target_kind) {
    case TargetKind::kBlock: span = blockSpan(sc, k.target, 0); break;
    case TargetKind::kRegion: {
      const world::TableRegion& r = sc.objects.regions[static_cast<std::size_t>(k.target)];
      span = {r.centreX(), r.centreX(), r.centreY(), r.centreY()};
      break;
    }
    case TargetKind::kDrawer: {
      const world::DrawerObject& d = sc.objects.drawers[static_cast<std::size_t>(k.target)];
      const double at = k.skill == SkillId::kPut ? centre : handle;
      span = {d.front_x[0] + at - sc.drawer.travel, d.front_x[1] + at, d.y[0], d.y[1]};
      break;
    }
  }
  const ParamBounds rel = c.instanceRelativeBounds(i);
  return {{span.x0 + rel.x[0], span.x1 + rel.x[1]}, {span.y0 + rel.y[0], span.y1 + rel.y[1]}};
}

ParamBounds TaskConfig::instanceBounds(SkillIndex i) const {
  const SkillInstance& k = task.skills[static_cast<std::size_t>(i)];
  if (const auto it = instance_bounds.find(k.name); it != instance_bounds.end()) return it->second;
  if (derive_bounds) return derivedBounds(*this, i);
  return bounds[static_cast<std::size_t>(k.skill)];
}

ParamBounds TaskConfig::instanceRelativeBounds(SkillIndex i) const {
  const SkillInstance& k = task.skills[static_cast<std::size_t>(i)];
  if (const auto it = instance_relative_bounds.find(k.name); it != instance_relative_bounds.end()) return it->second;
  return relative_bounds[static_cast<std::size_t>(k.skill)];
}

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
  const std::string scene_dir = dirOf(top, "scene", dir);
  if (!std::filesystem::is_regular_file(resolve(scene_dir, scene)))
    top.fail("scene", "no such scene file '" + resolve(scene_dir, scene) + "'");
  // scene_overrides: scene keys set by the task file, over its scene file.
  const ConfigMap scene_overrides = top.detach("scene_overrides");
  c.scene = world::SceneConfig::load(resolve(scene_dir, scene), &scene_overrides);

  // The objects, where they start, the goal and the skills (docs/tasks.md).
  c.derive_bounds = top.has("objects");
  readSceneObjects(top, c.scene);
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
  grasp.readChoice("height_from", c.grasp.height_from, {"table", "support"});
  grasp.read("other_axis", c.grasp.other_axis);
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
  put.read("place_clearance", c.put.place_clearance, 0.0, 0.1);
  if (c.put.release_height > c.put.carry_height)
    put.fail("release_height", "must not be above put.carry_height");

  ConfigMap env = top.section("env");
  env.read("max_steps", c.env.max_steps, 1, 1000);
  ConfigMap rewards = env.section("rewards");
  rewards.read("stage", c.env.rewards.stage);
  rewards.read("invalid", c.env.rewards.invalid);
  rewards.read("collision", c.env.rewards.collision);
  env.read("observe_block_yaw", c.env.observe_block_yaw);

  c.task = readTaskDefinition(top, c.scene.objects, defaultTaskDefinition(c.env.rewards.stage));
  checkReachable(top, c.task, c.scene.objects, c.env.max_steps);

  ConfigMap bounds = top.section("bounds");
  readBoundsSection(bounds, c.task, c.bounds, c.instance_bounds, bounds.keys());
  ConfigMap relative = top.section("relative_bounds");
  readBoundsSection(relative, c.task, c.relative_bounds, c.instance_relative_bounds, relative.keys());
  return c;
}

ConfigMap loadTaskMap(const std::string& path) {
  ConfigMap map = ConfigMap::loadFile(path);
  std::vector<std::string> chain{std::filesystem::absolute(path).lexically_normal().string()};
  // Each base: goes below the files that named it; relative to the file that names it.
  for (;;) {
    ConfigMap file = ConfigMap::loadFile(chain.back());  // a fresh copy to read base: from
    if (!file.has("base")) break;
    std::string base;
    file.read("base", base);
    const std::string resolved =
        std::filesystem::absolute(resolve(std::filesystem::path(chain.back()).parent_path().string(), base))
            .lexically_normal()
            .string();
    if (std::find(chain.begin(), chain.end(), resolved) != chain.end())
      file.fail("base", "the base: files form a cycle ('" + resolved + "' again)");
    if (!std::filesystem::is_regular_file(resolved)) file.fail("base", "no such task file '" + resolved + "'");
    if (chain.size() > 8) file.fail("base", "more than 8 base: files deep");
    chain.push_back(resolved);
    map = ConfigMap::layered(ConfigMap::loadFile(resolved), map);
  }
  std::string base;
  map.read("base", base);  // checked above; marks the key known
  return map;
}

TaskConfig TaskConfig::load(const std::string& path, const ConfigMap* overrides) {
  ConfigMap map = loadTaskMap(path);
  if (overrides) map = ConfigMap::layered(map, *overrides);
  TaskConfig c = read(map, std::filesystem::path(path).parent_path().string());
  map.finish();
  c.source = path;
  if (c.task.name == defaultTaskDefinition().name && map.has("objects"))
    c.task.name = std::filesystem::path(path).stem().string();
  return c;
}

std::string tasksDir() { return world::dataDir() + "/tasks"; }

std::string defaultTaskPath() { return world::dataDir() + "/task.yaml"; }

std::string taskPathFrom(const std::string& dir, const std::string& text) {
  const std::filesystem::path here = (std::filesystem::path(dir) / text).lexically_normal();
  const std::filesystem::path shipped = std::filesystem::path(tasksDir()) / (text + ".yaml");
  const bool by_name = text.find('/') == std::string::npos && !std::filesystem::is_regular_file(here) &&
                       std::filesystem::is_regular_file(shipped);
  return by_name ? shipped.string() : here.string();
}

std::vector<std::string> shippedTaskNames() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(tasksDir()))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveTaskPath(const std::string& path_or_name) {
  if (std::filesystem::is_regular_file(path_or_name)) return path_or_name;
  const std::string named = tasksDir() + "/" + path_or_name + ".yaml";
  if (path_or_name.find('/') == std::string::npos && std::filesystem::is_regular_file(named)) return named;
  std::string known;
  for (const auto& n : shippedTaskNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("no task file or shipped task '" + path_or_name + "'; shipped: " + known);
}

}  // namespace skillseq::skills
