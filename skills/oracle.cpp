#include "skills/oracle.h"

#include <array>
#include <cmath>

#include "skills/symbolic_planner.h"

namespace skillseq::skills {
namespace {

// Where Put aims in drawer d: the first of the centre and spots 6 cm to either
// side along y (the put window is +-7 cm) that no block in the drawer covers.
std::array<double, 2> drawerSpot(const world::WorldState& s, const world::SceneConfig& c, int d) {
  const Eigen::Isometry3d& X_WD = s.drawers[static_cast<std::size_t>(d)].X_WDrawer;
  for (const double dy : {0.0, 0.06, -0.06}) {
    const Eigen::Vector3d spot = X_WD * Eigen::Vector3d(0.0, dy, 0.0);
    bool free = true;
    for (std::size_t b = 0; b < s.blocks.size() && free; ++b) {
      const Eigen::Vector3d v = X_WD.inverse() * s.blocks[b].X_WB.translation();
      const bool inside = std::abs(v.x()) < c.drawer.depth / 2 && std::abs(v.y()) < c.drawer.width / 2 &&
                          std::abs(v.z()) < c.drawer.height / 2;
      if (inside && std::hypot(v.x(), v.y() - dy) < 1.5 * c.objects.blocks[b].size) free = false;
    }
    if (free) return {spot.x(), spot.y()};
  }
  return {X_WD.translation().x(), X_WD.translation().y()};
}

}  // namespace

Action oracleParameters(const TaskEnv& env, SkillIndex skill) {
  const world::WorldState s = env.world().state();
  const world::SceneConfig& c = env.config().scene;
  const SkillInstance& k = env.config().task.skills[static_cast<std::size_t>(skill)];
  const auto block = [&](int b) { return s.blocks[static_cast<std::size_t>(b)].X_WB.translation(); };
  switch (k.skill) {
    case SkillId::kPull: {  // the bar centre
      const Eigen::Vector3d& h = s.drawers[static_cast<std::size_t>(k.target)].handle;
      return {skill, h.x(), h.y()};
    }
    case SkillId::kGrasp:  // the block centre
      return {skill, block(k.target).x(), block(k.target).y()};
    case SkillId::kPut:
      switch (k.target_kind) {
        case TargetKind::kDrawer: {  // over the drawer's centre, or a free spot beside it
          const auto p = drawerSpot(s, c, k.target);
          return {skill, p[0], p[1]};
        }
        case TargetKind::kBlock: return {skill, block(k.target).x(), block(k.target).y()};
        case TargetKind::kRegion: {
          const world::TableRegion& r = c.objects.regions[static_cast<std::size_t>(k.target)];
          return {skill, r.centreX(), r.centreY()};
        }
      }
      break;
    case SkillId::kPush: {  // just in front of the bar
      const Eigen::Vector3d& h = s.drawers[static_cast<std::size_t>(k.target)].handle;
      return {skill, h.x() - c.handle.radius - 0.01, h.y()};
    }
  }
  return {skill, 0.0, 0.0};
}

std::vector<SkillIndex> oraclePlan(const TaskEnv& env) {
  const TaskConfig& c = env.config();
  const SymbolicState now = abstractState(env.world().state(), c.scene, env.world().partIds());
  const SkillPlan plan = planSkills(now, env.stage(), c.task.skills, c.task.conjunctions(), 64);
  return plan.skills;
}

Action oracleAction(const TaskEnv& env) {
  const std::vector<SkillIndex> plan = oraclePlan(env);
  if (!plan.empty()) return oracleParameters(env, plan.front());
  const TaskConfig& c = env.config();
  const SymbolicState now = abstractState(env.world().state(), c.scene, env.world().partIds());
  for (std::size_t i = 0; i < c.task.skills.size(); ++i)
    if (applicable(now, c.task.skills[i])) return oracleParameters(env, static_cast<SkillIndex>(i));
  return oracleParameters(env, 0);
}

}  // namespace skillseq::skills
