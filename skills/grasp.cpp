// Grasp(x, y) on a block: top-down over (x, y), descend, close the fingers, lift.
#include <cmath>

#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The gripper yaw: aligned with the target block if it is near (x, y) (its
// yaw modulo the cube's quarter turn), choosing among the equivalent yaws the
// one closest to the home tool yaw so the wrist turns least.
double graspYaw(const world::WorldState& s, const TaskConfig& c, int block, double x, double y) {
  const double home_yaw = -kPi / 4;  // tool x at home, modulo pi
  const Eigen::Isometry3d& X = s.blocks[static_cast<std::size_t>(block)].X_WB;
  const Eigen::Vector3d b = X.translation();
  double yaw = home_yaw;
  if (std::hypot(b.x() - x, b.y() - y) <= c.grasp.yaw_search_radius) {
    const Eigen::Matrix3d& R = X.linear();
    const double block_yaw = std::atan2(R(1, 0), R(0, 0));
    // Candidates block_yaw + k pi/2; pick the closest to home_yaw.
    const double k = std::round((home_yaw - block_yaw) / (kPi / 2));
    yaw = block_yaw + k * kPi / 2;
  }
  return yaw;
}

// The part the target rests on, for grasp.height_from support: a drawer whose
// floor or a block whose top is at the support height, else the table.
int supportPart(const world::WorldState& s, const world::World& w, int block, double height) {
  const world::SceneConfig& c = w.config();
  for (std::size_t d = 0; d < s.drawers.size(); ++d) {
    const double floor = s.drawers[d].X_WDrawer.translation().z() - c.drawer.height / 2 + c.drawer.bottom;
    if (floor == height) return w.partIds().drawers[d].drawer;
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i)
    if (static_cast<int>(i) != block && s.blocks[i].X_WB.translation().z() + c.objects.blocks[i].size / 2 == height)
      return w.partIds().blocks[i];
  return w.partIds().table;
}

}  // namespace

void runGrasp(MotionExecutor& ex, double x, double y, const SkillInstance& skill) {
  const TaskConfig& c = ex.config();
  const GraspConfig& k = c.grasp;
  const world::World& w = ex.world();
  const world::PartIds& ids = w.partIds();
  const int target = ids.blocks[static_cast<std::size_t>(skill.target)];
  const world::WorldState s = w.state();
  double yaw = graspYaw(s, c, skill.target, x, y);
  // The heights are above the table top, or above what the target rests on.
  double base = c.scene.table.top_z;
  int support = ids.table;
  if (k.height_from == "support") {
    const Eigen::Isometry3d& X = s.blocks[static_cast<std::size_t>(skill.target)].X_WB;
    const double bottom = X.translation().z() - c.scene.objects.blocks[static_cast<std::size_t>(skill.target)].size / 2;
    base = world::supportHeight(s, c.scene, X.translation().x(), X.translation().y(), bottom, skill.target);
    support = supportPart(s, w, skill.target, base);
  }
  auto pose = [&](double h) { return planning::topDownToolPose(Eigen::Vector3d(x, y, base + h), yaw); };
  std::vector<ContactAllowance> fingers_block = {{fingerLinks(w), target}};
  // The open fingers straddle the block closer than the planner's padding, and
  // the lifted block leaves its support: neither is a collision.
  std::vector<ContactAllowance> lifting = {{fingerLinks(w), target}, {{}, support, true}};
  if (support != ids.table) {  // the fingertips may graze a drawer floor or the block below
    fingers_block.push_back({fingerLinks(w), support});
    lifting.push_back({fingerLinks(w), support});
  }
  ex.allow(fingers_block);
  if (ex.world().state().finger_left < 0.9 * ex.world().fingerTravel()) ex.gripper(false, "open");
  // A pre-grasp posture from which the descent and the lift are both straight
  // lines (`pose` reads `yaw`, so the acceptor follows a change of axis).
  const MotionExecutor::Acceptor straight = [&](const Vector7d& q) {
    Vector7d at_block;
    return ex.lineFeasible(q, pose(k.grasp_height), lifting, &at_block) &&
           ex.lineFeasible(at_block, pose(k.lift_height), lifting);
  };
  Vector7d q_pre;
  bool found = ex.solvePose(pose(k.pregrasp_height), q_pre, "pre-grasp", straight, !k.other_axis);
  if (!found && k.other_axis) {
    yaw += kPi / 2;
    found = ex.solvePose(pose(k.pregrasp_height), q_pre, "pre-grasp (other axis)", straight);
  }
  if (found) ex.moveTo(q_pre, "pre-grasp");
  ex.plannerAllow(lifting);
  // Guarded: a finger landing on the block stops the descent instead of crushing it.
  ex.moveLine(pose(k.grasp_height), c.motion.line_speed, LineMode::kGuarded, "descend");
  ex.gripper(true, "close");
  ex.moveLine(pose(k.lift_height), c.motion.line_speed, LineMode::kContact, "lift", k.lift_step_multiple);
}

}  // namespace skillseq::skills::detail
