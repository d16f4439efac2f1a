#include "world/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/detail/ode_util.h"
#include "world/detail/world_impl.h"
#include "world/error.h"
#include "world/fnv_hash.h"

namespace skillseq::world {

using namespace detail;

// Contacts are springs of the configured stiffness and damping whatever the
// step length: ODE's soft ERP and CFM for step h (the ERP/CFM-to-spring map).
void World::Impl::setContactSoftness() {
  const double h = stepLength(), kp = config.contact.stiffness, kd = config.contact.damping;
  soft_erp = h * kp / (h * kp + kd);
  soft_cfm = 1.0 / (h * kp + kd);
}

void World::Impl::destroy() {
  if (contact_group) dJointGroupDestroy(contact_group);
  if (space) dSpaceDestroy(space);  // destroys its geoms (cleanup mode on)
  if (world) dWorldDestroy(world);
  contact_group = nullptr;
  space = nullptr;
  world = nullptr;
  bodies.clear();
  arm_bodies.clear();
  geoms.clear();
  drawer_bodies.clear();
  drawer_sliders.clear();
  block_bodies.clear();
}

void World::Impl::definePart(PartKind kind, int link, int object, std::string name) {
  parts.push_back(Part{kind, link, object, std::move(name)});
}

// Parts in build order: the robot's links, the table, the floor, each drawer's
// cabinet, drawer and handle, then each block.
void World::Impl::defineParts() {
  for (const Link& link : robot->links())
    definePart(PartKind::kRobotLink, static_cast<int>(&link - robot->links().data()), -1, link.name);
  first_env_part = static_cast<int>(parts.size());
  ids.table = static_cast<int>(parts.size());
  definePart(PartKind::kTable, -1, -1, "table");
  ids.floor = static_cast<int>(parts.size());
  definePart(PartKind::kFloor, -1, -1, "floor");
  const SceneObjects& o = config.objects;
  // One drawer: "cabinet", its name, "handle" (the paper's part names, which
  // collision pairs and recordings print); several: NAME_cabinet, NAME_handle.
  const bool one = o.drawers.size() == 1;
  for (std::size_t k = 0; k < o.drawers.size(); ++k) {
    const std::string& name = o.drawers[k].name;
    const int object = static_cast<int>(k);
    DrawerParts p;
    p.cabinet = static_cast<int>(parts.size());
    definePart(PartKind::kCabinet, -1, object, one ? "cabinet" : name + "_cabinet");
    p.drawer = static_cast<int>(parts.size());
    definePart(PartKind::kDrawer, -1, object, name);
    p.handle = static_cast<int>(parts.size());
    definePart(PartKind::kHandle, -1, object, one ? "handle" : name + "_handle");
    ids.drawers.push_back(p);
  }
  for (std::size_t i = 0; i < o.blocks.size(); ++i) {
    ids.blocks.push_back(static_cast<int>(parts.size()));
    definePart(PartKind::kBlock, -1, static_cast<int>(i), o.blocks[i].name);
  }
  ids.finger_left = robot->arm().finger_left;
  ids.finger_right = robot->arm().finger_right;
}

dGeomID World::Impl::makeGeom(const Shape& shape) {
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

void World::Impl::registerGeom(dGeomID g, int part, bool moving) {
  const unsigned long category = isRobot(part) ? (moving ? kRobotMoving : kRobotStatic)
                                               : (moving ? kEnvMoving : kEnvStatic);
  dGeomSetCategoryBits(g, category);
  dGeomSetCollideBits(g, collideBits(category));
  dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(geoms.size())));
  geoms.emplace_back(g, part);
}

// Adds a geom at X_BS relative to the body frame (or world frame if static).
void World::Impl::addGeom(const Shape& shape, dBodyID body, const Eigen::Isometry3d& X, int part) {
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

bool World::Impl::bodiesFinite() const {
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
  for (dBodyID d : drawer_bodies)
    if (!ok(d)) return false;
  for (dBodyID b : block_bodies)
    if (!ok(b)) return false;
  return true;
}

void World::Impl::freeStep(bool passed) {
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

void World::Impl::stepOnce() {
  if (free_motion == FreeMotion::kSkip && guardHolds()) {
    freeStep(false);
    return;
  }
  placeBodies();
  collisionPass();
  if (carried >= 0) {
    if (carryHolds()) {
      carryStep();
      return;
    }
    endCarry();
  }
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
  applyArmControls();
  applyDrawerControls();
  const int before = odeMessages();
  if (config.physics.stepper == "quickstep")
    dWorldQuickStep(world, stepLength());
  else
    dWorldStep(world, stepLength());
  dJointGroupEmpty(contact_group);
  readJoints();
  messages += odeMessages() - before;
  dt_units += static_cast<std::uint64_t>(step_multiple);
  ++step_count;
  updateGraspJoint();
  if (carry_rigid) updateCarry();
  if (odeMessages() != before && messages >= config.physics.max_solver_messages) {
    diverged = true;
    divergence = lastOdeMessage() + " at step " + std::to_string(step_count);
  } else if (!bodiesFinite()) {
    diverged = true;
    divergence = "a body's state is not finite or exceeds physics.max_speed at step " + std::to_string(step_count);
  }
}

void World::Impl::build(const SceneLayout& new_layout, std::uint64_t new_seed, const Vector7d& q0) {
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
  carry_rigid = config.physics.carry == "rigid";
  carried = -1;
  carry_block = -1;
  carry_still_steps = 0;
  carry_steps = 0;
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

  const Link& finger = robot->link(robot->arm().finger_left);
  const double open = (finger.upper - finger.lower) - config.control.finger_inset;
  buildRobot(q0, open);
  buildEnvironment();
  indexRobotBodies();
  hand_link = robot->link(ids.finger_left).parent;
  hand_body = link_body[static_cast<std::size_t>(hand_link)];
  readJoints();
  q_ref = q0;
  qd_ref.setZero();
  finger_ref = open;
}

WorldState World::Impl::snapshot() const {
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
  s.blocks.reserve(block_bodies.size());
  for (dBodyID b : block_bodies) {
    BlockState bs;
    bs.X_WB = bodyPose(b);
    const dReal* v = dBodyGetLinearVel(b);
    bs.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
    s.blocks.push_back(bs);
  }
  s.drawers.reserve(drawer_sliders.size());
  for (std::size_t k = 0; k < drawer_sliders.size(); ++k) {
    DrawerState ds;
    ds.X_WCabinet = cabinetPose(static_cast<int>(k));
    ds.opening = dJointGetSliderPosition(drawer_sliders[k]);
    ds.X_WDrawer = drawerPose(static_cast<int>(k), ds.opening);
    ds.handle = (ds.X_WDrawer * translation(-config.drawer.depth / 2 - config.handle.offset, 0, 0)).translation();
    s.drawers.push_back(ds);
  }
  s.touching = touching;
  s.diverged = diverged;
  s.solver_messages = messages;
  s.kinematic_steps = kinematic_steps;
  s.kinematic_links = static_cast<int>(kinematic_links);
  s.free_steps = free_steps;
  s.unchecked_steps = unchecked_steps;
  s.carry_steps = carry_steps;
  s.carried_block = carried;
  return s;
}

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
  if (layout.drawers.size() != impl_->config.objects.drawers.size() ||
      layout.blocks.size() != impl_->config.objects.blocks.size())
    throw Error("World::reset: the layout has " + std::to_string(layout.drawers.size()) + " drawers and " +
                std::to_string(layout.blocks.size()) + " blocks, the scene " +
                std::to_string(impl_->config.objects.drawers.size()) + " and " +
                std::to_string(impl_->config.objects.blocks.size()));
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
  dBodyID body = nullptr;
  if (part >= 0 && part < static_cast<int>(impl_->parts.size())) {
    const Part& p = impl_->parts[static_cast<std::size_t>(part)];
    if (p.kind == PartKind::kBlock) body = impl_->block_bodies[static_cast<std::size_t>(p.object)];
    if (p.kind == PartKind::kDrawer) body = impl_->drawer_bodies[static_cast<std::size_t>(p.object)];
  }
  if (!body) throw Error("applyForce: only blocks and drawers take external forces");
  impl_->guard_valid = false;  // the scene no longer sleeps
  if (impl_->carried >= 0 && body == impl_->block_bodies[static_cast<std::size_t>(impl_->carried)])
    impl_->endCarry();  // a kinematic body would ignore the force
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
  for (dBodyID d : impl_->drawer_bodies) addBody(d);
  for (dBodyID b : impl_->block_bodies) addBody(b);
  for (dJointID j : impl_->hinges) {
    h.add(dJointGetHingeAngle(j));
    h.add(dJointGetHingeAngleRate(j));
  }
  for (dJointID j : impl_->fingers) h.add(dJointGetSliderPosition(j));
  for (dJointID j : impl_->drawer_sliders) h.add(dJointGetSliderPosition(j));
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

std::vector<SceneShape> World::sceneShapes() const { return impl_->sceneShapes(); }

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
