#include "planning/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "world/error.h"

namespace skillseq::planning {
namespace {

// R · Rot(axis, angle); the z case (every Baxter joint) skips the general formula.
inline void rotateBy(Eigen::Matrix3d& R, const Eigen::Vector3d& axis, bool axis_is_z,
                     double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  if (axis_is_z) {
    const Eigen::Vector3d x = R.col(0);
    const Eigen::Vector3d y = R.col(1);
    R.col(0) = c * x + s * y;
    R.col(1) = c * y - s * x;
  } else {
    R = R * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  }
}

bool isUnitZ(const Eigen::Vector3d& a) { return a == Eigen::Vector3d::UnitZ(); }

}  // namespace

Kinematics::Kinematics(std::shared_ptr<const world::RobotModel> robot) : robot_(std::move(robot)) {
  if (!robot_) throw Error("Kinematics: robot model is null");
  const world::RobotModel& model = *robot_;
  const std::vector<world::Link>& links = model.links();
  const world::ArmChain& arm = model.arm();
  const int n = static_cast<int>(links.size());
  if (arm.tcp < 0 || arm.tcp >= n) throw Error("Kinematics: robot '" + model.name() + "' has no TCP link");

  // Path root → TCP.
  std::vector<int> path;
  for (int i = arm.tcp; i >= 0; i = links[static_cast<std::size_t>(i)].parent) {
    path.push_back(i);
    if (static_cast<int>(path.size()) > n) throw Error("Kinematics: link tree has a cycle");
  }
  std::reverse(path.begin(), path.end());

  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  int next_joint = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {  // path[0] is the root: identity.
    const int i = path[k];
    const world::Link& link = links[static_cast<std::size_t>(i)];
    M = M * link.X_PJ;
    if (next_joint < 7 && arm.joints[static_cast<std::size_t>(next_joint)] == i) {
      if (link.joint_type != world::JointType::kRevolute)
        throw Error("Kinematics: arm joint '" + link.joint + "' is not revolute");
      const auto j = static_cast<std::size_t>(next_joint);
      R_[j] = M.linear();
      p_[j] = M.translation();
      axis_[j] = link.axis.normalized();
      axis_is_z_[j] = isUnitZ(axis_[j]);
      const auto e = static_cast<Eigen::Index>(j);
      lower_[e] = link.lower;
      upper_[e] = link.upper;
      velocity_[e] = link.velocity;
      effort_[e] = link.effort;
      M.setIdentity();
      ++next_joint;
    } else if (link.joint_type != world::JointType::kFixed) {
      throw Error("Kinematics: joint '" + link.joint +
                  "' between the arm joints and the TCP is not fixed or not in s0..w2 order");
    }
  }
  if (next_joint != 7)
    throw Error("Kinematics: only " + std::to_string(next_joint) +
                " of the 7 arm joints lie on the root-to-TCP path of robot '" + model.name() + "'");
  R_[7] = M.linear();
  p_[7] = M.translation();
  for (std::size_t j = 1; j < 8; ++j) reach_bound_ += p_[j].norm();

  tree_.resize(links.size());
  for (int i = 0; i < n; ++i) {
    const world::Link& link = links[static_cast<std::size_t>(i)];
    TreeLink& t = tree_[static_cast<std::size_t>(i)];
    t.parent = link.parent;
    if (link.parent >= i) throw Error("Kinematics: links are not in tree order at '" + link.name + "'");
    if (link.parent >= 0) {
      t.R = link.X_PJ.linear();
      t.p = link.X_PJ.translation();
    }
    t.type = link.joint_type;
    t.axis = link.axis;
    t.axis_is_z = isUnitZ(link.axis);
    for (int j = 0; j < 7; ++j)
      if (arm.joints[static_cast<std::size_t>(j)] == i) t.arm_joint = j;
    if (i == arm.finger_left) t.finger_sign = 1.0;
    if (i == arm.finger_right) t.finger_sign = -1.0;
  }
}

Eigen::Isometry3d Kinematics::tcpPose(const Vector7d& q) const {
  Eigen::Matrix3d R = R_[0];
  Eigen::Vector3d p = p_[0];
  rotateBy(R, axis_[0], axis_is_z_[0], q[0]);
  for (std::size_t j = 1; j < 7; ++j) {
    p.noalias() += R * p_[j];
    R = R * R_[j];
    rotateBy(R, axis_[j], axis_is_z_[j], q[static_cast<Eigen::Index>(j)]);
  }
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = p + R * p_[7];
  X_WT.linear() = R * R_[7];
  return X_WT;
}

void Kinematics::tcpPoseAndJacobian(const Vector7d& q, Eigen::Isometry3d& X_WT,
                                    Matrix67d& J) const {
  std::array<Eigen::Vector3d, 7> z, o;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < 7; ++j) {
    p.noalias() += R * p_[j];
    R = R * R_[j];
    rotateBy(R, axis_[j], axis_is_z_[j], q[static_cast<Eigen::Index>(j)]);
    z[j] = axis_is_z_[j] ? Eigen::Vector3d(R.col(2)) : Eigen::Vector3d(R * axis_[j]);
    o[j] = p;
  }
  X_WT.setIdentity();
  X_WT.translation() = p + R * p_[7];
  X_WT.linear() = R * R_[7];
  const Eigen::Vector3d p_t = X_WT.translation();
  for (std::size_t j = 0; j < 7; ++j) {
    const auto c = static_cast<Eigen::Index>(j);
    J.block<3, 1>(0, c) = z[j].cross(p_t - o[j]);
    J.block<3, 1>(3, c) = z[j];
  }
}

Matrix67d Kinematics::jacobian(const Vector7d& q) const {
  Eigen::Isometry3d X_WT;
  Matrix67d J;
  tcpPoseAndJacobian(q, X_WT, J);
  return J;
}

void Kinematics::linkPoses(const Vector7d& q, double finger_q,
                           std::vector<Eigen::Isometry3d>& X_WL) const {
  if (X_WL.size() != tree_.size()) X_WL.resize(tree_.size());
  for (std::size_t i = 0; i < tree_.size(); ++i) {
    const TreeLink& t = tree_[i];
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    if (t.parent < 0) {
      R.setIdentity();
      p.setZero();
    } else {
      const Eigen::Isometry3d& X_WP = X_WL[static_cast<std::size_t>(t.parent)];
      p = X_WP.translation() + X_WP.linear() * t.p;
      R = X_WP.linear() * t.R;
    }
    const double value = t.arm_joint >= 0 ? q[t.arm_joint] : t.finger_sign * finger_q;
    if (t.type == world::JointType::kRevolute && value != 0.0) {
      rotateBy(R, t.axis, t.axis_is_z, value);
    } else if (t.type == world::JointType::kPrismatic) {
      p.noalias() += value * (R * t.axis);
    }
    Eigen::Isometry3d& X = X_WL[i];
    X.linear() = R;
    X.translation() = p;
    X.makeAffine();
  }
}

Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Isometry3d forwardToolPose(const Eigen::Vector3d& p, double roll) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

Vector6d poseError(const Eigen::Isometry3d& X_current, const Eigen::Isometry3d& X_goal) {
  Vector6d e;
  e.head<3>() = X_goal.translation() - X_current.translation();
  Eigen::Quaterniond dq(X_goal.linear() * X_current.linear().transpose());
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const double s = dq.vec().norm();
  if (s < 1e-12) {
    e.tail<3>() = 2.0 * dq.vec();  // First order: angle ≈ 2 |vec|.
  } else {
    e.tail<3>() = (2.0 * std::atan2(s, dq.w()) / s) * dq.vec();
  }
  return e;
}

}  // namespace skillseq::planning
