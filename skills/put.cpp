// Put(x, y) into a drawer, onto a block or onto a table region: carry what the
// gripper holds above (x, y), lower, open, retreat.
#include <cmath>

#include "planning/kinematics.h"
#include "skills/detail/skill_motions.h"

namespace skillseq::skills::detail {

void runPut(MotionExecutor& ex, double x, double y, const SkillInstance& skill) {
  const TaskConfig& c = ex.config();
  const PutConfig& k = c.put;
  const world::World& w = ex.world();
  const world::PartIds& ids = w.partIds();
  const double t = c.scene.table.top_z;
  // Keep the current tool yaw so the held block does not turn in the hand.
  const Eigen::Matrix3d R = ex.toolPose().linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  auto pose = [&](double h) { return planning::topDownToolPose(Eigen::Vector3d(x, y, t + h), yaw); };
  // The fingers hold the block throughout (with nothing held, any block may
  // meet them), and the opened fingers leave it just below them.
  const int held = heldBlock(w);
  std::vector<ContactAllowance> fingers_block;
  if (held >= 0) fingers_block.push_back({fingerLinks(w), ids.blocks[static_cast<std::size_t>(held)]});
  else
    for (int block : ids.blocks) fingers_block.push_back({fingerLinks(w), block});
  std::vector<ContactAllowance> lowering = fingers_block;
  // Where the held block is released: above a drawer at release_height; onto a
  // block or a region place_clearance above the face it goes on (the tool point
  // is the held block's centre).
  double release = k.release_height;
  const double half = (held >= 0 ? c.scene.objects.blocks[static_cast<std::size_t>(held)].size : c.scene.block.size) / 2;
  switch (skill.target_kind) {
    case TargetKind::kDrawer:
      lowering.push_back({{}, ids.drawers[static_cast<std::size_t>(skill.target)].drawer, true});
      break;
    case TargetKind::kBlock: {
      const world::WorldState s = w.state();
      const double top = s.blocks[static_cast<std::size_t>(skill.target)].X_WB.translation().z() +
                         c.scene.objects.blocks[static_cast<std::size_t>(skill.target)].size / 2;
      release = top - t + half + k.place_clearance;
      lowering.push_back({{}, ids.blocks[static_cast<std::size_t>(skill.target)], true});
      break;
    }
    case TargetKind::kRegion:
      release = half + k.place_clearance;
      lowering.push_back({{}, ids.table, true});
      break;
  }
  ex.allow(fingers_block);
  // A carry posture from which lowering and the retreat back up are straight lines.
  ex.moveToPose(
      pose(k.carry_height), "carry",
      [&](const Vector7d& q) {
        Vector7d low;
        return ex.lineFeasible(q, pose(release), lowering, &low) && ex.lineFeasible(low, pose(k.carry_height), fingers_block);
      },
      k.carry_step_multiple);
  ex.plannerAllow(lowering);
  ex.moveLine(pose(release), c.motion.line_speed, LineMode::kContact, "lower");
  ex.gripper(false, "release");  // also re-reads the scene and drops the attachment
  ex.plannerAllow(fingers_block);
  ex.moveLine(pose(k.carry_height), c.motion.line_speed, LineMode::kContact, "retreat");
  if (c.motion.return_home) ex.moveTo(ex.home(), "home");
}

}  // namespace skillseq::skills::detail
