// The scripted arm sweep of `skillseq sim` (and `skillseq record --policy sim`).
#pragma once

#include <vector>

#include "world/world.h"

namespace skillseq::bench {

/// A joint-space waypoint reached with a cosine blend over `duration`.
struct SweepWaypoint {
  world::Vector7d q;
  double duration;     ///< [s] from the previous waypoint
  bool close_gripper;  ///< Gripper command while moving to it.
};

/// From the world's current (reset) posture: over the block region, across the
/// table, in front of the drawer handle, pressing on it with closed fingers,
/// and back. Postures by IK for this world's layout (seeded by its seed).
std::vector<SweepWaypoint> sweepScript(const world::World& world);

/// The servo target at time t [s] of the script started at `start`.
void sweepTarget(const std::vector<SweepWaypoint>& script, const world::Vector7d& start, double t,
                 world::Vector7d& q, world::Vector7d& qd, bool& close_gripper);

}  // namespace skillseq::bench
