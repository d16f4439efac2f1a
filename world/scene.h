// One episode's layout, sampled from the objects' ranges: MuJoCo's data half
// at reset (every object's starting pose), built by World::reset.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "world/rng.h"
#include "world/scene_config.h"

namespace skillseq::world {

/// A cabinet's placement and its drawer's opening.
struct DrawerLayout {
  double front_x{0.77};  ///< x of the case's front face [m].
  double y{-0.52};       ///< y of the case's centre [m].
  double opening{0.0};   ///< Initial slider position [m].
};

/// A block's starting pose: centre and yaw about z.
struct BlockLayout {
  double x{0.56}, y{-0.12}, z{0.0};  ///< Centre [m].
  double yaw{0.0};                   ///< [rad]
};

struct SceneLayout {
  std::vector<DrawerLayout> drawers;  ///< One per SceneObjects::drawers, same order.
  std::vector<BlockLayout> blocks;    ///< One per SceneObjects::blocks, same order.
};

/// Draws a layout uniformly from the ranges of `config.objects`: every
/// cabinet's front x and centre y in drawer order, then every block's x, y
/// and yaw in block order (one stream, so adding nothing changes nothing).
/// Blocks in a drawer or on a block are placed relative to it.
SceneLayout sampleLayout(const SceneConfig& config, Rng& rng);

/// The layout of episode `seed`: sampleLayout on Rng(seed).fork("scene").
SceneLayout layoutForSeed(const SceneConfig& config, std::uint64_t seed);

/// Case centre at the table top for a cabinet placement.
Eigen::Isometry3d cabinetPose(const SceneConfig& config, const DrawerLayout& drawer);
/// Drawer box centre of that cabinet's drawer at slider position `opening`.
Eigen::Isometry3d drawerPose(const SceneConfig& config, const DrawerLayout& drawer, double opening);

}  // namespace skillseq::world
