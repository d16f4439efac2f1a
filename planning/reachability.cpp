#include "planning/reachability.h"

#include <algorithm>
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

bool SceneReachability::all() const {
  return std::all_of(drawers.begin(), drawers.end(), [](const DrawerReachability& d) { return d.all(); }) &&
         std::all_of(blocks.begin(), blocks.end(), [](char b) { return b != 0; });
}

SceneReachability checkReachability(world::World& world, const Kinematics& kinematics, const IkConfig& ik) {
  const world::SceneLayout layout = world.layout();
  const std::uint64_t seed = world.seed();
  const world::SceneConfig& c = world.config();
  Vector7d home;
  for (int j = 0; j < 7; ++j) home[j] = c.control.home[static_cast<std::size_t>(j)];
  Rng rng = Rng(seed).fork("reachability");
  SceneReachability out;
  out.drawers.resize(layout.drawers.size());
  out.blocks.resize(layout.blocks.size());
  const std::vector<std::string> fingers = fingerLinks(world.robot());
  const world::PartIds& ids = world.partIds();
  // Streams: 1 + 4 k for drawer k's closed handle, 2 + 4 i for block i, 3 + 4 k
  // and 4 + 4 k for drawer k open (the paper's scene: 1, 2, 3, 4).
  world.reset(layout, seed, home);
  world::WorldState s = world.state();
  for (std::size_t k = 0; k < s.drawers.size(); ++k)
    out.drawers[k].handle_closed = reachable(world, kinematics, ik, forwardToolPose(s.drawers[k].handle, kHandleRoll),
                                             {{fingers, ids.drawers[k].handle}}, rng.fork(1 + 4 * k));
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    const Eigen::Matrix3d& R = s.blocks[i].X_WB.linear();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const double grasp_yaw = yaw + std::round((-kPi / 4 - yaw) / (kPi / 2)) * (kPi / 2);
    Eigen::Vector3d grasp = s.blocks[i].X_WB.translation();
    grasp.z() -= c.objects.blocks[i].size / 2 - 0.02;  // the tool point 2 cm above the block's bottom
    out.blocks[i] = reachable(world, kinematics, ik, topDownToolPose(grasp, grasp_yaw), {{fingers, ids.blocks[i]}},
                              rng.fork(2 + 4 * i)) ? 1 : 0;
  }

  world::SceneLayout opened = layout;
  for (world::DrawerLayout& d : opened.drawers) d.opening = c.drawer.travel;
  world.reset(opened, seed, home);
  s = world.state();
  for (std::size_t k = 0; k < s.drawers.size(); ++k) {
    out.drawers[k].handle_open = reachable(world, kinematics, ik, forwardToolPose(s.drawers[k].handle, kHandleRoll),
                                           {{fingers, ids.drawers[k].handle}}, rng.fork(3 + 4 * k));
    Eigen::Vector3d put = s.drawers[k].X_WDrawer.translation();
    put.z() = c.table.top_z + 0.2875;
    out.drawers[k].put = reachable(world, kinematics, ik, topDownToolPose(put, -kPi / 4), {}, rng.fork(4 + 4 * k));
  }
  world.reset(layout, seed, home);
  return out;
}

}  // namespace skillseq::planning
