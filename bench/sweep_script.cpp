#include "bench/sweep_script.h"

#include <cmath>

namespace skillseq::bench {

using world::Vector7d;

namespace {

Vector7d vec7(std::initializer_list<double> v) {
  Vector7d q;
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

}  // namespace

std::vector<SweepWaypoint> sweepScript(const Vector7d& home) {
  return {
      {vec7({0.45, -0.90, 0.10, 1.60, -0.05, 0.90, 0.20}), 1.5, false},
      {vec7({-0.20, -0.70, 0.00, 1.40, 0.00, 0.90, 0.00}), 1.5, true},
      {vec7({-0.55, -0.45, 0.05, 1.20, 0.00, 0.85, -0.30}), 1.5, true},
      {vec7({-0.65, -0.30, 0.05, 1.35, 0.05, 0.55, -0.30}), 1.5, false},
      {vec7({-0.30, -0.60, 0.00, 1.50, 0.00, 0.70, 0.00}), 1.5, false},
      {home, 2.0, false},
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
