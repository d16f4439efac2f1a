#include "planning/reachability.h"

#include <cmath>

#include "planning/collision_model.h"

namespace skillseq::planning {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool reachable(const world::World& w, const Kinematics& kinematics, const IkConfig& ik,
               const Eigen::Isometry3d& X_WT, const std::vector<AllowedContact>& allowed, Rng rng) {
  CollisionModel collision(w.robotPtr());
  collision.syncScene(w);
  collision.setAllowedContacts(allowed);
  const double open = w.state().finger_left;
  const IkResult r = solveIk(kinematics, X_WT, w.jointPositions(), ik, rng,
                             [&](const Vector7d& q) { return collision.isValid(q, open); });
  return r.solved();
}

}  // namespace

SceneReachability checkReachability(world::World& world, const Kinematics& kinematics, const IkConfig& ik) {
  const world::SceneLayout layout = world.layout();
  const std::uint64_t seed = world.seed();
  const world::SceneConfig& c = world.config();
  Vector7d home;
  for (int j = 0; j < 7; ++j) home[j] = c.control.home[static_cast<std::size_t>(j)];
  Rng rng = Rng(seed).fork("reachability");
  SceneReachability out;
  const std::vector<std::string> fingers = fingerLinks(world.robot());

  world.reset(layout, seed, home);
  world::WorldState s = world.state();
  out.handle_closed = reachable(world, kinematics, ik, forwardToolPose(s.handle, kHandleRoll),
                                {{fingers, world.partIds().handle}}, rng.fork(1));
  const Eigen::Matrix3d& R = s.X_WBlock.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double grasp_yaw = yaw + std::round((-kPi / 4 - yaw) / (kPi / 2)) * (kPi / 2);
  Eigen::Vector3d grasp = s.X_WBlock.translation();
  grasp.z() = c.table.top_z + 0.02;
  out.block = reachable(world, kinematics, ik, topDownToolPose(grasp, grasp_yaw),
                        {{fingers, world.partIds().block}}, rng.fork(2));

  world::SceneLayout opened = layout;
  opened.drawer_opening = c.drawer.travel;
  world.reset(opened, seed, home);
  s = world.state();
  out.handle_open = reachable(world, kinematics, ik, forwardToolPose(s.handle, kHandleRoll),
                              {{fingers, world.partIds().handle}}, rng.fork(3));
  Eigen::Vector3d put = s.X_WDrawer.translation();
  put.z() = c.table.top_z + 0.2875;
  out.put = reachable(world, kinematics, ik, topDownToolPose(put, -kPi / 4), {}, rng.fork(4));
  world.reset(layout, seed, home);
  return out;
}

}  // namespace skillseq::planning
