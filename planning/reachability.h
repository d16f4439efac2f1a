// Whether a sampled scene is within the arm's reach: collision-free IK for the
// poses the task needs (handle closed and open, block grasp, put over the drawer).
#pragma once

#include <cstdint>

#include "planning/ik.h"
#include "planning/kinematics.h"
#include "world/world.h"

namespace skillseq::planning {

struct SceneReachability {
  bool handle_closed{false};  ///< Tool pointing +x at the closed handle's bar.
  bool handle_open{false};    ///< Same, at the bar of the fully opened drawer.
  bool block{false};          ///< Top-down at the block centre, yaw aligned.
  bool put{false};            ///< Top-down over the opened drawer's centre at carry height.
  bool all() const { return handle_closed && handle_open && block && put; }
};

/// Checks the layout of `world` (its current reset): IK with `ik` from the home
/// posture, accepted only if collision-free against the scene (closed drawer
/// for the closed handle and the block, fully opened drawer for the others).
/// Rebuilds `world` (reset with the same layout and seed) to open the drawer,
/// and leaves it reset to its original layout.
SceneReachability checkReachability(world::World& world, const Kinematics& kinematics, const IkConfig& ik);

}  // namespace skillseq::planning
