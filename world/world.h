// The simulated scene: a Baxter right arm in front of a table with the task's
// objects (config.objects: drawers in their cabinets, blocks), stepped by ODE
// (hidden behind this interface; world/detail/ holds its parts).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "world/robot_model.h"
#include "world/scene.h"
#include "world/scene_config.h"
#include "world/predicates.h"
#include "world/world_state.h"

namespace skillseq::world {

/// A primitive of the environment (not the robot) at its current pose.
struct SceneShape {
  int part{-1};  ///< Index into World::parts().
  Shape shape;   ///< shape.X_LS is the pose in the world frame here.
};

/// Not thread-safe, and ODE's global state allows one stepping World per
/// thread at a time: run parallel rollouts in separate processes.
class World {
 public:
  /// Loads the robot named by `config.robot`. @throws skillseq::Error.
  explicit World(const SceneConfig& config);
  World(std::shared_ptr<const RobotModel> robot, const SceneConfig& config);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Rebuilds the world with the layout of episode `seed` (layoutForSeed) and
  /// the arm at control.home; seeds ODE's RNG with `seed`.
  void reset(std::uint64_t seed);
  /// Rebuilds with a given layout and initial arm posture (tests, replays).
  /// @throws skillseq::Error if the layout's object counts differ from the scene's.
  void reset(const SceneLayout& layout, std::uint64_t seed, const Vector7d& q0);

  /// Joint-position servo targets (and feed-forward velocities) for the arm.
  void setArmTarget(const Vector7d& q, const Vector7d& qd = Vector7d::Zero());
  /// Per-finger opening target [m], kept control.finger_inset inside the stops.
  void setGripperTarget(double finger_q);
  void openGripper();
  void closeGripper();
  double fingerTravel() const;  ///< Each finger's joint range [m].
  /// Grasp assist: while closing, once both fingers have touched the block for
  /// 3 consecutive steps, a fixed joint binds the block to the hand; opening
  /// removes it. Off by default (friction alone holds the block). Survives reset().
  void setGraspAttach(bool enabled);
  bool graspAttached() const;  ///< The assist joint exists now.

  /// Guarded moves (motions that end when the arm stalls) need the whole
  /// arm's compliance: while set, every arm link is dynamic on contact steps
  /// whatever physics.contact_dynamic_links says. Cleared by reset().
  void setWholeArmCompliance(bool enabled);

  /// Each following step advances `multiple` x physics.dt (a coarser control
  /// rate for contact strokes that tolerate it); the servo law, the contact
  /// springs (ODE's soft ERP/CFM) and the integration all use that length.
  /// Reset to 1 by reset(). @throws skillseq::Error if multiple < 1.
  void setStepMultiple(int multiple);
  int stepMultiple() const;

  /// Adds a force [N] at the centre of mass of a block or drawer part for
  /// the next step only: a perturbation hook for tests and disturbance studies.
  /// @throws skillseq::Error for other parts.
  void applyForce(int part, const Eigen::Vector3d& force);

  /// Advances n physics steps. After divergence it does nothing (state().diverged).
  void step(int n = 1);

  /// Called after every physics step (recording, monitors); empty to remove.
  /// Survives reset(). The observer must not step the world.
  void setStepObserver(std::function<void(const World&)> observer);

  WorldState state() const;
  const SceneLayout& layout() const;
  std::uint64_t seed() const;
  /// FNV-1a over every body's position, orientation and velocities, the joint
  /// states and the step counter: equal hashes mean identical simulations.
  std::uint64_t stateHash() const;

  const std::vector<Part>& parts() const;
  const PartIds& partIds() const;
  /// @throws skillseq::Error for an unknown part name.
  int partIndex(std::string_view name) const;
  bool isRobotPart(int part) const;

  /// Part pairs touching in the last step (a < b, sorted); cheaper than state().
  const std::vector<std::pair<int, int>>& touching() const;
  bool diverged() const;  ///< Cheaper than state().diverged.
  const std::string& divergence() const;  ///< Why it diverged (empty if it did not).
  /// Arm joint positions now (cheaper than state()).
  Vector7d jointPositions() const;
  /// Left and right finger joints (opening per finger, >= 0) [m], as
  /// state().finger_left / finger_right but cheaper.
  std::array<double, 2> fingerPositions() const;

  /// Contacts accumulated since the last clearContactLog(), sorted by pair.
  std::vector<ContactRecord> contactLog() const;
  void clearContactLog();

  /// Environment primitives at their current poses (table, then per drawer its
  /// cabinet walls, drawer walls and bottom and handle, then the blocks).
  std::vector<SceneShape> sceneShapes() const;
  /// Link frames of every URDF link as simulated (fixed links follow their body).
  std::vector<Eigen::Isometry3d> linkPoses() const;

  const SceneConfig& config() const;
  const RobotModel& robot() const;
  std::shared_ptr<const RobotModel> robotPtr() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillseq::world
