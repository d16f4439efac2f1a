#include "world/stages.h"

#include <algorithm>
#include <cmath>

namespace skillseq::world {

bool touching(const WorldState& s, int a, int b) {
  const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
  return std::binary_search(s.touching.begin(), s.touching.end(), key);
}

bool drawerOpen(const WorldState& s, const SceneConfig& c) {
  return s.drawer_opening >= c.stages.drawer_open;
}

bool drawerClosed(const WorldState& s, const SceneConfig& c) {
  return s.drawer_opening <= c.stages.drawer_closed;
}

bool blockGrasped(const WorldState& s, const SceneConfig& c, const PartIds& p) {
  if (!touching(s, p.block, p.finger_left) || !touching(s, p.block, p.finger_right)) return false;
  const double half = c.block.size / 2;
  // Lowest corner of the (possibly tilted) cube.
  const Eigen::Matrix3d& R = s.X_WBlock.linear();
  const double reach = half * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
  const double bottom = s.X_WBlock.translation().z() - reach;
  if (bottom < c.table.top_z + c.stages.lift_height) return false;
  // Between the fingers: the block centre sits near the tool point.
  return (s.X_WBlock.translation() - s.X_WT.translation()).norm() < 0.05;
}

bool blockInDrawer(const WorldState& s, const SceneConfig& c, const PartIds& p) {
  if (touching(s, p.block, p.finger_left) || touching(s, p.block, p.finger_right)) return false;
  const DrawerConfig& d = c.drawer;
  const Eigen::Isometry3d X_DB = s.X_WDrawer.inverse() * s.X_WBlock;
  const double half = c.block.size / 2;
  const double m = c.stages.inside_margin;
  const double floor_z = -d.height / 2 + d.bottom;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local(corner & 1 ? half : -half, corner & 2 ? half : -half,
                                corner & 4 ? half : -half);
    const Eigen::Vector3d v = X_DB * local;
    if (std::abs(v.x()) > d.depth / 2 - d.wall - m) return false;
    if (std::abs(v.y()) > d.width / 2 - d.wall - m) return false;
    if (v.z() < floor_z - 0.005) return false;
    // Every corner below the wall tops (the rims): in the drawer, not on or above it.
    if (v.z() >= d.height / 2) return false;
  }
  // At rest: a block still falling, sliding or bouncing has not been put away yet.
  return s.block_velocity.norm() < c.stages.rest_speed;
}

bool blockOffTable(const WorldState& s, const SceneConfig& c) {
  const Eigen::Vector3d b = s.X_WBlock.translation();
  return b.z() < c.table.top_z - c.stages.off_table_drop;
}

StageFlags evaluateStages(const WorldState& s, const SceneConfig& c, const PartIds& p) {
  StageFlags f;
  f.drawer_open = drawerOpen(s, c);
  f.block_grasped = blockGrasped(s, c, p);
  f.block_in_drawer = blockInDrawer(s, c, p);
  f.task_done = f.block_in_drawer && drawerClosed(s, c);
  f.block_off_table = blockOffTable(s, c);
  f.diverged = s.diverged;
  return f;
}

}  // namespace skillseq::world
