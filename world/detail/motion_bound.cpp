#include "world/detail/motion_bound.h"

#include <algorithm>
#include <cmath>

#include "world/error.h"

namespace skillseq::world::detail {

double boundingRadius(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::kBox: return 0.5 * shape.size.norm();
    case Shape::Type::kCylinder: return std::hypot(shape.size.x(), 0.5 * shape.size.y());
    case Shape::Type::kCapsule: return shape.size.x() + 0.5 * shape.size.y();
    case Shape::Type::kSphere: return shape.size.x();
  }
  SKILLSEQ_DEMAND(false);
  return 0.0;
}

namespace {

// Pose of `link` in the frame of `ancestor`, through fixed joints only.
Eigen::Isometry3d fixedPose(const RobotModel& robot, int link, int ancestor) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = link; i != ancestor; i = robot.link(i).parent) {
    const Link& l = robot.link(i);
    SKILLSEQ_DEMAND(l.parent >= 0 && l.joint_type == JointType::kFixed);
    X = l.X_PJ * X;
  }
  return X;
}

}  // namespace

MotionBound::MotionBound(const RobotModel& robot, const std::vector<Body>& bodies) {
  const ArmChain& arm = robot.arm();
  for (const Body& body : bodies) {
    // Farthest shape point from the ref link's origin.
    double extent = 0.0;
    for (int li : body.links) {
      const Eigen::Isometry3d X_RL = fixedPose(robot, li, body.ref_link);
      for (const Shape& s : robot.link(li).collisions)
        extent = std::max(extent, (X_RL * s.X_LS).translation().norm() + boundingRadius(s));
    }
    std::array<double, 7> reach{};
    // Walk up from the ref link: each link adds its joint offset (and a
    // prismatic joint its range) between its origin and its parent's.
    double chain = 0.0;
    for (int i = body.ref_link; i >= 0; i = robot.link(i).parent) {
      for (std::size_t j = 0; j < 7; ++j)
        if (arm.joints[j] == i) reach[j] = chain + extent;
      const Link& l = robot.link(i);
      chain += l.X_PJ.translation().norm();
      if (l.joint_type == JointType::kPrismatic) chain += std::max(std::abs(l.lower), std::abs(l.upper));
    }
    reach_.push_back(reach);
  }
}

}  // namespace skillseq::world::detail
