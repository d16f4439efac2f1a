// Small ODE and Eigen helpers shared by the world's implementation files
// (private: ODE types stay out of the public headers).
#pragma once

#include <Eigen/Geometry>
#include <ode/ode.h>

#include "world/robot_model.h"

namespace skillseq::world::detail {

/// ODE's process-wide setup (once), with the message and error handlers below.
void initOde();
/// ODE messages (such as Dantzig's "LCP internal error") since the process
/// started, and the last one's text: they turn an episode into a diverged one.
int odeMessages();
const std::string& lastOdeMessage();

void setPose(dBodyID body, const Eigen::Isometry3d& X);
Eigen::Isometry3d bodyPose(dBodyID body);
void toOde(const Eigen::Matrix3d& M, dMatrix3 R);
Eigen::Isometry3d translation(double x, double y, double z);
Shape box(double sx, double sy, double sz, const Eigen::Isometry3d& X);
/// Rotation that maps local z onto the given world axis.
Eigen::Matrix3d zTo(const Eigen::Vector3d& axis);
double clampAbs(double v, double limit);
/// Separation of two ODE AABBs (minx, maxx, miny, maxy, minz, maxz): the
/// largest gap along an axis; <= 0 when they overlap.
double aabbGap(const dReal* a, const dReal* b);

/// Broad-phase classes: ODE tests category/collide bits before the AABB test,
/// so the pairs the near callback would drop anyway (robot-robot, static-static,
/// the fixed robot base against static parts) never reach it. ODE accepts a
/// pair if either side's collide bits hold the other's category, so the table
/// is symmetric. Contacts are the same as without the bits.
enum : unsigned long {
  kRobotStatic = 1u, kRobotMoving = 2u, kEnvStatic = 4u, kEnvMoving = 8u,
};
unsigned long collideBits(unsigned long category);

}  // namespace skillseq::world::detail
