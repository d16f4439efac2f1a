// World's private state and the declarations of its parts, one file each:
// world.cpp (building, stepping, state), robot_bodies.cpp (the arm and the
// fingers in ODE), scene_fixtures.cpp (table, cabinets, drawers, blocks),
// contacts.cpp (the contact pass and the free-motion guard),
// grasp_assist.cpp (grasp.mode attach) and rigid_carry.cpp (physics.carry).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ode/ode.h>

#include "world/detail/motion_bound.h"
#include "world/world.h"

namespace skillseq::world {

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
  // anything and every block and drawer sleeps. The arm and the fingers then
  // follow their servo laws kinematically and this state, not ODE's bodies, is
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
  std::vector<dBodyID> drawer_bodies;          // per drawer
  std::vector<dJointID> drawer_sliders;        // per drawer
  std::vector<dBodyID> block_bodies;           // per block
  std::vector<std::pair<dGeomID, int>> geoms;  // geom and its part (creation order)
  std::vector<dContact> contact_buffer;

  double soft_erp{0.2}, soft_cfm{1e-5};
  int step_multiple{1};      // setStepMultiple: each step advances this many physics.dt
  std::uint64_t dt_units{0};  // physics.dt elapsed since reset (the clock, exact in dt)
  double last_free_h{0.0};   // length of the last free step (its bodies' velocities)
  Vector7d q_ref{Vector7d::Zero()}, qd_ref{Vector7d::Zero()};
  double finger_ref{0.0};
  double finger_travel{0.0};

  SceneLayout layout;
  std::uint64_t seed{0};
  std::uint64_t step_count{0};
  bool diverged{false};
  std::string divergence;  // why the world diverged, empty if it did not
  int messages{0};
  std::function<void(const World&)> observer;
  bool grasp_attach{false};
  dJointID grasp_joint{nullptr};
  int grasp_touch_steps{0};
  bool closing{false};
  std::vector<std::pair<int, int>> touching;         // last step, sorted
  std::map<std::pair<int, int>, ContactRecord> log;  // since clearContactLog

  double stepLength() const { return step_multiple * config.physics.dt; }
  bool isRobot(int part) const { return part < first_env_part; }
  bool isGripper(int part) const { return part == ids.finger_left || part == ids.finger_right; }
  bool isBlock(int part) const { return part >= 0 && parts[static_cast<std::size_t>(part)].kind == PartKind::kBlock; }
  bool isHandle(int part) const { return part >= 0 && parts[static_cast<std::size_t>(part)].kind == PartKind::kHandle; }

  // world.cpp: building, stepping, reading the state.
  void setContactSoftness();
  void destroy();
  void definePart(PartKind kind, int link, int object, std::string name);
  void defineParts();
  dGeomID makeGeom(const Shape& shape);
  void registerGeom(dGeomID g, int part, bool moving);
  void addGeom(const Shape& shape, dBodyID body, const Eigen::Isometry3d& X, int part);
  bool bodiesFinite() const;
  void freeStep(bool passed);
  void stepOnce();
  void build(const SceneLayout& new_layout, std::uint64_t new_seed, const Vector7d& q0);
  WorldState snapshot() const;

  // robot_bodies.cpp: the arm and the fingers.
  void buildRobot(const Vector7d& q0, double finger0);
  void indexRobotBodies();
  void applyArmControls();
  void readJoints();
  Vector7d servoStep() const;
  void setKinematicLinks(std::size_t count);
  std::array<double, 2> fingerStep() const;
  void placeBodies() const;
  Eigen::Isometry3d linkPose(int link) const;

  // scene_fixtures.cpp: table, floor, cabinets, drawers and blocks.
  void buildEnvironment();
  void applyDrawerControls();
  Eigen::Isometry3d cabinetPose(int drawer) const;
  Eigen::Isometry3d drawerPose(int drawer, double opening) const;
  std::vector<Shape> cabinetShapes(int drawer) const;
  std::vector<std::pair<Shape, int>> drawerShapes(int drawer) const;
  std::vector<SceneShape> sceneShapes() const;

  // contacts.cpp: the contact pass, the log and the free-motion guard.
  void collide(dGeomID a, dGeomID b);
  void logContact(const std::pair<int, int>& pair, double depth);
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void collisionPass();
  bool armNeedsDynamics() const;
  bool freeEligible() const;
  void setGuard();
  bool guardHolds() const;

  // grasp_assist.cpp: grasp.mode attach.
  void updateGraspJoint();

  // rigid_carry.cpp: physics.carry rigid. While `carried` >= 0 that block is
  // kinematic, fixed in the hand at X_HB, and placeBodies places it.
  bool carry_rigid{false};                     // physics.carry, parsed once
  int hand_link{-1}, hand_body{-1};            // the fingers' parent link and its body
  int carried{-1};                             // block riding the hand, or -1
  int carry_block{-1}, carry_still_steps{0};   // the held block being counted, steps still
  Eigen::Isometry3d X_HB{Eigen::Isometry3d::Identity()};
  std::array<double, 2> carry_fingers{};
  std::uint64_t carry_steps{0};
  int heldInAir() const;
  bool carryAllowed() const;
  void updateCarry();
  bool carryHolds() const;
  void carryStep();
  void endCarry();
};

}  // namespace skillseq::world
