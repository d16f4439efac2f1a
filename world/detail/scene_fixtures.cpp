// The scene in ODE: the table slab and the floor, each drawer's cabinet (static
// boxes) and drawer (a body on a slider, with its handle), and the blocks.
// Geoms, bodies and joints are created drawer by drawer, then block by block,
// in the task's order: ODE's results depend on creation order.
#include "world/detail/ode_util.h"
#include "world/detail/world_impl.h"

namespace skillseq::world {

using namespace detail;

namespace {
constexpr double kFloorZ = -0.93;  // base frame is 0.93 m above the floor (see the URDF)
}  // namespace

void World::Impl::buildEnvironment() {
  const SceneConfig& c = config;
  const double t = c.table.top_z;
  // Table slab and floor.
  const TableConfig& tb = c.table;
  addGeom(box(tb.x[1] - tb.x[0], tb.y[1] - tb.y[0], tb.thickness,
              translation(0, 0, 0)),
          nullptr,
          translation((tb.x[0] + tb.x[1]) / 2, (tb.y[0] + tb.y[1]) / 2, t - tb.thickness / 2),
          ids.table);
  dGeomID floor = dCreatePlane(space, 0, 0, 1, kFloorZ);
  registerGeom(floor, ids.floor, false);

  drawer_bodies.clear();
  drawer_sliders.clear();
  block_bodies.clear();
  for (std::size_t k = 0; k < c.objects.drawers.size(); ++k) {
    const int dk = static_cast<int>(k);
    for (const Shape& s : cabinetShapes(dk)) addGeom(s, nullptr, s.X_LS, ids.drawers[k].cabinet);

    // Drawer: a dynamic body on a slider toward -x.
    const DrawerConfig& d = c.drawer;
    const Eigen::Isometry3d X_WD0 = drawerPose(dk, 0.0);
    dBodyID drawer = dBodyCreate(world);
    double mass_total = d.mass + c.handle.mass;
    std::vector<std::pair<Shape, int>> drawer_shapes = drawerShapes(dk);
    // Box inertia of the drawer's outer box, with the handle mass at its bar.
    const double hx = -d.depth / 2 - c.handle.offset;
    const double com_x = c.handle.mass * hx / mass_total;
    dMass m;
    dMassSetBoxTotal(&m, d.mass, d.depth, d.width, d.height);
    dMass mh;
    dMassSetSphereTotal(&mh, c.handle.mass, c.handle.radius * 2);
    dMassTranslate(&mh, hx, 0, 0);
    dMassAdd(&m, &mh);
    dMassTranslate(&m, -m.c[0], -m.c[1], -m.c[2]);
    dBodySetMass(drawer, &m);
    if (c.physics.auto_disable) dBodySetAutoDisableFlag(drawer, 1);
    setPose(drawer, X_WD0 * translation(com_x, 0, 0));
    for (const auto& [shape, part] : drawer_shapes)
      addGeom(shape, drawer, translation(-com_x, 0, 0) * shape.X_LS, part);
    dJointID slider = dJointCreateSlider(world, nullptr);
    dJointAttach(slider, drawer, nullptr);
    dJointSetSliderAxis(slider, -1, 0, 0);
    dJointSetSliderParam(slider, dParamLoStop, 0.0);
    dJointSetSliderParam(slider, dParamHiStop, d.travel);
    const double opening = layout.drawers[k].opening;
    if (opening != 0.0) setPose(drawer, drawerPose(dk, opening) * translation(com_x, 0, 0));
    drawer_bodies.push_back(drawer);
    drawer_sliders.push_back(slider);
  }

  // Blocks: free cubes resting on the table, in a drawer or on each other.
  for (std::size_t i = 0; i < c.objects.blocks.size(); ++i) {
    const BlockObject& b = c.objects.blocks[i];
    const BlockLayout& l = layout.blocks[i];
    dBodyID block = dBodyCreate(world);
    dMass mb;
    dMassSetBoxTotal(&mb, b.mass, b.size, b.size, b.size);
    dBodySetMass(block, &mb);
    if (c.physics.auto_disable) dBodySetAutoDisableFlag(block, 1);
    Eigen::Isometry3d X_WB = translation(l.x, l.y, l.z);
    X_WB.rotate(Eigen::AngleAxisd(l.yaw, Eigen::Vector3d::UnitZ()));
    setPose(block, X_WB);
    const double s = b.size;
    addGeom(box(s, s, s, Eigen::Isometry3d::Identity()), block, Eigen::Isometry3d::Identity(), ids.blocks[i]);
    block_bodies.push_back(block);
  }
}

void World::Impl::applyDrawerControls() {
  // Coulomb friction as a zero-velocity motor, plus viscous damping.
  for (dJointID slider : drawer_sliders) {
    dJointSetSliderParam(slider, dParamVel, 0.0);
    dJointSetSliderParam(slider, dParamFMax, config.drawer.friction);
    dJointAddSliderForce(slider, -config.drawer.damping * dJointGetSliderPositionRate(slider));
  }
}

Eigen::Isometry3d World::Impl::cabinetPose(int drawer) const {
  return world::cabinetPose(config, layout.drawers[static_cast<std::size_t>(drawer)]);
}

Eigen::Isometry3d World::Impl::drawerPose(int drawer, double opening) const {
  return world::drawerPose(config, layout.drawers[static_cast<std::size_t>(drawer)], opening);
}

// Case boxes in the world frame.
std::vector<Shape> World::Impl::cabinetShapes(int drawer) const {
  const CabinetConfig& k = config.cabinet;
  const Eigen::Isometry3d X = cabinetPose(drawer);
  const double inner_h = k.height - k.top - k.bottom;
  const double inner_w = k.width - 2 * k.side_wall;
  return {
      box(k.depth, k.side_wall, k.height, X * translation(0, (k.width - k.side_wall) / 2, k.height / 2)),
      box(k.depth, k.side_wall, k.height, X * translation(0, -(k.width - k.side_wall) / 2, k.height / 2)),
      box(k.side_wall, inner_w, inner_h, X * translation((k.depth - k.side_wall) / 2, 0, k.bottom + inner_h / 2)),
      box(k.depth - k.side_wall, inner_w, k.bottom, X * translation(-k.side_wall / 2, 0, k.bottom / 2)),
      box(k.depth, k.width, k.top, X * translation(0, 0, k.height - k.top / 2)),
  };
}

// Drawer walls, bottom and handle in the drawer box frame, with their parts.
std::vector<std::pair<Shape, int>> World::Impl::drawerShapes(int drawer) const {
  const DrawerConfig& d = config.drawer;
  const HandleConfig& h = config.handle;
  const DrawerParts& p = ids.drawers[static_cast<std::size_t>(drawer)];
  const double wall_h = d.height - d.bottom;
  const double wz = d.bottom / 2;  // walls span from the bottom's top to the rim
  std::vector<std::pair<Shape, int>> out = {
      {box(d.depth, d.width, d.bottom, translation(0, 0, -(d.height - d.bottom) / 2)), p.drawer},
      {box(d.wall, d.width, wall_h, translation(-(d.depth - d.wall) / 2, 0, wz)), p.drawer},
      {box(d.wall, d.width, wall_h, translation((d.depth - d.wall) / 2, 0, wz)), p.drawer},
      {box(d.depth - 2 * d.wall, d.wall, wall_h, translation(0, (d.width - d.wall) / 2, wz)), p.drawer},
      {box(d.depth - 2 * d.wall, d.wall, wall_h, translation(0, -(d.width - d.wall) / 2, wz)), p.drawer},
  };
  Eigen::Isometry3d bar = translation(-d.depth / 2 - h.offset, 0, 0);
  bar.linear() = zTo(Eigen::Vector3d::UnitY());
  out.push_back({Shape{Shape::Type::kCapsule, Eigen::Vector3d(h.radius, h.length, 0), bar}, p.handle});
  for (double side : {-1.0, 1.0}) {
    Eigen::Isometry3d post = translation(-d.depth / 2 - h.offset / 2, side * h.length / 2, 0);
    post.linear() = zTo(Eigen::Vector3d::UnitX());
    out.push_back({Shape{Shape::Type::kCapsule, Eigen::Vector3d(h.radius, h.offset, 0), post}, p.handle});
  }
  return out;
}

std::vector<SceneShape> World::Impl::sceneShapes() const {
  std::vector<SceneShape> out;
  const TableConfig& tb = config.table;
  out.push_back({ids.table,
                 box(tb.x[1] - tb.x[0], tb.y[1] - tb.y[0], tb.thickness,
                     translation((tb.x[0] + tb.x[1]) / 2, (tb.y[0] + tb.y[1]) / 2, tb.top_z - tb.thickness / 2))});
  for (std::size_t k = 0; k < drawer_bodies.size(); ++k) {
    const int dk = static_cast<int>(k);
    for (Shape s : cabinetShapes(dk)) out.push_back({ids.drawers[k].cabinet, s});
    const Eigen::Isometry3d X_WD = drawerPose(dk, dJointGetSliderPosition(drawer_sliders[k]));
    for (auto [shape, part] : drawerShapes(dk)) {
      shape.X_LS = X_WD * shape.X_LS;
      out.push_back({part, shape});
    }
  }
  for (std::size_t i = 0; i < block_bodies.size(); ++i) {
    const double s = config.objects.blocks[i].size;
    out.push_back({ids.blocks[i], box(s, s, s, bodyPose(block_bodies[i]))});
  }
  return out;
}

}  // namespace skillseq::world
