// Grasp(x, y): top-down over (x, y), descend, close the fingers, lift.
#include <cmath>

#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The gripper yaw: aligned with a block found near (x, y) (its yaw modulo the
// cube's quarter turn), choosing among the equivalent yaws the one closest to
// the home tool yaw so the wrist turns least.
double graspYaw(const MotionExecutor& ex, double x, double y) {
  const double home_yaw = -kPi / 4;  // tool x at home, modulo pi
  const world::WorldState s = ex.world().state();
  const Eigen::Vector3d b = s.X_WBlock.translation();
  double yaw = home_yaw;
  if (std::hypot(b.x() - x, b.y() - y) <= ex.config().grasp.yaw_search_radius) {
    const Eigen::Matrix3d& R = s.X_WBlock.linear();
    const double block_yaw = std::atan2(R(1, 0), R(0, 0));
    // Candidates block_yaw + k pi/2; pick the closest to home_yaw.
    const double k = std::round((home_yaw - block_yaw) / (kPi / 2));
    yaw = block_yaw + k * kPi / 2;
  }
  return yaw;
}

}  // namespace

void runGrasp(MotionExecutor& ex, double x, double y) {
  const TaskConfig& c = ex.config();
  const GraspConfig& k = c.grasp;
  const world::World& w = ex.world();
  const double t = c.scene.table.top_z;
  const double yaw = graspYaw(ex, x, y);
  auto pose = [&](double h) { return planning::topDownToolPose(Eigen::Vector3d(x, y, t + h), yaw); };
  const std::vector<ContactAllowance> fingers_block = {{fingerLinks(w), w.partIds().block}};
  // The open fingers straddle the block closer than the planner's padding, and
  // the lifted block leaves the table: neither is a collision.
  const std::vector<ContactAllowance> lifting = {{fingerLinks(w), w.partIds().block},
                                                 {{}, w.partIds().table, true}};
  ex.allow(fingers_block);
  if (ex.world().state().finger_left < 0.9 * ex.world().fingerTravel()) ex.gripper(false, "open");
  // A pre-grasp posture from which the descent and the lift are both straight lines.
  ex.moveToPose(pose(k.pregrasp_height), "pre-grasp", [&](const Vector7d& q) {
    Vector7d at_block;
    return ex.lineFeasible(q, pose(k.grasp_height), lifting, &at_block) &&
           ex.lineFeasible(at_block, pose(k.lift_height), lifting);
  });
  ex.plannerAllow(lifting);
  // Guarded: a finger landing on the block stops the descent instead of crushing it.
  ex.moveLine(pose(k.grasp_height), c.motion.line_speed, LineMode::kGuarded, "descend");
  ex.gripper(true, "close");
  ex.moveLine(pose(k.lift_height), c.motion.line_speed, LineMode::kContact, "lift", k.lift_step_multiple);
}

}  // namespace skillseq::skills::detail
