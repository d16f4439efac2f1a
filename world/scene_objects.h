// The objects a task puts in the scene: drawers (each in its own cabinet),
// blocks and named table regions, with where each starts. MuJoCo's model half:
// every count the world, the predicates and the learners use is read from here.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace skillseq::world {

struct SceneConfig;

/// A drawer in its own cabinet (the scene's cabinet, drawer and handle
/// geometry). The cabinet's placement is sampled per episode.
struct DrawerObject {
  std::string name;
  std::array<double, 2> front_x{0.74, 0.80};  ///< Case front face x range [m].
  std::array<double, 2> y{-0.56, -0.48};      ///< Case centre y range [m].
  bool open{false};                           ///< Starts fully open (drawer.travel), else closed.
};

/// Where a block starts.
enum class BlockSupport { kTable, kRegion, kDrawer, kBlock };

/// A cube. x, y, yaw are its sampling ranges: absolute on the table or in a
/// region (x, y inside the region), relative to the drawer box centre inside
/// a drawer, relative to the block below on a block.
struct BlockObject {
  std::string name;
  std::array<double, 3> colour{0.12, 0.72, 0.28};  ///< RGB in [0, 1] (viewer only); the paper's block is green.
  double size{0.04};                               ///< Edge [m].
  double mass{0.1};                                ///< [kg]
  std::array<double, 2> x{0.47, 0.65};             ///< [m]
  std::array<double, 2> y{-0.22, -0.02};           ///< [m]
  std::array<double, 2> yaw{-0.7853981634, 0.7853981634};  ///< [rad]
  BlockSupport support{BlockSupport::kTable};
  int on{-1};  ///< Index of the region, drawer or block it starts on/in (-1 on the table).
};

/// A named rectangle of the table top, for at(block, region) and Put.
struct TableRegion {
  std::string name;
  std::array<double, 2> x{0.0, 0.0};  ///< [m]
  std::array<double, 2> y{0.0, 0.0};  ///< [m]
  double centreX() const { return 0.5 * (x[0] + x[1]); }
  double centreY() const { return 0.5 * (y[0] + y[1]); }
};

/// The object lists, in the order the world builds, samples and hashes them.
struct SceneObjects {
  std::vector<DrawerObject> drawers;
  std::vector<BlockObject> blocks;
  std::vector<TableRegion> regions;

  /// Index of the named object, -1 if there is none.
  int drawerIndex(const std::string& name) const;
  int blockIndex(const std::string& name) const;
  int regionIndex(const std::string& name) const;
};

/// The paper's scene: one drawer "drawer" and one block "block" with the
/// scene's randomization ranges and block size and mass.
SceneObjects defaultObjects(const SceneConfig& config);

}  // namespace skillseq::world
