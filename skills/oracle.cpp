#include "skills/oracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "skills/symbolic_planner.h"

namespace skillseq::skills {
namespace {

std::array<double, 2> toWorld(const Eigen::Isometry3d& X_WD, const Eigen::Vector2d& spot) {
  const Eigen::Vector3d w = X_WD * Eigen::Vector3d(spot.x(), spot.y(), 0.0);
  return {w.x(), w.y()};
}

// Where Put aims in drawer d: the centre while no block lies in the drawer;
// else the first spot of a grid over the put window (centre first, then along
// y, where the window is +-7 cm, then 4 cm toward the drawer's front) that
// keeps 1.5 block sizes from every block inside, or failing that the spot
// farthest from them. A dropped block lands a few cm from where it was
// released, so the grid, not fixed slots, finds the room that is left.
std::array<double, 2> drawerSpot(const world::WorldState& s, const world::SceneConfig& c, int d) {
  const Eigen::Isometry3d& X_WD = s.drawers[static_cast<std::size_t>(d)].X_WDrawer;
  std::vector<std::pair<Eigen::Vector2d, double>> inside;  // drawer-frame (x, y), wanted clearance
  for (std::size_t b = 0; b < s.blocks.size(); ++b) {
    const Eigen::Vector3d v = X_WD.inverse() * s.blocks[b].X_WB.translation();
    if (std::abs(v.x()) < c.drawer.depth / 2 && std::abs(v.y()) < c.drawer.width / 2 &&
        std::abs(v.z()) < c.drawer.height / 2)
      inside.push_back({v.head<2>(), 1.5 * c.objects.blocks[b].size});
  }
  // The smallest (distance - wanted clearance) from `spot` to the blocks inside.
  const auto margin = [&](const Eigen::Vector2d& spot) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& [at, clearance] : inside) m = std::min(m, (spot - at).norm() - clearance);
    return m;
  };
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_margin = -std::numeric_limits<double>::infinity();
  // Toward the front (the handle side); deeper in, the cabinet's top is in the way.
  const double front = (X_WD.inverse() * s.drawers[static_cast<std::size_t>(d)].handle).x() < 0.0 ? -1.0 : 1.0;
  for (const double dx : {0.0, 0.04 * front})
    for (const double dy : {0.0, 0.06, -0.06, 0.03, -0.03}) {
      const Eigen::Vector2d spot(dx, dy);
      const double m = margin(spot);
      if (m > best_margin) {
        best = spot;
        best_margin = m;
      }
      if (m >= 0.0) return toWorld(X_WD, best);
    }
  return toWorld(X_WD, best);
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
