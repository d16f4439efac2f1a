// Pull(x, y) on a drawer: grip its handle at (x, y) from the front and pull along -x.
#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {

void runPull(MotionExecutor& ex, double x, double y, const SkillInstance& skill) {
  const TaskConfig& c = ex.config();
  const PullConfig& k = c.pull;
  const world::World& w = ex.world();
  const double z = c.scene.table.top_z + c.scene.drawer.centre_z;  // handle height
  auto pose = [&](double px) {
    return planning::forwardToolPose(Eigen::Vector3d(px, y, z), planning::kHandleRoll);
  };
  const int handle = w.partIds().drawers[static_cast<std::size_t>(skill.target)].handle;
  const std::vector<ContactAllowance> grip = {{fingerLinks(w), handle}};
  ex.allow(grip);
  if (ex.world().state().finger_left < 0.5 * ex.world().fingerTravel()) ex.gripper(false, "open");
  // A pre-grasp posture from which the approach and the pull are straight lines.
  ex.moveToPose(pose(x - k.approach), "pre-grasp", [&](const Vector7d& q) {
    Vector7d at_handle;
    return ex.lineFeasible(q, pose(x), grip, &at_handle) && ex.lineFeasible(at_handle, pose(x - k.stroke), grip);
  });
  ex.plannerAllow(grip);
  ex.moveLine(pose(x), c.motion.line_speed, LineMode::kContact, "approach");
  ex.gripper(true, "grip");
  ex.moveLine(pose(x - k.stroke), c.motion.contact_speed, LineMode::kContact, "pull", k.stroke_step_multiple);
  ex.gripper(false, "release");  // also re-reads the scene: the drawer has moved
  ex.moveLine(pose(x - k.stroke - k.back_off), c.motion.line_speed, LineMode::kContact, "back off");
  ex.plannerAllow({});
  Eigen::Isometry3d up = ex.toolPose();
  up.translation().z() += k.lift;
  ex.moveLine(up, c.motion.line_speed, LineMode::kFree, "lift");
  if (c.motion.return_home) ex.moveTo(ex.home(), "home");
}

}  // namespace skillseq::skills::detail
