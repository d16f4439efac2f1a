// Push(x, y) on a drawer: from in front of (x, y) at drawer-front height, push along +x.
#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {

void runPush(MotionExecutor& ex, double x, double y, const SkillInstance& skill) {
  const TaskConfig& c = ex.config();
  const PushConfig& k = c.push;
  const world::World& w = ex.world();
  const double z = c.scene.table.top_z + c.scene.drawer.centre_z;
  // Roll 0: the closed fingers lie side by side along y, so a bar along y
  // cannot wedge between them (with vertical fingers it does, and the back-off
  // then pulls the drawer open again).
  auto pose = [&](double px) { return planning::forwardToolPose(Eigen::Vector3d(px, y, z), 0.0); };
  const std::vector<int> gripper = gripperLinks(w);
  // The stroke moves the drawer, so its synced pose is stale while pushing:
  // the planner ignores it for the whole arm; the physics judges what touches it.
  std::vector<int> arm;
  for (std::size_t i = 0; i < w.robot().links().size(); ++i) arm.push_back(static_cast<int>(i));
  const world::DrawerParts& d = w.partIds().drawers[static_cast<std::size_t>(skill.target)];
  const std::vector<ContactAllowance> touch = {{gripper, d.handle}, {gripper, d.drawer}};
  // Blocks in the drawer ride along: every block's synced pose may go stale.
  std::vector<ContactAllowance> stale = {{arm, d.handle}, {arm, d.drawer}};
  for (int block : w.partIds().blocks) stale.push_back({arm, block});
  ex.allow(touch);
  // Closed fingers make a compact pusher; the pads' ends press the handle or front.
  ex.gripper(true, "close");
  ex.moveToPose(pose(x - k.approach), "pre-push",
                [&](const Vector7d& q) { return ex.lineFeasible(q, pose(x + k.stroke), stale); });
  ex.plannerAllow(stale);
  // Guarded: when the drawer reaches its closed stop the arm stalls and the stroke ends.
  ex.moveLine(pose(x + k.stroke), c.motion.contact_speed, LineMode::kGuarded, "push", k.stroke_step_multiple);
  ex.syncScene();
  ex.plannerAllow(touch);
  Eigen::Isometry3d back = ex.toolPose();
  back.translation().x() -= k.back_off;
  ex.moveLine(back, c.motion.line_speed, LineMode::kContact, "back off");
  if (c.motion.return_home) ex.moveTo(ex.home(), "home");
}

}  // namespace skillseq::skills::detail
