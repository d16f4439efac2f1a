#include "world/scene.h"

#include "world/error.h"

namespace skillseq::world {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

}  // namespace

Eigen::Isometry3d cabinetPose(const SceneConfig& config, const DrawerLayout& drawer) {
  return translation(drawer.front_x + config.cabinet.depth / 2, drawer.y, config.table.top_z);
}

Eigen::Isometry3d drawerPose(const SceneConfig& config, const DrawerLayout& drawer, double opening) {
  const CabinetConfig& k = config.cabinet;
  const DrawerConfig& d = config.drawer;
  const double x = k.depth / 2 - k.side_wall - d.back_gap - d.depth / 2 - opening;
  return cabinetPose(config, drawer) * translation(x, 0, d.centre_z);
}

SceneLayout sampleLayout(const SceneConfig& config, Rng& rng) {
  const SceneObjects& o = config.objects;
  SceneLayout layout;
  for (const DrawerObject& d : o.drawers) {
    DrawerLayout l;
    l.front_x = rng.uniform(d.front_x[0], d.front_x[1]);
    l.y = rng.uniform(d.y[0], d.y[1]);
    l.opening = d.open ? config.drawer.travel : 0.0;
    layout.drawers.push_back(l);
  }
  for (const BlockObject& b : o.blocks) {
    BlockLayout l;
    l.x = rng.uniform(b.x[0], b.x[1]);
    l.y = rng.uniform(b.y[0], b.y[1]);
    l.yaw = rng.uniform(b.yaw[0], b.yaw[1]);
    layout.blocks.push_back(l);
  }
  // Supports: the sampled x, y (and yaw on a block) are relative to a drawer
  // or a block; a block's support is placed before it (the loader rejects cycles).
  std::vector<char> placed(o.blocks.size(), 0);
  const double t = config.table.top_z;
  for (std::size_t pass = 0; pass < o.blocks.size(); ++pass) {
    for (std::size_t i = 0; i < o.blocks.size(); ++i) {
      if (placed[i]) continue;
      const BlockObject& b = o.blocks[i];
      BlockLayout& l = layout.blocks[i];
      switch (b.support) {
        case BlockSupport::kTable:
        case BlockSupport::kRegion:
          l.z = t + b.size / 2;
          break;
        case BlockSupport::kDrawer: {
          const DrawerLayout& d = layout.drawers[static_cast<std::size_t>(b.on)];
          const Eigen::Isometry3d X = drawerPose(config, d, d.opening);
          const DrawerConfig& dc = config.drawer;
          l.x += X.translation().x();
          l.y += X.translation().y();
          l.z = X.translation().z() - dc.height / 2 + dc.bottom + b.size / 2;
          break;
        }
        case BlockSupport::kBlock: {
          const auto below = static_cast<std::size_t>(b.on);
          if (!placed[below]) continue;
          const BlockLayout& u = layout.blocks[below];
          l.x += u.x;
          l.y += u.y;
          l.yaw += u.yaw;
          l.z = u.z + o.blocks[below].size / 2 + b.size / 2;
          break;
        }
      }
      placed[i] = 1;
    }
  }
  for (char p : placed) SKILLSEQ_DEMAND(p);
  return layout;
}

SceneLayout layoutForSeed(const SceneConfig& config, std::uint64_t seed) {
  Rng rng = Rng(seed).fork("scene");
  return sampleLayout(config, rng);
}

}  // namespace skillseq::world
