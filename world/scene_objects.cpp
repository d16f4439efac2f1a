#include "world/scene_objects.h"

#include "world/scene_config.h"

namespace skillseq::world {
namespace {

template <typename T>
int indexOf(const std::vector<T>& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

int SceneObjects::drawerIndex(const std::string& name) const { return indexOf(drawers, name); }
int SceneObjects::blockIndex(const std::string& name) const { return indexOf(blocks, name); }
int SceneObjects::regionIndex(const std::string& name) const { return indexOf(regions, name); }

SceneObjects defaultObjects(const SceneConfig& config) {
  const RandomizationConfig& r = config.randomization;
  SceneObjects o;
  DrawerObject d;
  d.name = "drawer";
  d.front_x = r.cabinet_front_x;
  d.y = r.cabinet_y;
  o.drawers.push_back(d);
  BlockObject b;
  b.name = "block";
  b.size = config.block.size;
  b.mass = config.block.mass;
  b.x = r.block_x;
  b.y = r.block_y;
  b.yaw = r.block_yaw;
  o.blocks.push_back(b);
  return o;
}

}  // namespace skillseq::world
