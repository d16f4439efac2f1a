// The robot description, read from URDF: links in tree order with joints,
// inertials and collision primitives. Shared by the ODE world and the planner.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace skillseq::world {

enum class JointType { kFixed, kRevolute, kPrismatic };

/// A collision primitive in its link's frame.
struct Shape {
  enum class Type { kBox, kCylinder, kSphere, kCapsule };
  Type type{Type::kBox};
  /// Box: full sizes (x, y, z); cylinder and capsule: (radius, length of the
  /// straight part along local z, 0); sphere: (radius, 0, 0). [m]
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()};  ///< Shape in link frame.
};

struct Inertial {
  double mass{0.0};                                              ///< [kg]
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};                  ///< In link frame [m].
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Identity() * 1e-6};  ///< About COM, link axes [kg m^2].
};

/// One URDF link together with the joint that connects it to its parent.
struct Link {
  std::string name;
  int parent{-1};  ///< Index into RobotModel::links(); -1 for the root.
  std::string joint;
  JointType joint_type{JointType::kFixed};
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< Joint frame in parent link frame.
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};         ///< In joint (= child link) frame.
  double lower{0.0}, upper{0.0};  ///< Position limits [rad] or [m].
  double velocity{0.0};           ///< [rad/s] or [m/s].
  double effort{0.0};             ///< [N m] or [N].
  double damping{0.0};
  std::optional<Inertial> inertial;  ///< Absent for massless frames.
  std::vector<Shape> collisions;
  std::array<float, 4> rgba{0.6f, 0.6f, 0.6f, 1.0f};  ///< First visual's colour, for the viewer.
};

/// The arm this testbed drives: 7 revolute joints from shoulder to wrist, a
/// tool (TCP) frame and a two-finger parallel gripper.
struct ArmChain {
  std::array<int, 7> joints{};  ///< Link indices whose parent joint is s0 ... w2.
  int tcp{-1};                  ///< Link index of the tool frame.
  int finger_left{-1};          ///< Link index of the left finger (prismatic, opens with +q).
  int finger_right{-1};         ///< Link index of the right finger (mirrors the left).
};

/// Names the world expects in the URDF (the Baxter right arm).
struct ArmNames {
  std::array<std::string, 7> joints{"right_s0", "right_s1", "right_e0", "right_e1",
                                    "right_w0", "right_w1", "right_w2"};
  std::string tcp_link{"right_gripper"};
  std::string finger_left_joint{"r_gripper_l_finger_joint"};
  std::string finger_right_joint{"r_gripper_r_finger_joint"};
};

class RobotModel {
 public:
  /// Reads a URDF file. @throws skillseq::Error naming the file and what is wrong
  /// (missing, malformed, or not the chain `names` describes).
  static RobotModel fromUrdfFile(const std::string& path, const ArmNames& names = {});
  /// Same, from URDF text; `origin` names the source in error messages.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& origin,
                                   const ArmNames& names = {});

  /// Links in tree order (every parent before its children; siblings by name).
  const std::vector<Link>& links() const { return links_; }
  const Link& link(int index) const { return links_.at(static_cast<std::size_t>(index)); }
  /// @throws skillseq::Error if there is no such link.
  int linkIndex(std::string_view name) const;
  const ArmChain& arm() const { return arm_; }
  const std::string& name() const { return name_; }

  /// Pose of every link in the root frame for arm joint values `q` and the
  /// finger opening `finger_q` (each finger's joint value) [rad, m].
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::Matrix<double, 7, 1>& q,
                                           double finger_q) const;
  /// Same with each finger's own joint value (the right one's URDF sign), into
  /// `X_WL` (resized to links().size(); no allocation once it has that size).
  void linkPoses(const Eigen::Matrix<double, 7, 1>& q, double finger_left_q, double finger_right_q,
                 std::vector<Eigen::Isometry3d>& X_WL) const;

 private:
  std::string name_;
  std::vector<Link> links_;
  ArmChain arm_;
};

/// Rotation from URDF roll-pitch-yaw: Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw);

}  // namespace skillseq::world
