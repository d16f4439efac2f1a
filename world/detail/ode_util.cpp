#include "world/detail/ode_util.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <string>

#include "world/error.h"

namespace skillseq::world::detail {
namespace {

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

}  // namespace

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

int odeMessages() { return g_ode_messages; }
const std::string& lastOdeMessage() { return g_ode_last_message; }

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

Eigen::Matrix3d zTo(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

double clampAbs(double v, double limit) { return std::clamp(v, -limit, limit); }

double aabbGap(const dReal* a, const dReal* b) {
  double gap = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) gap = std::max({gap, a[2 * k] - b[2 * k + 1], b[2 * k] - a[2 * k + 1]});
  return gap;
}

unsigned long collideBits(unsigned long category) {
  switch (category) {
    case kRobotStatic: return kEnvMoving;
    case kRobotMoving: return kEnvStatic | kEnvMoving;
    case kEnvStatic: return kRobotMoving | kEnvMoving;
    default: return kRobotStatic | kRobotMoving | kEnvStatic | kEnvMoving;
  }
}

}  // namespace skillseq::world::detail
