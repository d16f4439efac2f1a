// Put(x, y): carry what the gripper holds above (x, y), lower, open, retreat.
#include <cmath>

#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {

void runPut(MotionExecutor& ex, double x, double y) {
  const TaskConfig& c = ex.config();
  const PutConfig& k = c.put;
  const world::World& w = ex.world();
  const double t = c.scene.table.top_z;
  // Keep the current tool yaw so the held block does not turn in the hand.
  const Eigen::Matrix3d R = ex.toolPose().linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  auto pose = [&](double h) { return planning::topDownToolPose(Eigen::Vector3d(x, y, t + h), yaw); };
  // The fingers hold the block throughout; the held block is meant to go into
  // the drawer, and the opened fingers leave it just below them.
  const std::vector<ContactAllowance> fingers_block = {{fingerLinks(w), w.partIds().block}};
  const std::vector<ContactAllowance> lowering = {{fingerLinks(w), w.partIds().block},
                                                  {{}, w.partIds().drawer, true}};
  ex.allow(fingers_block);
  // A carry posture from which lowering and the retreat back up are straight lines.
  ex.moveToPose(
      pose(k.carry_height), "carry",
      [&](const Vector7d& q) {
        Vector7d low;
        return ex.lineFeasible(q, pose(k.release_height), lowering, &low) &&
               ex.lineFeasible(low, pose(k.carry_height), fingers_block);
      },
      k.carry_step_multiple);
  ex.plannerAllow(lowering);
  ex.moveLine(pose(k.release_height), c.motion.line_speed, LineMode::kContact, "lower");
  ex.gripper(false, "release");  // also re-reads the scene and drops the attachment
  ex.plannerAllow(fingers_block);
  ex.moveLine(pose(k.carry_height), c.motion.line_speed, LineMode::kContact, "retreat");
  if (c.motion.return_home) ex.moveTo(ex.home(), "home");
}

}  // namespace skillseq::skills::detail
