// The scripted sweep's waypoints (by IK for the seed's layout) and its servo targets.
#include "bench/record/sweep_script.h"

#include <cmath>

#include "planning/ik.h"
#include "planning/kinematics.h"
#include "world/rng.h"

namespace skillseq::bench {

using world::Vector7d;

std::vector<SweepWaypoint> sweepScript(const world::World& world) {
  const world::WorldState s = world.state();
  const world::SceneConfig& c = world.config();
  const planning::Kinematics kinematics(world.robotPtr());
  const planning::IkConfig ik;
  Rng rng = Rng(world.seed()).fork("sweep");
  Vector7d seed = s.q;
  // Postures by IK, each seeded from the previous one (no collision check:
  // the sweep is meant to touch the handle).
  auto solve = [&](const Eigen::Isometry3d& X) {
    const planning::IkResult r = planning::solveIk(kinematics, X, seed, ik, rng);
    seed = r.q;
    return r.q;
  };
  const double t = c.table.top_z;
  // The first drawer's handle (a scene without drawers sweeps over the table's front).
  const Eigen::Vector3d h = s.drawers.empty() ? Eigen::Vector3d(0.7, -0.52, t + c.drawer.centre_z) : s.drawers.front().handle;
  const Vector7d over_block = solve(planning::topDownToolPose(Eigen::Vector3d(0.56, -0.12, t + 0.15), -0.785));
  const Vector7d over_table = solve(planning::topDownToolPose(Eigen::Vector3d(0.62, -0.35, t + 0.10), -0.785));
  const Vector7d before_handle = solve(planning::forwardToolPose(Eigen::Vector3d(h.x() - 0.12, h.y(), h.z()), 0.0));
  // Closed fingertips 2 cm past the bar's axis: they press on the handle.
  const Vector7d on_handle = solve(planning::forwardToolPose(Eigen::Vector3d(h.x() + 0.02, h.y(), h.z()), 0.0));
  return {
      {over_block, 1.5, false},
      {over_table, 1.0, true},
      {before_handle, 1.5, true},
      {on_handle, 1.0, true},
      {before_handle, 1.0, true},
      {s.q, 2.0, false},
  };
}

// Smooth (cosine) blend between waypoints; the servo tracks q and qd.
void sweepTarget(const std::vector<SweepWaypoint>& script, const Vector7d& start, double t,
                 Vector7d& q, Vector7d& qd, bool& close) {
  Vector7d from = start;
  double t0 = 0.0;
  for (const SweepWaypoint& w : script) {
    if (t < t0 + w.duration) {
      const double s = (t - t0) / w.duration;
      const double blend = 0.5 - 0.5 * std::cos(M_PI * s);
      const double rate = 0.5 * M_PI * std::sin(M_PI * s) / w.duration;
      q = from + blend * (w.q - from);
      qd = rate * (w.q - from);
      close = w.close_gripper;
      return;
    }
    t0 += w.duration;
    from = w.q;
  }
  q = from;
  qd.setZero();
  close = false;
}

}  // namespace skillseq::bench
