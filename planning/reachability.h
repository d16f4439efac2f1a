// Whether a sampled scene is within the arm's reach: collision-free IK for the
// poses a task needs (each handle closed and open, each block's grasp, the put
// over each opened drawer).
#pragma once

#include <cstdint>
#include <vector>

#include "planning/ik.h"
#include "planning/kinematics.h"
#include "world/world.h"

namespace skillseq::planning {

struct DrawerReachability {
  bool handle_closed{false};  ///< Tool pointing +x at the closed handle's bar.
  bool handle_open{false};    ///< Same, at the bar of the fully opened drawer.
  bool put{false};            ///< Top-down over the opened drawer's centre at carry height.
  bool all() const { return handle_closed && handle_open && put; }
};

struct SceneReachability {
  std::vector<DrawerReachability> drawers;  ///< Per drawer.
  std::vector<char> blocks;                 ///< Per block: top-down at its centre, yaw aligned.
  bool all() const;
};

/// Checks the layout of `world` (its current reset): IK with `ik` from the home
/// posture, accepted only if collision-free against the scene (the layout's
/// drawer openings for the closed handles and the blocks, every drawer fully
/// opened for the others). Rebuilds `world` (reset with the same seed) to open
/// the drawers, and leaves it reset to its original layout.
SceneReachability checkReachability(world::World& world, const Kinematics& kinematics, const IkConfig& ik);

}  // namespace skillseq::planning
