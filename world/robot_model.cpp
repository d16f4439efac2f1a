#include "world/robot_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "world/error.h"

namespace skillseq::world {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double r = 0, p = 0, y = 0;
  pose.rotation.getRPY(r, p, y);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rpyToRotation(r, p, y);
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

Shape toShape(const urdf::Collision& collision, const std::string& where) {
  Shape shape;
  shape.X_LS = toIsometry(collision.origin);
  const auto& geometry = collision.geometry;
  if (!geometry) throw Error(where + ": collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.type = Shape::Type::kBox;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      shape.type = Shape::Type::kCylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      shape.type = Shape::Type::kSphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      break;
    }
    default:
      throw Error(where + ": only box, cylinder and sphere collisions are supported (meshes are not)");
  }
  if ((shape.size.array() < 0.0).any() || shape.size[0] <= 0.0)
    throw Error(where + ": collision primitive with a non-positive size");
  return shape;
}

// Silences console_bridge while parsing and keeps what it said for our message.
class ParseLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

}  // namespace

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

RobotModel RobotModel::fromUrdfFile(const std::string& path, const ArmNames& names) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the robot description (URDF)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return fromUrdfString(buffer.str(), path, names);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& origin,
                                      const ArmNames& names) {
  ParseLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!urdf_model)
    throw Error(origin + ": malformed URDF" + (log.text_.empty() ? "" : ": " + log.text_));

  RobotModel model;
  model.name_ = urdf_model->getName();
  // Walk the tree from the root; urdfdom's maps are alphabetical, not chain order.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent) {
        Link link;
        link.name = ulink->name;
        link.parent = parent;
        const std::string where = origin + ": link '" + link.name + "'";
        if (const auto& joint = ulink->parent_joint) {
          link.joint = joint->name;
          link.X_PJ = toIsometry(joint->parent_to_joint_origin_transform);
          link.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
          switch (joint->type) {
            case urdf::Joint::FIXED: link.joint_type = JointType::kFixed; break;
            case urdf::Joint::REVOLUTE: link.joint_type = JointType::kRevolute; break;
            case urdf::Joint::PRISMATIC: link.joint_type = JointType::kPrismatic; break;
            default:
              throw Error(origin + ": joint '" + joint->name +
                          "' has an unsupported type (expected fixed, revolute or prismatic)");
          }
          if (link.joint_type != JointType::kFixed) {
            if (!joint->limits) throw Error(origin + ": joint '" + joint->name + "' has no <limit>");
            link.lower = joint->limits->lower;
            link.upper = joint->limits->upper;
            link.velocity = joint->limits->velocity;
            link.effort = joint->limits->effort;
            if (!(link.lower < link.upper) || link.velocity <= 0.0 || link.effort <= 0.0)
              throw Error(origin + ": joint '" + joint->name +
                          "' needs lower < upper and positive velocity and effort limits");
            if (std::abs(link.axis.norm() - 1.0) > 1e-6)
              throw Error(origin + ": joint '" + joint->name + "' axis is not a unit vector");
          }
          if (joint->dynamics) link.damping = joint->dynamics->damping;
        }
        if (const auto& inertial = ulink->inertial) {
          Inertial in;
          in.mass = inertial->mass;
          Eigen::Isometry3d X = toIsometry(inertial->origin);
          in.com = X.translation();
          Eigen::Matrix3d I;
          I << inertial->ixx, inertial->ixy, inertial->ixz, inertial->ixy, inertial->iyy,
              inertial->iyz, inertial->ixz, inertial->iyz, inertial->izz;
          in.inertia = X.linear() * I * X.linear().transpose();
          if (in.mass <= 0.0) throw Error(where + ": inertial mass must be > 0");
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.inertia);
          if (eig.eigenvalues().minCoeff() <= 0.0)
            throw Error(where + ": inertia tensor is not positive definite");
          link.inertial = in;
        }
        for (const auto& collision : ulink->collision_array)
          if (collision) link.collisions.push_back(toShape(*collision, where));
        for (const auto& visual : ulink->visual_array) {
          if (visual && visual->material) {
            const auto& c = visual->material->color;
            link.rgba = {c.r, c.g, c.b, c.a};
            break;
          }
        }
        const int index = static_cast<int>(model.links_.size());
        model.links_.push_back(std::move(link));
        std::vector<urdf::LinkSharedPtr> children = ulink->child_links;
        std::sort(children.begin(), children.end(),
                  [](const auto& a, const auto& b) { return a->name < b->name; });
        for (const auto& child : children) visit(child, index);
      };
  visit(urdf_model->getRoot(), -1);

  // Check the chain is the arm the world drives.
  auto jointLink = [&](const std::string& joint, JointType type) {
    for (std::size_t i = 0; i < model.links_.size(); ++i) {
      if (model.links_[i].joint == joint) {
        if (model.links_[i].joint_type != type)
          throw Error(origin + ": joint '" + joint + "' has the wrong type for the arm chain");
        return static_cast<int>(i);
      }
    }
    throw Error(origin + ": the arm chain needs a joint named '" + joint + "'");
  };
  for (std::size_t j = 0; j < 7; ++j) {
    model.arm_.joints[j] = jointLink(names.joints[j], JointType::kRevolute);
    if (j > 0) {  // each arm joint's link must descend from the previous one
      int p = model.links_[static_cast<std::size_t>(model.arm_.joints[j])].parent;
      while (p >= 0 && p != model.arm_.joints[j - 1]) {
        if (model.links_[static_cast<std::size_t>(p)].joint_type != JointType::kFixed) p = -1;
        else p = model.links_[static_cast<std::size_t>(p)].parent;
      }
      if (p < 0)
        throw Error(origin + ": joint '" + names.joints[j] + "' does not follow '" +
                    names.joints[j - 1] + "' in the chain");
    }
  }
  model.arm_.tcp = model.linkIndex(names.tcp_link);
  model.arm_.finger_left = jointLink(names.finger_left_joint, JointType::kPrismatic);
  model.arm_.finger_right = jointLink(names.finger_right_joint, JointType::kPrismatic);
  for (int leaf : {model.arm_.tcp, model.arm_.finger_left, model.arm_.finger_right}) {
    int p = model.links_[static_cast<std::size_t>(leaf)].parent;
    while (p >= 0 && p != model.arm_.joints[6]) {
      if (model.links_[static_cast<std::size_t>(p)].joint_type != JointType::kFixed) p = -1;
      else p = model.links_[static_cast<std::size_t>(p)].parent;
    }
    if (p < 0)
      throw Error(origin + ": link '" + model.links_[static_cast<std::size_t>(leaf)].name +
                  "' must hang off '" + names.joints[6] + "' through fixed joints");
  }
  return model;
}

int RobotModel::linkIndex(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  throw Error("robot '" + name_ + "' has no link named '" + std::string(name) + "'");
}

std::vector<Eigen::Isometry3d> RobotModel::linkPoses(const Eigen::Matrix<double, 7, 1>& q,
                                                     double finger_q) const {
  std::vector<Eigen::Isometry3d> X_WL;
  linkPoses(q, finger_q, -finger_q, X_WL);
  return X_WL;
}

void RobotModel::linkPoses(const Eigen::Matrix<double, 7, 1>& q, double finger_left_q, double finger_right_q,
                           std::vector<Eigen::Isometry3d>& X_WL) const {
  X_WL.resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& link = links_[i];
    Eigen::Isometry3d X = link.parent < 0 ? Eigen::Isometry3d::Identity()
                                          : X_WL[static_cast<std::size_t>(link.parent)] * link.X_PJ;
    double value = 0.0;
    for (std::size_t j = 0; j < 7; ++j)
      if (arm_.joints[j] == static_cast<int>(i)) value = q[static_cast<Eigen::Index>(j)];
    if (static_cast<int>(i) == arm_.finger_left) value = finger_left_q;
    if (static_cast<int>(i) == arm_.finger_right) value = finger_right_q;
    if (link.joint_type == JointType::kRevolute)
      X.rotate(Eigen::AngleAxisd(value, link.axis));
    else if (link.joint_type == JointType::kPrismatic)
      X.translate(value * link.axis);
    X_WL[i] = X;
  }
}

}  // namespace skillseq::world
