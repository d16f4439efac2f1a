#include "world/world.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <map>

#include <ode/ode.h>

#include "world/detail/motion_bound.h"
#include "world/error.h"
#include "world/fnv_hash.h"

namespace skillseq::world {
namespace {

constexpr double kFloorZ = -0.93;  // base frame is 0.93 m above the floor (see the URDF)
constexpr double kPi = 3.14159265358979323846;

// ODE's handlers are process-wide; messages (such as Dantzig's "LCP internal
// error") are counted and turn the episode into a diverged one.
int g_ode_messages = 0;
std::string g_ode_last_message;

void odeMessage(int num, const char* msg, va_list ap) {
  ++g_ode_messages;
  char text[256];
  std::vsnprintf(text, sizeof text, msg, ap);
  g_ode_last_message = "ODE message " + std::to_string(num) + ": " + text;
}

[[noreturn]] void odeFatal(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw Error("ODE error " + std::to_string(num) + ": " + text);
}

void initOde() {
  struct Init {
    Init() {
      dInitODE2(0);
      dAllocateODEDataForThread(dAllocateMaskAll);
      dSetMessageHandler(&odeMessage);
      dSetErrorHandler(&odeFatal);
      dSetDebugHandler(&odeFatal);
    }
    ~Init() { dCloseODE(); }
  };
  static Init init;
}

void setPose(dBodyID body, const Eigen::Isometry3d& X) {
  dBodySetPosition(body, X.translation().x(), X.translation().y(), X.translation().z());
  dMatrix3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R[4 * r + c] = X.linear()(r, c);
  R[3] = R[7] = R[11] = 0.0;
  dBodySetRotation(body, R);
}

Eigen::Isometry3d bodyPose(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* R = dBodyGetRotation(body);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R[4 * r + c];
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

void toOde(const Eigen::Matrix3d& M, dMatrix3 R) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R[4 * r + c] = M(r, c);
  R[3] = R[7] = R[11] = 0.0;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Shape box(double sx, double sy, double sz, const Eigen::Isometry3d& X) {
  return Shape{Shape::Type::kBox, Eigen::Vector3d(sx, sy, sz), X};
}

// Rotation that maps local z onto the given world axis.
Eigen::Matrix3d zTo(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

double clampAbs(double v, double limit) { return std::clamp(v, -limit, limit); }

// Separation of two ODE AABBs (minx, maxx, miny, maxy, minz, maxz): the
// largest gap along an axis; <= 0 when they overlap.
double aabbGap(const dReal* a, const dReal* b) {
  double gap = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) gap = std::max({gap, a[2 * k] - b[2 * k + 1], b[2 * k] - a[2 * k + 1]});
  return gap;
}

// The free-motion guard needs the bound below each gap by this much [m]:
// round-off in the placement and in ODE's AABBs.
constexpr double kGuardMargin = 1e-6;

// Broad-phase classes: ODE tests category/collide bits before the AABB test,
// so the pairs the near callback would drop anyway (robot-robot, static-static,
// the fixed robot base against static parts) never reach it. ODE accepts a
// pair if either side's collide bits hold the other's category, so the table
// is symmetric. Contacts are the same as without the bits.
enum : unsigned long {
  kRobotStatic = 1u, kRobotMoving = 2u, kEnvStatic = 4u, kEnvMoving = 8u,
};
unsigned long collideBits(unsigned long category) {
  switch (category) {
    case kRobotStatic: return kEnvMoving;
    case kRobotMoving: return kEnvStatic | kEnvMoving;
    case kEnvStatic: return kRobotMoving | kEnvMoving;
    default: return kRobotStatic | kRobotMoving | kEnvStatic | kEnvMoving;
  }
}

}  // namespace

struct World::Impl {
  SceneConfig config;
  std::shared_ptr<const RobotModel> robot;
  std::vector<Part> parts;
  PartIds ids;
  int first_env_part{0};

  // ODE handles for the current episode.
  dWorldID world{nullptr};
  dSpaceID space{nullptr};
  dJointGroupID contact_group{nullptr};

  struct Body {
    dBodyID id{nullptr};
    int ref_link{-1};                                // link whose frame the body follows
    Eigen::Vector3d com{Eigen::Vector3d::Zero()};    // COM in the ref link frame
  };
  std::vector<Body> bodies;
  std::vector<int> arm_bodies;                 // bodies of the 7 arm links (not the fingers)
  std::size_t kinematic_links{0};              // arm bodies kinematic this step, from the base
  bool whole_arm_compliance{false};            // setWholeArmCompliance
  enum class ArmMode { kHybrid, kDynamic, kKinematic } arm_mode{ArmMode::kHybrid};  // physics.arm, parsed once
  Vector7d q_now{Vector7d::Zero()};            // hinge angles after the last step (read once per step)

  // Free steps (physics.free_motion skip or step): no robot part touches
  // anything and block and drawer sleep. The arm and the fingers then follow
  // their servo laws kinematically and this state, not ODE's bodies, is
  // authoritative: after a free step q_now is the servo law's value, and
  // placeBodies() puts the bodies on its FK when something reads them.
  enum class FreeMotion { kSkip, kStep, kDynamic } free_motion{FreeMotion::kSkip};
  Vector7d q_prev{Vector7d::Zero()};           // posture before the last free step
  std::array<double, 2> finger_now{}, finger_prev{};  // slider positions (opening >= 0) [m]
  bool last_step_free{false};
  mutable bool stale{false};                   // bodies not yet placed on the kinematic state
  std::uint64_t free_steps{0}, unchecked_steps{0};
  std::array<int, 2> finger_body{-1, -1};      // body index of each finger
  mutable std::vector<Eigen::Isometry3d> X_now, X_prev;  // placement buffers
  std::vector<double> touching_depth;          // deepest contact per `touching` pair, last collision pass
  std::vector<std::pair<std::pair<int, int>, double>> pass_depths;  // collision pass scratch
  // The guard of physics.free_motion skip: while every robot body's motion
  // bound since guard_q stays below its AABB gap to the scene, no robot geom's
  // box can meet a scene geom's, so ODE's broad phase would report nothing.
  detail::MotionBound motion_bound;            // per body (bodies order)
  std::vector<int> geom_body;                  // per geom: its robot body index, or -1
  bool guard_valid{false};
  Vector7d guard_q{Vector7d::Zero()};
  std::array<double, 2> guard_f{};
  std::vector<double> guard_gap;               // per body [m]
  std::uint64_t kinematic_steps{0};
  std::vector<int> link_body;                  // body index per link, -1 = static
  std::vector<Eigen::Isometry3d> X_RL;         // link frame in its body's ref link frame
  std::array<dJointID, 7> hinges{};
  std::array<dJointID, 2> fingers{};           // left, right; both positive when opening
  dJointID drawer_slider{nullptr};
  dBodyID drawer{nullptr};
  dBodyID block{nullptr};
  std::vector<std::pair<dGeomID, int>> geoms;  // geom and its part (creation order)
  std::vector<dContact> contact_buffer;

  double soft_erp{0.2}, soft_cfm{1e-5};
  int step_multiple{1};      // setStepMultiple: each step advances this many physics.dt
  std::uint64_t dt_units{0};  // physics.dt elapsed since reset (the clock, exact in dt)
  double last_free_h{0.0};   // length of the last free step (its bodies' velocities)

  double stepLength() const { return step_multiple * config.physics.dt; }

  // Contacts are springs of the configured stiffness and damping whatever the
  // step length: ODE's soft ERP and CFM for step h (the ERP/CFM-to-spring map).
  void setContactSoftness() {
    const double h = stepLength(), kp = config.contact.stiffness, kd = config.contact.damping;
    soft_erp = h * kp / (h * kp + kd);
    soft_cfm = 1.0 / (h * kp + kd);
  }
  Vector7d q_ref{Vector7d::Zero()}, qd_ref{Vector7d::Zero()};
  double finger_ref{0.0};
  double finger_travel{0.0};

  SceneLayout layout;
  std::uint64_t seed{0};
  std::uint64_t step_count{0};
  bool diverged{false};
  int messages{0};
  std::function<void(const World&)> observer;
  bool grasp_attach{false};
  dJointID grasp_joint{nullptr};
  int grasp_touch_steps{0};
  bool closing{false};
  std::vector<std::pair<int, int>> touching;         // last step, sorted
  std::map<std::pair<int, int>, ContactRecord> log;  // since clearContactLog

  void destroy() {
    if (contact_group) dJointGroupDestroy(contact_group);
    if (space) dSpaceDestroy(space);  // destroys its geoms (cleanup mode on)
    if (world) dWorldDestroy(world);
    contact_group = nullptr;
    space = nullptr;
    world = nullptr;
    bodies.clear();
    arm_bodies.clear();
    geoms.clear();
  }

  void definePart(PartKind kind, int link, std::string name) {
    parts.push_back(Part{kind, link, std::move(name)});
  }

  void defineParts() {
    for (const Link& link : robot->links())
      definePart(PartKind::kRobotLink, static_cast<int>(&link - robot->links().data()), link.name);
    first_env_part = static_cast<int>(parts.size());
    ids.table = static_cast<int>(parts.size());
    definePart(PartKind::kTable, -1, "table");
    ids.floor = static_cast<int>(parts.size());
    definePart(PartKind::kFloor, -1, "floor");
    ids.cabinet = static_cast<int>(parts.size());
    definePart(PartKind::kCabinet, -1, "cabinet");
    ids.drawer = static_cast<int>(parts.size());
    definePart(PartKind::kDrawer, -1, "drawer");
    ids.handle = static_cast<int>(parts.size());
    definePart(PartKind::kHandle, -1, "handle");
    ids.block = static_cast<int>(parts.size());
    definePart(PartKind::kBlock, -1, "block");
    ids.finger_left = robot->arm().finger_left;
    ids.finger_right = robot->arm().finger_right;
  }

  dGeomID makeGeom(const Shape& shape) {
    switch (shape.type) {
      case Shape::Type::kBox:
        return dCreateBox(space, shape.size.x(), shape.size.y(), shape.size.z());
      case Shape::Type::kCylinder:
        return dCreateCylinder(space, shape.size.x(), shape.size.y());
      case Shape::Type::kCapsule:
        return dCreateCapsule(space, shape.size.x(), shape.size.y());
      case Shape::Type::kSphere:
        return dCreateSphere(space, shape.size.x());
    }
    SKILLSEQ_DEMAND(false);
  }

  void registerGeom(dGeomID g, int part, bool moving) {
    const unsigned long category = isRobot(part) ? (moving ? kRobotMoving : kRobotStatic)
                                                 : (moving ? kEnvMoving : kEnvStatic);
    dGeomSetCategoryBits(g, category);
    dGeomSetCollideBits(g, collideBits(category));
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(geoms.size())));
    geoms.emplace_back(g, part);
  }

  // Adds a geom at X_BS relative to the body frame (or world frame if static).
  void addGeom(const Shape& shape, dBodyID body, const Eigen::Isometry3d& X, int part) {
    dGeomID g = makeGeom(shape);
    dMatrix3 R;
    toOde(X.linear(), R);
    if (body) {
      dGeomSetBody(g, body);
      dGeomSetOffsetPosition(g, X.translation().x(), X.translation().y(), X.translation().z());
      dGeomSetOffsetRotation(g, R);
    } else {
      dGeomSetPosition(g, X.translation().x(), X.translation().y(), X.translation().z());
      dGeomSetRotation(g, R);
    }
    registerGeom(g, part, body != nullptr);
  }

  void buildRobot(const Vector7d& q0, double finger0) {
    const auto& links = robot->links();
    const ArmChain& arm = robot->arm();
    link_body.assign(links.size(), -1);
    X_RL.assign(links.size(), Eigen::Isometry3d::Identity());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const Link& link = links[i];
      if (link.parent >= 0 && link.joint_type == JointType::kFixed) {
        link_body[i] = link_body[static_cast<std::size_t>(link.parent)];
        X_RL[i] = X_RL[static_cast<std::size_t>(link.parent)] * link.X_PJ;
      } else if (link.parent >= 0) {
        link_body[i] = static_cast<int>(bodies.size());
        bodies.push_back(Body{nullptr, static_cast<int>(i), Eigen::Vector3d::Zero()});
      }
    }
    // Merge the inertials of each body's links about their common COM.
    const Vector7d zero = Vector7d::Zero();
    const std::vector<Eigen::Isometry3d> X_W0 = robot->linkPoses(zero, 0.0);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      double mass = 0.0;
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < links.size(); ++i) {
        if (link_body[i] != static_cast<int>(b) || !links[i].inertial) continue;
        mass += links[i].inertial->mass;
        moment += links[i].inertial->mass * (X_RL[i] * links[i].inertial->com);
      }
      if (mass <= 0.0)
        throw Error("robot link '" + links[static_cast<std::size_t>(bodies[b].ref_link)].name +
                    "' moves but carries no mass");
      const Eigen::Vector3d com = moment / mass;
      Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < links.size(); ++i) {
        if (link_body[i] != static_cast<int>(b) || !links[i].inertial) continue;
        const Inertial& in = *links[i].inertial;
        const Eigen::Matrix3d R = X_RL[i].linear();
        const Eigen::Vector3d d = X_RL[i] * in.com - com;
        inertia += R * in.inertia * R.transpose() +
                   in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      Body& body = bodies[b];
      body.com = com;
      body.id = dBodyCreate(world);
      dMass m;
      dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                         inertia(0, 1), inertia(0, 2), inertia(1, 2));
      dBodySetMass(body.id, &m);
      const bool finger = body.ref_link == arm.finger_left || body.ref_link == arm.finger_right;
      if (config.physics.arm_gravity_compensation && !finger) dBodySetGravityMode(body.id, 0);
      if (!finger) arm_bodies.push_back(static_cast<int>(b));
      setPose(body.id, X_W0[static_cast<std::size_t>(body.ref_link)] * translation(com.x(), com.y(), com.z()));
    }
    // Geoms of every link, on its body (or static for the fixed base).
    for (std::size_t i = 0; i < links.size(); ++i) {
      const int b = link_body[i];
      for (const Shape& shape : links[i].collisions) {
        if (b < 0) {
          addGeom(shape, nullptr, X_W0[i] * shape.X_LS, static_cast<int>(i));
        } else {
          const Eigen::Vector3d& c = bodies[static_cast<std::size_t>(b)].com;
          addGeom(shape, bodies[static_cast<std::size_t>(b)].id,
                  translation(-c.x(), -c.y(), -c.z()) * X_RL[i] * shape.X_LS, static_cast<int>(i));
        }
      }
    }
    // Joints, created at q = 0 so that ODE's joint positions equal the URDF's.
    auto bodyOf = [&](int link) -> dBodyID {
      const int b = link_body[static_cast<std::size_t>(link)];
      return b < 0 ? nullptr : bodies[static_cast<std::size_t>(b)].id;
    };
    for (std::size_t j = 0; j < 7; ++j) {
      const int li = arm.joints[j];
      const Link& link = links[static_cast<std::size_t>(li)];
      const Eigen::Isometry3d& X = X_W0[static_cast<std::size_t>(li)];
      const Eigen::Vector3d axis = X.linear() * link.axis;
      dJointID h = dJointCreateHinge(world, nullptr);
      dJointAttach(h, bodyOf(li), bodyOf(link.parent));
      dJointSetHingeAnchor(h, X.translation().x(), X.translation().y(), X.translation().z());
      dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
      dJointSetHingeParam(h, dParamLoStop, link.lower);
      dJointSetHingeParam(h, dParamHiStop, link.upper);
      hinges[j] = h;
    }
    const std::array<int, 2> finger_links{arm.finger_left, arm.finger_right};
    finger_travel = links[static_cast<std::size_t>(arm.finger_left)].upper -
                    links[static_cast<std::size_t>(arm.finger_left)].lower;
    for (std::size_t f = 0; f < 2; ++f) {
      const int li = finger_links[f];
      const Link& link = links[static_cast<std::size_t>(li)];
      // Both sliders measure opening as positive: the right finger's URDF
      // range is mirrored (-travel .. 0), so its ODE axis is flipped.
      const double sign = f == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d axis = sign * (X_W0[static_cast<std::size_t>(li)].linear() * link.axis);
      dJointID s = dJointCreateSlider(world, nullptr);
      dJointAttach(s, bodyOf(li), bodyOf(link.parent));
      dJointSetSliderAxis(s, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(s, dParamLoStop, 0.0);
      dJointSetSliderParam(s, dParamHiStop, finger_travel);
      fingers[f] = s;
    }
    // Move to the initial posture; joints keep their zero references.
    const std::vector<Eigen::Isometry3d> X_Wq = robot->linkPoses(q0, finger0);
    for (const Body& body : bodies)
      setPose(body.id, X_Wq[static_cast<std::size_t>(body.ref_link)] *
                           translation(body.com.x(), body.com.y(), body.com.z()));
  }

  void buildEnvironment() {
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

    for (const Shape& s : cabinetShapes()) addGeom(s, nullptr, s.X_LS, ids.cabinet);

    // Drawer: a dynamic body on a slider toward -x.
    const DrawerConfig& d = c.drawer;
    const Eigen::Isometry3d X_WD0 = drawerPose(0.0);
    drawer = dBodyCreate(world);
    double mass_total = d.mass + c.handle.mass;
    std::vector<std::pair<Shape, int>> drawer_shapes = drawerShapes();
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
    drawer_slider = dJointCreateSlider(world, nullptr);
    dJointAttach(drawer_slider, drawer, nullptr);
    dJointSetSliderAxis(drawer_slider, -1, 0, 0);
    dJointSetSliderParam(drawer_slider, dParamLoStop, 0.0);
    dJointSetSliderParam(drawer_slider, dParamHiStop, d.travel);
    if (layout.drawer_opening != 0.0)
      setPose(drawer, drawerPose(layout.drawer_opening) * translation(com_x, 0, 0));

    // Block: a free cube resting on the table.
    block = dBodyCreate(world);
    dMass mb;
    dMassSetBoxTotal(&mb, c.block.mass, c.block.size, c.block.size, c.block.size);
    dBodySetMass(block, &mb);
    if (c.physics.auto_disable) dBodySetAutoDisableFlag(block, 1);
    Eigen::Isometry3d X_WB = translation(layout.block_x, layout.block_y, t + c.block.size / 2);
    X_WB.rotate(Eigen::AngleAxisd(layout.block_yaw, Eigen::Vector3d::UnitZ()));
    setPose(block, X_WB);
    const double s = c.block.size;
    addGeom(box(s, s, s, Eigen::Isometry3d::Identity()), block, Eigen::Isometry3d::Identity(),
            ids.block);
  }

  // Case centre at the table top, for the current layout.
  Eigen::Isometry3d cabinetPose() const {
    return translation(layout.cabinet_front_x + config.cabinet.depth / 2, layout.cabinet_y,
                       config.table.top_z);
  }

  // Drawer box centre at a given opening.
  Eigen::Isometry3d drawerPose(double opening) const {
    const CabinetConfig& k = config.cabinet;
    const DrawerConfig& d = config.drawer;
    const double x = k.depth / 2 - k.side_wall - d.back_gap - d.depth / 2 - opening;
    return cabinetPose() * translation(x, 0, d.centre_z);
  }

  // Case boxes in the world frame.
  std::vector<Shape> cabinetShapes() const {
    const CabinetConfig& k = config.cabinet;
    const Eigen::Isometry3d X = cabinetPose();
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
  std::vector<std::pair<Shape, int>> drawerShapes() const {
    const DrawerConfig& d = config.drawer;
    const HandleConfig& h = config.handle;
    const double wall_h = d.height - d.bottom;
    const double wz = d.bottom / 2;  // walls span from the bottom's top to the rim
    std::vector<std::pair<Shape, int>> out = {
        {box(d.depth, d.width, d.bottom, translation(0, 0, -(d.height - d.bottom) / 2)), ids.drawer},
        {box(d.wall, d.width, wall_h, translation(-(d.depth - d.wall) / 2, 0, wz)), ids.drawer},
        {box(d.wall, d.width, wall_h, translation((d.depth - d.wall) / 2, 0, wz)), ids.drawer},
        {box(d.depth - 2 * d.wall, d.wall, wall_h, translation(0, (d.width - d.wall) / 2, wz)), ids.drawer},
        {box(d.depth - 2 * d.wall, d.wall, wall_h, translation(0, -(d.width - d.wall) / 2, wz)), ids.drawer},
    };
    Eigen::Isometry3d bar = translation(-d.depth / 2 - h.offset, 0, 0);
    bar.linear() = zTo(Eigen::Vector3d::UnitY());
    out.push_back({Shape{Shape::Type::kCapsule, Eigen::Vector3d(h.radius, h.length, 0), bar}, ids.handle});
    for (double side : {-1.0, 1.0}) {
      Eigen::Isometry3d post = translation(-d.depth / 2 - h.offset / 2, side * h.length / 2, 0);
      post.linear() = zTo(Eigen::Vector3d::UnitX());
      out.push_back({Shape{Shape::Type::kCapsule, Eigen::Vector3d(h.radius, h.offset, 0), post}, ids.handle});
    }
    return out;
  }

  bool isRobot(int part) const { return part < first_env_part; }
  bool isGripper(int part) const { return part == ids.finger_left || part == ids.finger_right; }

  void collide(dGeomID a, dGeomID b) {
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (!ba && !bb) return;
    if (ba == bb) return;
    if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
    const int pa = geoms[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(dGeomGetData(a)))].second;
    const int pb = geoms[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(dGeomGetData(b)))].second;
    // Robot self-contact is the planner's business, and the drawer rides its slider.
    if (isRobot(pa) && isRobot(pb)) return;
    const auto pair = std::minmax(pa, pb);
    if (pair.first == ids.cabinet && (pair.second == ids.drawer || pair.second == ids.handle)) return;
    const int n = dCollide(a, b, config.contact.max_contacts, &contact_buffer[0].geom,
                           sizeof(dContact));
    if (n <= 0) return;
    const bool grip = (isGripper(pa) && (pb == ids.block || pb == ids.handle)) ||
                      (isGripper(pb) && (pa == ids.block || pa == ids.handle));
    double depth = 0.0;
    for (int i = 0; i < n; ++i) {
      dContact& ct = contact_buffer[static_cast<std::size_t>(i)];
      ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      ct.surface.mu = grip ? config.contact.mu_gripper : config.contact.mu_default;
      ct.surface.soft_erp = soft_erp;
      ct.surface.soft_cfm = soft_cfm;
      depth = std::max(depth, ct.geom.depth);
      dJointAttach(dJointCreateContact(world, contact_group, &ct), ba, bb);
    }
    pass_depths.push_back({pair, depth});
    logContact(pair, depth);
  }

  void logContact(const std::pair<int, int>& pair, double depth) {
    ContactRecord& rec = log[pair];
    if (rec.steps == 0 || rec.last_step != step_count) {
      if (rec.steps == 0) rec.first_step = step_count;
      rec.a = pair.first;
      rec.b = pair.second;
      ++rec.steps;
      rec.last_step = step_count;
    }
    rec.max_depth = std::max(rec.max_depth, depth);
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    static_cast<Impl*>(data)->collide(a, b);
  }

  void applyControls() {
    const auto& links = robot->links();
    const ControlConfig& k = config.control;
    for (std::size_t j = kinematic_links; j < 7; ++j) {  // joint j drives body j
      const Link& link = links[static_cast<std::size_t>(robot->arm().joints[j])];
      const double q = q_now[static_cast<Eigen::Index>(j)];
      const double qd = dJointGetHingeAngleRate(hinges[j]);
      const double v = qd_ref[static_cast<Eigen::Index>(j)] +
                       k.arm_gain * (q_ref[static_cast<Eigen::Index>(j)] - q);
      dJointSetHingeParam(hinges[j], dParamVel, clampAbs(v, link.velocity));
      dJointSetHingeParam(hinges[j], dParamFMax, link.effort);
      if (link.damping > 0.0) dJointAddHingeTorque(hinges[j], -link.damping * qd);
    }
    // Mimic coupling in our code (ODE has none): the left finger servos to the
    // target, the right one servos to the left (pure P; feed-forward chatters).
    const double ql = dJointGetSliderPosition(fingers[0]);
    const double qr = dJointGetSliderPosition(fingers[1]);
    dJointSetSliderParam(fingers[0], dParamVel, clampAbs(k.finger_gain * (finger_ref - ql), k.finger_max_speed));
    dJointSetSliderParam(fingers[0], dParamFMax, k.finger_force);
    dJointSetSliderParam(fingers[1], dParamVel, clampAbs(k.mimic_gain * (ql - qr), k.mimic_max_speed));
    dJointSetSliderParam(fingers[1], dParamFMax, k.mimic_force);
    // Drawer: Coulomb friction as a zero-velocity motor, plus viscous damping.
    dJointSetSliderParam(drawer_slider, dParamVel, 0.0);
    dJointSetSliderParam(drawer_slider, dParamFMax, config.drawer.friction);
    dJointAddSliderForce(drawer_slider, -config.drawer.damping * dJointGetSliderPositionRate(drawer_slider));
  }

  std::string divergence;  // why the world diverged, empty if it did not

  void updateGraspJoint() {
    if (!grasp_attach) return;
    if (!closing) {
      if (grasp_joint) dJointDestroy(grasp_joint);
      grasp_joint = nullptr;
      grasp_touch_steps = 0;
      return;
    }
    if (grasp_joint) return;
    auto touches = [&](int finger) {
      return std::binary_search(touching.begin(), touching.end(),
                                std::make_pair(std::min(finger, ids.block), std::max(finger, ids.block)));
    };
    grasp_touch_steps = touches(ids.finger_left) && touches(ids.finger_right) ? grasp_touch_steps + 1 : 0;
    if (grasp_touch_steps >= 3) {
      const int hand = link_body[static_cast<std::size_t>(robot->link(ids.finger_left).parent)];
      grasp_joint = dJointCreateFixed(world, nullptr);
      dJointAttach(grasp_joint, block, bodies[static_cast<std::size_t>(hand)].id);
      dJointSetFixed(grasp_joint);
    }
  }

  bool bodiesFinite() const {
    auto ok = [&](dBodyID b) {
      const dReal* p = dBodyGetPosition(b);
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double spin = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      return speed <= config.physics.max_speed && spin <= 50.0 * config.physics.max_speed;
    };
    for (const Body& b : bodies)
      if (!ok(b.id)) return false;
    return ok(drawer) && ok(block);
  }

  // Whether the arm must be dynamic on this step: a robot part touches
  // something, other than the fingers holding a block that touches nothing
  // else (carrying it in the air). Contacts with the world, the drawer or a
  // block on a support need the motors' force limits and stalls.
  bool armNeedsDynamics() const {
    bool block_held = false, block_supported = false;
    for (const auto& [a, b] : touching) {
      const bool ra = isRobot(a), rb = isRobot(b);
      if (!ra && !rb) {
        if (a == ids.block || b == ids.block) block_supported = true;
        continue;
      }
      const int link = ra ? a : b, other = ra ? b : a;
      if (ra && rb) continue;
      if (!isGripper(link) || other != ids.block) return true;
      block_held = true;
    }
    return block_held && block_supported;
  }

  void readJoints() {
    for (std::size_t j = 0; j < 7; ++j) q_now[static_cast<Eigen::Index>(j)] = dJointGetHingeAngle(hinges[j]);
  }

  // The servo law's next joint position, per joint: what a dynamic arm
  // tracking the targets would reach without load.
  Vector7d servoStep() const {
    const auto& links = robot->links();
    const double h = stepLength();
    Vector7d q_next;
    for (std::size_t j = 0; j < 7; ++j) {
      const Link& link = links[static_cast<std::size_t>(robot->arm().joints[j])];
      const auto i = static_cast<Eigen::Index>(j);
      const double q = q_now[i];
      const double v = clampAbs(qd_ref[i] + config.control.arm_gain * (q_ref[i] - q), link.velocity);
      q_next[i] = std::clamp(q + h * v, link.lower, link.upper);
    }
    return q_next;
  }

  // Makes the first `count` arm bodies (from the base) kinematic with the
  // velocities that carry them onto FK(q_next) in one step (finite rotation:
  // the rotation lands exactly), the others dynamic. Velocities, not poses:
  // contacts read body velocities.
  void setKinematicLinks(std::size_t count) {
    const double h = stepLength();
    const std::vector<Eigen::Isometry3d> X_WL =
        count > 0 ? robot->linkPoses(servoStep(), 0.0) : std::vector<Eigen::Isometry3d>{};
    for (std::size_t i = 0; i < arm_bodies.size(); ++i) {
      const Body& body = bodies[static_cast<std::size_t>(arm_bodies[i])];
      if (i >= count) {
        if (i < kinematic_links) {
          dBodySetDynamic(body.id);  // re-applies the stored mass
          dBodySetFiniteRotationMode(body.id, 0);
        }
        continue;
      }
      const Eigen::Isometry3d X_des =
          X_WL[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
      const Eigen::Isometry3d X = bodyPose(body.id);
      const Eigen::Vector3d v = (X_des.translation() - X.translation()) / h;
      const Eigen::AngleAxisd turn(X_des.linear() * X.linear().transpose());
      const Eigen::Vector3d w = turn.axis() * (turn.angle() / h);
      if (i >= kinematic_links) {
        dBodySetKinematic(body.id);
        dBodySetFiniteRotationMode(body.id, 1);
        dBodySetFiniteRotationAxis(body.id, 0, 0, 0);
      }
      dBodySetLinearVel(body.id, v.x(), v.y(), v.z());
      dBodySetAngularVel(body.id, w.x(), w.y(), w.z());
    }
    kinematic_links = count;
    if (count == arm_bodies.size()) ++kinematic_steps;
  }

  // The contact pass: every pair ODE's broad phase reports, sorted, with the
  // deepest contact of each part pair.
  void collisionPass() {
    pass_depths.clear();
    dSpaceCollide(space, this, &nearCallback);
    std::sort(pass_depths.begin(), pass_depths.end());
    touching.clear();
    touching_depth.clear();
    for (const auto& [pair, depth] : pass_depths) {
      if (!touching.empty() && touching.back() == pair) {
        touching_depth.back() = std::max(touching_depth.back(), depth);
        continue;
      }
      touching.push_back(pair);
      touching_depth.push_back(depth);
    }
  }

  // Whether this step is free (see free_motion), after its contact pass.
  bool freeEligible() const {
    if (free_motion == FreeMotion::kDynamic || arm_mode == ArmMode::kDynamic) return false;
    if (grasp_joint || dBodyIsEnabled(block) || dBodyIsEnabled(drawer)) return false;
    for (const auto& [a, b] : touching)
      if (isRobot(a) || isRobot(b)) return false;
    return true;
  }

  // The fingers' servo law (applyControls' motors, unloaded): the left one
  // toward the target, the right one toward the left.
  std::array<double, 2> fingerStep() const {
    const ControlConfig& k = config.control;
    const double h = stepLength();
    const double ql = finger_now[0], qr = finger_now[1];
    const double vl = clampAbs(k.finger_gain * (finger_ref - ql), k.finger_max_speed);
    const double vr = clampAbs(k.mimic_gain * (ql - qr), k.mimic_max_speed);
    return {std::clamp(ql + h * vl, 0.0, finger_travel), std::clamp(qr + h * vr, 0.0, finger_travel)};
  }

  void freeStep(bool passed) {
    if (!last_step_free) {  // after a dynamic step the sliders hold the fingers' state
      finger_now = {dJointGetSliderPosition(fingers[0]), dJointGetSliderPosition(fingers[1])};
    }
    if (!passed) {
      // The contact log as a pass would have kept it: the scene is asleep, so
      // the pairs touching (all scene-scene) and their depths are unchanged.
      for (std::size_t i = 0; i < touching.size(); ++i) logContact(touching[i], touching_depth[i]);
    }
    q_prev = q_now;
    finger_prev = finger_now;
    q_now = servoStep();
    finger_now = fingerStep();
    last_free_h = stepLength();
    dt_units += static_cast<std::uint64_t>(step_multiple);
    ++step_count;
    ++kinematic_steps;
    ++free_steps;
    if (!passed) ++unchecked_steps;
    kinematic_links = arm_bodies.size();
    updateGraspJoint();
    stale = true;
    last_step_free = true;
    if (free_motion == FreeMotion::kStep) placeBodies();
  }

  // Puts the robot's bodies on FK of the kinematic state, kinematic, with the
  // velocities of the last free step. A pure function of (q_prev, q_now,
  // finger_prev, finger_now): placing once or after every step is the same.
  void placeBodies() const {
    if (!stale) return;
    stale = false;
    const double h = last_free_h;
    robot->linkPoses(q_now, finger_now[0], -finger_now[1], X_now);
    robot->linkPoses(q_prev, finger_prev[0], -finger_prev[1], X_prev);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Body& body = bodies[b];
      const Eigen::Isometry3d X = X_now[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
      const Eigen::Isometry3d X_old = X_prev[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
      if (!dBodyIsKinematic(body.id)) {
        dBodySetKinematic(body.id);
        // Arm links as setKinematicLinks leaves them, should a contact step keep them kinematic.
        const bool finger = static_cast<int>(b) == finger_body[0] || static_cast<int>(b) == finger_body[1];
        if (!finger) {
          dBodySetFiniteRotationMode(body.id, 1);
          dBodySetFiniteRotationAxis(body.id, 0, 0, 0);
        }
      }
      setPose(body.id, X);
      const Eigen::Vector3d v = (X.translation() - X_old.translation()) / h;
      const Eigen::AngleAxisd turn(X.linear() * X_old.linear().transpose());
      const Eigen::Vector3d w = turn.axis() * (turn.angle() / h);
      dBodySetLinearVel(body.id, v.x(), v.y(), v.z());
      dBodySetAngularVel(body.id, w.x(), w.y(), w.z());
    }
  }

  // Gaps from every robot body's geoms to the scene's, at the placed posture
  // (AABBs fresh from this step's contact pass).
  void setGuard() {
    guard_gap.assign(bodies.size(), std::numeric_limits<double>::infinity());
    std::vector<std::array<dReal, 6>> scene_boxes;
    for (const auto& [g, part] : geoms) {
      if (isRobot(part)) continue;
      std::array<dReal, 6> box{};
      dGeomGetAABB(g, box.data());
      scene_boxes.push_back(box);
    }
    for (std::size_t i = 0; i < geoms.size(); ++i) {
      const int b = geom_body[i];
      if (b < 0) continue;
      dReal box[6];
      dGeomGetAABB(geoms[i].first, box);
      double& gap = guard_gap[static_cast<std::size_t>(b)];
      for (const auto& other : scene_boxes) gap = std::min(gap, aabbGap(box, other.data()));
    }
    guard_q = q_now;
    guard_f = finger_now;
    guard_valid = true;
  }

  bool guardHolds() const {
    if (!guard_valid) return false;
    const Vector7d dq = (q_now - guard_q).cwiseAbs();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const double ds = static_cast<int>(b) == finger_body[0]   ? std::abs(finger_now[0] - guard_f[0])
                        : static_cast<int>(b) == finger_body[1] ? std::abs(finger_now[1] - guard_f[1])
                                                                : 0.0;
      if (motion_bound.displacement(b, dq, ds) + kGuardMargin >= guard_gap[b]) return false;
    }
    return true;
  }

  void stepOnce() {
    if (free_motion == FreeMotion::kSkip && guardHolds()) {
      freeStep(false);
      return;
    }
    placeBodies();
    collisionPass();
    if (freeEligible()) {
      dJointGroupEmpty(contact_group);  // ODE does not step: the scene-scene contacts go unused
      // After a free step the bodies sit exactly on FK of the kinematic state,
      // the posture the bound is measured from.
      if (free_motion == FreeMotion::kSkip && last_step_free) setGuard();
      freeStep(true);
      return;
    }
    guard_valid = false;
    last_step_free = false;
    for (int f : finger_body) {  // placed kinematic by free steps
      const dBodyID finger = bodies[static_cast<std::size_t>(f)].id;
      if (dBodyIsKinematic(finger)) dBodySetDynamic(finger);
    }
    if (arm_mode == ArmMode::kKinematic || (arm_mode == ArmMode::kHybrid && !armNeedsDynamics()))
      setKinematicLinks(arm_bodies.size());
    else if (arm_mode == ArmMode::kHybrid && !whole_arm_compliance)
      setKinematicLinks(arm_bodies.size() - static_cast<std::size_t>(config.physics.contact_dynamic_links));
    else
      setKinematicLinks(0);
    applyControls();
    const int before = g_ode_messages;
    if (config.physics.stepper == "quickstep")
      dWorldQuickStep(world, stepLength());
    else
      dWorldStep(world, stepLength());
    dJointGroupEmpty(contact_group);
    readJoints();
    messages += g_ode_messages - before;
    dt_units += static_cast<std::uint64_t>(step_multiple);
    ++step_count;
    updateGraspJoint();
    if (g_ode_messages != before && messages >= config.physics.max_solver_messages) {
      diverged = true;
      divergence = g_ode_last_message + " at step " + std::to_string(step_count);
    } else if (!bodiesFinite()) {
      diverged = true;
      divergence = "a body's state is not finite or exceeds physics.max_speed at step " + std::to_string(step_count);
    }
  }

  void build(const SceneLayout& new_layout, std::uint64_t new_seed, const Vector7d& q0) {
    initOde();
    destroy();
    layout = new_layout;
    seed = new_seed;
    step_count = 0;
    diverged = false;
    divergence.clear();
    grasp_joint = nullptr;  // destroyed with the old world
    grasp_touch_steps = 0;
    closing = false;
    messages = 0;
    kinematic_links = 0;
    kinematic_steps = 0;
    whole_arm_compliance = false;
    arm_mode = config.physics.arm == "dynamic"     ? ArmMode::kDynamic
               : config.physics.arm == "kinematic" ? ArmMode::kKinematic
                                                   : ArmMode::kHybrid;
    free_motion = config.physics.free_motion == "step"      ? FreeMotion::kStep
                  : config.physics.free_motion == "dynamic" ? FreeMotion::kDynamic
                                                            : FreeMotion::kSkip;
    last_step_free = false;
    stale = false;
    guard_valid = false;
    free_steps = 0;
    unchecked_steps = 0;
    touching_depth.clear();
    touching.clear();
    log.clear();
    dRandSetSeed(static_cast<unsigned long>(seed & 0xFFFFFFFFULL));
    world = dWorldCreate();
    const PhysicsConfig& ph = config.physics;
    dWorldSetGravity(world, 0, 0, ph.gravity);
    dWorldSetERP(world, ph.erp);  // before any joint: joint stops copy these
    dWorldSetCFM(world, ph.cfm);
    dWorldSetAutoDisableFlag(world, 0);
    dWorldSetQuickStepNumIterations(world, ph.quickstep_iterations);
    if (ph.broad_phase == "hash")
      space = dHashSpaceCreate(nullptr);
    else if (ph.broad_phase == "sap")
      space = dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
    else
      space = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space, 1);
    contact_group = dJointGroupCreate(0);
    contact_buffer.assign(static_cast<std::size_t>(config.contact.max_contacts), dContact{});
    step_multiple = 1;
    dt_units = 0;
    setContactSoftness();

    const double open = finger_travel_or_default() - config.control.finger_inset;
    buildRobot(q0, open);
    buildEnvironment();
    indexRobotBodies();
    readJoints();
    q_ref = q0;
    qd_ref.setZero();
    finger_ref = open;
  }

  // Which body each geom and finger rides on, and the motion bound per body
  // (the robot is the same at every reset: the bound is computed once).
  void indexRobotBodies() {
    const ArmChain& arm = robot->arm();
    finger_body = {link_body[static_cast<std::size_t>(arm.finger_left)],
                   link_body[static_cast<std::size_t>(arm.finger_right)]};
    geom_body.assign(geoms.size(), -1);
    for (std::size_t i = 0; i < geoms.size(); ++i) {
      const dBodyID body = dGeomGetBody(geoms[i].first);
      if (!body || !isRobot(geoms[i].second)) continue;
      for (std::size_t b = 0; b < bodies.size(); ++b)
        if (bodies[b].id == body) geom_body[i] = static_cast<int>(b);
    }
    if (motion_bound.bodies() == bodies.size()) return;
    std::vector<detail::MotionBound::Body> spec(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      spec[b].ref_link = bodies[b].ref_link;
      for (std::size_t i = 0; i < link_body.size(); ++i)
        if (link_body[i] == static_cast<int>(b)) spec[b].links.push_back(static_cast<int>(i));
    }
    motion_bound = detail::MotionBound(*robot, spec);
  }

  double finger_travel_or_default() const {
    const Link& l = robot->link(robot->arm().finger_left);
    return l.upper - l.lower;
  }

  WorldState snapshot() const {
    placeBodies();
    WorldState s;
    s.step = step_count;
    s.time = static_cast<double>(dt_units) * config.physics.dt;
    for (std::size_t j = 0; j < 7; ++j) {
      s.q[static_cast<Eigen::Index>(j)] = dJointGetHingeAngle(hinges[j]);
      s.qd[static_cast<Eigen::Index>(j)] = dJointGetHingeAngleRate(hinges[j]);
    }
    s.finger_left = dJointGetSliderPosition(fingers[0]);
    s.finger_right = dJointGetSliderPosition(fingers[1]);
    s.X_WT = linkPose(robot->arm().tcp);
    s.X_WBlock = bodyPose(block);
    const dReal* v = dBodyGetLinearVel(block);
    s.block_velocity = Eigen::Vector3d(v[0], v[1], v[2]);
    s.X_WCabinet = cabinetPose();
    s.drawer_opening = dJointGetSliderPosition(drawer_slider);
    s.X_WDrawer = drawerPose(s.drawer_opening);
    s.handle = (s.X_WDrawer * translation(-config.drawer.depth / 2 - config.handle.offset, 0, 0)).translation();
    s.touching = touching;
    s.diverged = diverged;
    s.solver_messages = messages;
    s.kinematic_steps = kinematic_steps;
    s.kinematic_links = static_cast<int>(kinematic_links);
    s.free_steps = free_steps;
    s.unchecked_steps = unchecked_steps;
    return s;
  }

  Eigen::Isometry3d linkPose(int link) const {
    const int b = link_body[static_cast<std::size_t>(link)];
    if (b < 0) return X_RL[static_cast<std::size_t>(link)];
    const Body& body = bodies[static_cast<std::size_t>(b)];
    return bodyPose(body.id) * translation(-body.com.x(), -body.com.y(), -body.com.z()) *
           X_RL[static_cast<std::size_t>(link)];
  }
};

World::World(const SceneConfig& config)
    : World(std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(config.robot)), config) {}

World::World(std::shared_ptr<const RobotModel> robot, const SceneConfig& config)
    : impl_(std::make_unique<Impl>()) {
  SKILLSEQ_DEMAND(robot != nullptr);
  impl_->config = config;
  impl_->robot = std::move(robot);
  impl_->defineParts();
  reset(0);
}

World::~World() {
  if (impl_) impl_->destroy();
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::reset(std::uint64_t seed) {
  Vector7d home;
  for (int j = 0; j < 7; ++j) home[j] = impl_->config.control.home[static_cast<std::size_t>(j)];
  reset(layoutForSeed(impl_->config, seed), seed, home);
}

void World::reset(const SceneLayout& layout, std::uint64_t seed, const Vector7d& q0) {
  impl_->build(layout, seed, q0);
}

void World::setArmTarget(const Vector7d& q, const Vector7d& qd) {
  impl_->q_ref = q;
  impl_->qd_ref = qd;
}

void World::setGripperTarget(double finger_q) {
  const double inset = impl_->config.control.finger_inset;
  impl_->finger_ref = std::clamp(finger_q, inset, impl_->finger_travel - inset);
  impl_->closing = impl_->finger_ref < impl_->finger_travel / 2;
}

void World::openGripper() { setGripperTarget(impl_->finger_travel); }
void World::closeGripper() { setGripperTarget(0.0); }
void World::setGraspAttach(bool enabled) { impl_->grasp_attach = enabled; }
void World::setWholeArmCompliance(bool enabled) { impl_->whole_arm_compliance = enabled; }

void World::setStepMultiple(int multiple) {
  if (multiple < 1) throw Error("World::setStepMultiple: the multiple must be >= 1 (got " + std::to_string(multiple) + ")");
  impl_->step_multiple = multiple;
  impl_->setContactSoftness();
}

int World::stepMultiple() const { return impl_->step_multiple; }
bool World::graspAttached() const { return impl_->grasp_joint != nullptr; }
double World::fingerTravel() const { return impl_->finger_travel; }

void World::applyForce(int part, const Eigen::Vector3d& force) {
  dBodyID body = part == impl_->ids.block    ? impl_->block
                 : part == impl_->ids.drawer ? impl_->drawer
                                             : nullptr;
  if (!body) throw Error("applyForce: only the block and the drawer take external forces");
  impl_->guard_valid = false;  // the scene no longer sleeps
  dBodyEnable(body);  // a sleeping body ignores forces
  dBodyAddForce(body, force.x(), force.y(), force.z());
}

void World::step(int n) {
  for (int i = 0; i < n && !impl_->diverged; ++i) {
    impl_->stepOnce();
    if (impl_->observer) impl_->observer(*this);
  }
}

void World::setStepObserver(std::function<void(const World&)> observer) {
  impl_->observer = std::move(observer);
}

WorldState World::state() const { return impl_->snapshot(); }

StageFlags World::stages() const {
  return evaluateStages(impl_->snapshot(), impl_->config, impl_->ids);
}

const SceneLayout& World::layout() const { return impl_->layout; }
std::uint64_t World::seed() const { return impl_->seed; }

std::uint64_t World::stateHash() const {
  impl_->placeBodies();
  FnvHash h;
  auto addBody = [&](dBodyID b) {
    h.addBytes(dBodyGetPosition(b), 3 * sizeof(dReal));
    h.addBytes(dBodyGetQuaternion(b), 4 * sizeof(dReal));
    h.addBytes(dBodyGetLinearVel(b), 3 * sizeof(dReal));
    h.addBytes(dBodyGetAngularVel(b), 3 * sizeof(dReal));
  };
  for (const auto& body : impl_->bodies) addBody(body.id);
  addBody(impl_->drawer);
  addBody(impl_->block);
  for (dJointID j : impl_->hinges) {
    h.add(dJointGetHingeAngle(j));
    h.add(dJointGetHingeAngleRate(j));
  }
  for (dJointID j : impl_->fingers) h.add(dJointGetSliderPosition(j));
  h.add(dJointGetSliderPosition(impl_->drawer_slider));
  h.add(impl_->step_count);
  return h.value();
}

const std::vector<Part>& World::parts() const { return impl_->parts; }
const PartIds& World::partIds() const { return impl_->ids; }

int World::partIndex(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->parts.size(); ++i)
    if (impl_->parts[i].name == name) return static_cast<int>(i);
  throw Error("the world has no part named '" + std::string(name) + "'");
}

bool World::isRobotPart(int part) const { return impl_->isRobot(part); }

const std::vector<std::pair<int, int>>& World::touching() const { return impl_->touching; }

bool World::diverged() const { return impl_->diverged; }
const std::string& World::divergence() const { return impl_->divergence; }

Vector7d World::jointPositions() const { return impl_->q_now; }

std::array<double, 2> World::fingerPositions() const {
  if (impl_->last_step_free) return impl_->finger_now;
  return {dJointGetSliderPosition(impl_->fingers[0]), dJointGetSliderPosition(impl_->fingers[1])};
}

std::vector<ContactRecord> World::contactLog() const {
  std::vector<ContactRecord> out;
  out.reserve(impl_->log.size());
  for (const auto& [key, rec] : impl_->log) out.push_back(rec);
  return out;
}

void World::clearContactLog() { impl_->log.clear(); }

std::vector<SceneShape> World::sceneShapes() const {
  std::vector<SceneShape> out;
  const TableConfig& tb = impl_->config.table;
  out.push_back({impl_->ids.table,
                 box(tb.x[1] - tb.x[0], tb.y[1] - tb.y[0], tb.thickness,
                     translation((tb.x[0] + tb.x[1]) / 2, (tb.y[0] + tb.y[1]) / 2, tb.top_z - tb.thickness / 2))});
  for (Shape s : impl_->cabinetShapes()) out.push_back({impl_->ids.cabinet, s});
  const Eigen::Isometry3d X_WD = impl_->drawerPose(dJointGetSliderPosition(impl_->drawer_slider));
  for (auto [shape, part] : impl_->drawerShapes()) {
    shape.X_LS = X_WD * shape.X_LS;
    out.push_back({part, shape});
  }
  const double s = impl_->config.block.size;
  out.push_back({impl_->ids.block, box(s, s, s, bodyPose(impl_->block))});
  return out;
}

std::vector<Eigen::Isometry3d> World::linkPoses() const {
  impl_->placeBodies();
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < impl_->robot->links().size(); ++i)
    out.push_back(impl_->linkPose(static_cast<int>(i)));
  return out;
}

const SceneConfig& World::config() const { return impl_->config; }
const RobotModel& World::robot() const { return *impl_->robot; }
std::shared_ptr<const RobotModel> World::robotPtr() const { return impl_->robot; }

}  // namespace skillseq::world
