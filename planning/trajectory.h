// Time parameterization of joint-space paths under per-joint velocity and
// acceleration limits.
#pragma once

#include <vector>

#include "world/world_state.h"

namespace skillseq::planning {

using world::Vector7d;

/// A joint trajectory: a C1 piecewise cubic (the knots) and its samples every
/// dt, the position and velocity targets the world's servo tracks.
struct JointTrajectory {
  std::vector<double> t;     ///< Sample times [s]: i * dt, i = 0..N, with t.back() >= duration().
  std::vector<Vector7d> q;   ///< Positions [rad] at t.
  std::vector<Vector7d> qd;  ///< Velocities [rad/s] at t; zero at both ends.
  /// Time [s] at which the trajectory passes through path[i]: sample() there
  /// returns path[i] exactly.
  std::vector<double> waypoint_t;
  /// The piecewise cubic itself (Hermite form): knot times [s], positions and
  /// velocities. Empty if the trajectory was built from samples only.
  std::vector<double> knot_t;
  std::vector<Vector7d> knot_q, knot_qd;

  /// End of the motion [s] (the last knot; the last sample if there are no knots).
  double duration() const;
  /// Position and velocity at `time` [s], clamped to [0, end]: exact on the
  /// knots' cubic, else cubic Hermite between samples.
  /// @throws skillseq::Error if the trajectory is empty.
  void sample(double time, Vector7d& q_out, Vector7d& qd_out) const;
};

/// Default spacing of the knots the path is split into [rad, per joint].
inline constexpr double kDefaultKnotSpacing = 0.05;

/// Times `path` so that |qd_j| <= vmax_j and |qdd_j| <= amax_j everywhere,
/// starting and ending at rest, sampled at `dt` [s].
///
/// Method: segments are split into knots at most `max_knot_spacing` apart in
/// every joint (0: no split). Each knot gets a velocity direction (the
/// segment direction on a straight stretch; at a bend, per joint the harmonic
/// mean of the two directions, or zero where the joint reverses or stops) and
/// a speed from a forward/backward pass over the knots under the limits (as in
/// time-optimal path parameterization); each segment is the cubic Hermite
/// between its knots with the shortest duration whose exact per-joint velocity
/// and acceleration maxima are within the limits and which does not overshoot;
/// knots where no such duration exists get their speed lowered and the pass
/// repeats. Properties:
/// - passes through every waypoint, at waypoint_t[i]; no stops at waypoints
///   the path goes straight through;
/// - on a straight stretch it stays exactly on the line, with piecewise
///   constant acceleration (bang-coast-bang at the limits);
/// - no joint overshoots: between two knots each joint moves monotonically, so
///   the motion stays in the box spanned by the two knots and departs from the
///   piecewise-linear path (the part the planner checked) by at most
///   `max_knot_spacing` per joint, and only next to bends;
/// - a joint that reverses at a waypoint comes to rest there; the others keep
///   moving. Deterministic: same inputs, same samples.
/// @throws skillseq::Error for an empty path, non-finite values or
///   non-positive limits or dt.
JointTrajectory timeParameterize(const std::vector<Vector7d>& path, const Vector7d& vmax, const Vector7d& amax,
                                 double dt, double max_knot_spacing = kDefaultKnotSpacing);

namespace detail {
/// Whether the cubic Hermite segment p0 -> p1 with end velocities m0, m1 over
/// duration h [s] stays within vmax / amax (exact maxima) and is monotone in
/// every joint.
bool segmentFeasible(const Vector7d& p0, const Vector7d& p1, const Vector7d& m0, const Vector7d& m1, double h,
                     const Vector7d& vmax, const Vector7d& amax);
/// A duration [s] below which some joint's end acceleration exceeds amax, so
/// no shorter h is feasible (0 if none is known): what the duration scan skips.
double accelerationBound(const Vector7d& delta, const Vector7d& m0, const Vector7d& m1, const Vector7d& amax);
}  // namespace detail

}  // namespace skillseq::planning
