// Fast forward kinematics and the geometric Jacobian of the Baxter right arm,
// with the URDF's fixed transforms folded into one transform per joint.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "world/robot_model.h"
#include "world/world_state.h"

namespace skillseq::planning {

using Vector7d = world::Vector7d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix67d = Eigen::Matrix<double, 6, 7>;

/// Forward kinematics of the 7-joint arm chain of a RobotModel. The world frame
/// is the model's root (Baxter base = torso frame). The tool (TCP) frame is the
/// URDF link robot.arm().tcp (`right_gripper`): tool z points out of the gripper
/// between the fingertips, and the fingers travel along tool ±y (the left finger
/// opens toward +y of `right_gripper_base`, whose axes equal the tool axes).
/// Immutable after construction, so one instance can be shared across threads.
class Kinematics {
 public:
  /// Precomputes the folded chain. @throws skillseq::Error if `robot` is null or
  /// its arm joints do not form one root → s0 → … → w2 → TCP path of revolute joints.
  explicit Kinematics(std::shared_ptr<const world::RobotModel> robot);

  /// Tool frame X_WT for arm joints `q` (s0 s1 e0 e1 w0 w1 w2) [rad].
  Eigen::Isometry3d tcpPose(const Vector7d& q) const;

  /// Pose of every URDF link, in the order of robot().links(), for arm joints `q`
  /// and per-finger opening `finger_q` [m] (left +finger_q, right −finger_q, as
  /// RobotModel::linkPoses). Resizes X_WL only if its size is wrong, so a reused
  /// vector makes the call allocation-free.
  void linkPoses(const Vector7d& q, double finger_q, std::vector<Eigen::Isometry3d>& X_WL) const;

  /// Geometric Jacobian of the TCP in the world frame: rows [v; ω], so that
  /// [ṗ_WT; ω_WT] = J(q) q̇ [m/s; rad/s].
  Matrix67d jacobian(const Vector7d& q) const;

  /// TCP pose and Jacobian in one pass (what the IK iterations use).
  void tcpPoseAndJacobian(const Vector7d& q, Eigen::Isometry3d& X_WT, Matrix67d& J) const;

  const Vector7d& lower() const { return lower_; }           ///< Joint lower limits [rad].
  const Vector7d& upper() const { return upper_; }           ///< Joint upper limits [rad].
  const Vector7d& velocityLimits() const { return velocity_; }  ///< [rad/s].
  const Vector7d& effortLimits() const { return effort_; }      ///< [N m].
  /// Componentwise clamp of q into [lower(), upper()].
  Vector7d clamp(const Vector7d& q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }
  bool withinLimits(const Vector7d& q) const {
    return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
  }

  /// Origin of the s0 joint frame in the world [m].
  const Eigen::Vector3d& shoulderOrigin() const { return p_[0]; }
  /// Upper bound on |p_WT − shoulderOrigin()| over all q (sum of the folded
  /// offsets) [m]: a TCP target farther away is certainly unreachable.
  double reachBound() const { return reach_bound_; }

  const world::RobotModel& robot() const { return *robot_; }
  const std::shared_ptr<const world::RobotModel>& robotPtr() const { return robot_; }

 private:
  // One link of the full tree: X_WL = X_W(parent) · [R_, p_] · motion(value).
  struct TreeLink {
    int parent{-1};
    Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
    Eigen::Vector3d p{Eigen::Vector3d::Zero()};
    Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
    world::JointType type{world::JointType::kFixed};
    int arm_joint{-1};    // 0..6 for s0..w2, else -1.
    double finger_sign{0.0};  // +1 left finger, -1 right finger, 0 otherwise.
    bool axis_is_z{true};
  };

  std::shared_ptr<const world::RobotModel> robot_;
  // Folded chain: joint frame j = joint frame (j-1) · [R_[j], p_[j]] · Rot(axis_[j], q_j),
  // joint frame -1 = world; TCP = joint frame 6 · [R_[7], p_[7]].
  std::array<Eigen::Matrix3d, 8> R_;
  std::array<Eigen::Vector3d, 8> p_;
  std::array<Eigen::Vector3d, 7> axis_;
  std::array<bool, 7> axis_is_z_{};
  std::vector<TreeLink> tree_;
  Vector7d lower_, upper_, velocity_, effort_;
  double reach_bound_{0.0};
};

/// Tool pose for a top-down grasp at TCP position `p` [m]: tool z = −z world;
/// tool x = Rz(yaw)·x̂_W and tool y = −Rz(yaw)·ŷ_W, i.e. R_WT = Rz(yaw)·Rx(π).
/// The fingers travel along ±tool y = ±Rz(yaw)·ŷ_W, so a cube with yaw ψ is
/// gripped across two faces with yaw ≡ ψ (mod π/2); yaw and yaw + π are the same grasp.
Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& p, double yaw);

/// Tool pose pointing forward (tool z = +x world, toward the drawer front) at `p` [m]:
/// R_WT = Rx(roll)·Ry(π/2). roll = 0: tool x = −z world, fingers travel along ±y
/// world (horizontal). roll = ±π/2: fingers travel vertically (tool y = ±z world,
/// tool x = ±y world), which grips a bar lying along y, such as the drawer handle.
Eigen::Isometry3d forwardToolPose(const Eigen::Vector3d& p, double roll);

/// Roll for forwardToolPose that closes the fingers vertically on the handle
/// (tool x = +y world, tool y = +z world). −π/2 is the equivalent flipped grasp.
inline constexpr double kHandleRoll = 1.5707963267948966;

/// 6-D error [p_goal − p; log(R_goal R^T)] of `X_current` toward `X_goal`, in the
/// world frame [m; rad]: the twist that moves the current pose onto the goal.
Vector6d poseError(const Eigen::Isometry3d& X_current, const Eigen::Isometry3d& X_goal);

}  // namespace skillseq::planning
