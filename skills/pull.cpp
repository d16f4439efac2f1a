// Pull(x, y): grip the handle at (x, y) from the front and pull along -x.
#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {

void runPull(MotionExecutor& ex, double x, double y) {
  const TaskConfig& c = ex.config();
  const PullConfig& k = c.pull;
  const world::World& w = ex.world();
  const double z = c.scene.table.top_z + c.scene.drawer.centre_z;  // handle height
  auto pose = [&](double px) {
    return planning::forwardToolPose(Eigen::Vector3d(px, y, z), planning::kHandleRoll);
  };
  ex.allow({{fingerLinks(w), w.partIds().handle}});
  if (ex.world().state().finger_left < 0.5 * ex.world().fingerTravel()) ex.gripper(false, "open");
  ex.moveToPose(pose(x - k.approach), "pre-grasp", [&](const Vector7d& q) {
    Vector7d at_handle;
    return ex.lineFeasible(q, pose(x), &at_handle) && ex.lineFeasible(at_handle, pose(x - k.stroke));
  });
  ex.moveLine(pose(x), c.motion.line_speed, LineMode::kContact, "approach");
  ex.gripper(true, "grip");
  ex.moveLine(pose(x - k.stroke), c.motion.contact_speed, LineMode::kContact, "pull");
  ex.gripper(false, "release");
  ex.syncScene();  // the drawer has moved
  ex.moveLine(pose(x - k.stroke - k.back_off), c.motion.line_speed, LineMode::kContact, "back off");
  Eigen::Isometry3d up = ex.toolPose();
  up.translation().z() += k.lift;
  ex.moveLine(up, c.motion.line_speed, LineMode::kFree, "lift");
  ex.moveTo(ex.home(), "home");
}

}  // namespace skillseq::skills::detail
