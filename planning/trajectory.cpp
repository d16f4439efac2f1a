#include "planning/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "world/error.h"

namespace skillseq::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One joint's cubic on [0, h] in Hermite form.
struct Cubic {
  double p0, p1, m0, m1, h;

  void eval(double tau, double& q, double& v) const {
    const double t2 = tau * tau, t3 = t2 * tau;
    q = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + tau) * h * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * h * m1;
    const double d = (p1 - p0) / h;
    v = (-6 * t2 + 6 * tau) * d + (3 * t2 - 4 * tau + 1) * m0 + (3 * t2 - 2 * tau) * m1;
  }

  /// Largest |velocity| and |acceleration| on the segment (exact).
  void maxima(double& vmax, double& amax) const {
    const double d = (p1 - p0) / h;
    // v(tau) = A tau^2 + B tau + C, acceleration (2 A tau + B) / h.
    const double A = 3 * (m0 + m1 - 2 * d), B = 6 * d - 4 * m0 - 2 * m1, C = m0;
    vmax = std::max(std::abs(m0), std::abs(m1));
    if (A != 0.0) {
      const double tau = -B / (2 * A);
      if (tau > 0.0 && tau < 1.0) vmax = std::max(vmax, std::abs(C - B * B / (4 * A)));
    }
    amax = std::max(std::abs(B), std::abs(2 * A + B)) / h;
  }
};

}  // namespace

namespace detail {

/// Whether the segment p0->p1 with end velocities m0, m1 over duration h stays
/// within the limits and is monotone in every joint (Fritsch-Carlson: the end
/// slopes are at most 3x the secant slope and of its sign).
bool segmentFeasible(const Vector7d& p0, const Vector7d& p1, const Vector7d& m0, const Vector7d& m1, double h,
                     const Vector7d& vmax, const Vector7d& amax) {
  constexpr double kTol = 1e-12;
  for (int j = 0; j < 7; ++j) {
    const double delta = p1[j] - p0[j];
    if (delta == 0.0) {
      if (m0[j] != 0.0 || m1[j] != 0.0) return false;
      continue;
    }
    const double alpha = m0[j] * h / delta, beta = m1[j] * h / delta;
    if (alpha < 0.0 || beta < 0.0 || alpha > 3 * (1 + kTol) || beta > 3 * (1 + kTol)) return false;
    double v = 0.0, a = 0.0;
    Cubic{p0[j], p1[j], m0[j], m1[j], h}.maxima(v, a);
    if (v > vmax[j] * (1 + kTol) || a > amax[j] * (1 + kTol)) return false;
  }
  return true;
}

/// A duration below which some joint's acceleration at an end of the segment
/// exceeds its limit, whatever else holds (0 if none is known). At tau = 0 the
/// acceleration is (6 delta / h - 4 m0 - 2 m1) / h, at tau = 1 (2 m0 + 4 m1 -
/// 6 delta / h) / h; with x = 1 / h both exceed a once 6 |delta| x^2 - c x > a,
/// c the end's |m| term. Shrunk by 1e-6 so that rounding in segmentFeasible
/// never makes a duration below it feasible.
double accelerationBound(const Vector7d& delta, const Vector7d& m0, const Vector7d& m1, const Vector7d& amax) {
  double bound = 0.0;
  for (int j = 0; j < 7; ++j) {
    const double d = std::abs(delta[j]);
    if (d == 0.0) continue;
    const double a = amax[j] * (1 + 1e-9);
    for (double c : {std::abs(4 * m0[j] + 2 * m1[j]), std::abs(2 * m0[j] + 4 * m1[j])}) {
      const double x = (c + std::sqrt(c * c + 24 * d * a)) / (12 * d);
      bound = std::max(bound, (1 - 1e-6) / x);
    }
  }
  return bound;
}

}  // namespace detail

namespace {

using detail::accelerationBound;
using detail::segmentFeasible;

/// Shortest feasible duration of a segment (to 1 %), or +inf if none (end
/// speeds too high for it). Scans up from the mean-velocity bound. With both
/// end velocities along the segment, the constant-acceleration duration
/// 2 |delta|^2 / (delta . (m0 + m1)) is tried on its own as well: the speed
/// pass makes it feasible, but often as the only feasible duration nearby.
double segmentDuration(const Vector7d& p0, const Vector7d& p1, const Vector7d& m0, const Vector7d& m1,
                       const Vector7d& vmax, const Vector7d& amax) {
  const Vector7d delta = p1 - p0;
  double h = (delta.cwiseAbs().array() / vmax.array()).maxCoeff();
  if (m0.isZero() && m1.isZero())  // rest to rest: a = 6 |delta| / h^2 at the ends
    h = std::max(h, (6 * delta.cwiseAbs().array() / amax.array()).sqrt().maxCoeff());
  // No overshoot requires h <= 3 |delta_j| / |m_j|.
  double h_max = kInf;
  for (int j = 0; j < 7; ++j)
    for (double m : {m0[j], m1[j]})
      if (m != 0.0) h_max = std::min(h_max, 3 * std::abs(delta[j]) / std::abs(m));
  const double along = delta.dot(m0 + m1);
  double h_const = along > 0.0 ? 2 * delta.squaredNorm() / along : kInf;
  // Below h_accel the end accelerations exceed amax for sure: the scan steps
  // over those durations without testing them (the same grid, the same result).
  const double h_accel = accelerationBound(delta, m0, m1, amax);
  for (int i = 0; i < 5000 && h <= h_max * (1 + 1e-12); ++i, h *= 1.01) {
    if (h_const <= h) {
      if (segmentFeasible(p0, p1, m0, m1, h_const, vmax, amax)) return h_const;
      h_const = kInf;
    }
    if (h >= h_accel && segmentFeasible(p0, p1, m0, m1, h, vmax, amax)) return h;
  }
  return kInf;
}

std::string str(double v) { return std::to_string(v); }

}  // namespace

double JointTrajectory::duration() const {
  if (!knot_t.empty()) return knot_t.back();
  return t.empty() ? 0.0 : t.back();
}

void JointTrajectory::sample(double time, Vector7d& q_out, Vector7d& qd_out) const {
  const bool knots = knot_t.size() >= 2;
  const std::vector<double>& ts = knots ? knot_t : t;
  const std::vector<Vector7d>& qs = knots ? knot_q : q;
  const std::vector<Vector7d>& vs = knots ? knot_qd : qd;
  if (ts.empty()) throw Error("JointTrajectory::sample: empty trajectory");
  if (ts.size() == 1 || time <= ts.front()) {
    q_out = qs.front();
    qd_out = vs.front();
    return;
  }
  if (time >= ts.back()) {
    q_out = qs.back();
    qd_out = vs.back();
    return;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), time) - ts.begin()) - 1;
  const double h = ts[i + 1] - ts[i];
  const double tau = (time - ts[i]) / h;
  for (int j = 0; j < 7; ++j) Cubic{qs[i][j], qs[i + 1][j], vs[i][j], vs[i + 1][j], h}.eval(tau, q_out[j], qd_out[j]);
}

JointTrajectory timeParameterize(const std::vector<Vector7d>& path, const Vector7d& vmax, const Vector7d& amax,
                                 double dt, double max_knot_spacing) {
  if (path.empty()) throw Error("timeParameterize: empty path");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("timeParameterize: dt must be > 0 (got " + str(dt) + ")");
  if (!(max_knot_spacing >= 0.0) || !std::isfinite(max_knot_spacing))
    throw Error("timeParameterize: max_knot_spacing must be >= 0 (got " + str(max_knot_spacing) + ")");
  for (int j = 0; j < 7; ++j) {
    if (!(vmax[j] > 0.0) || !std::isfinite(vmax[j]))
      throw Error("timeParameterize: vmax[" + std::to_string(j) + "] must be > 0 (got " + str(vmax[j]) + ")");
    if (!(amax[j] > 0.0) || !std::isfinite(amax[j]))
      throw Error("timeParameterize: amax[" + std::to_string(j) + "] must be > 0 (got " + str(amax[j]) + ")");
  }
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!path[i].allFinite()) throw Error("timeParameterize: waypoint " + std::to_string(i) + " is not finite");

  // Knots: the waypoints (repeats merged), segments split to the spacing.
  std::vector<Vector7d> knots{path.front()};
  std::vector<std::size_t> waypoint_knot{0};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vector7d& a = path[i - 1];
    const Vector7d& b = path[i];
    const double extent = (b - a).cwiseAbs().maxCoeff();
    if (extent > 0.0) {
      const int pieces =
          max_knot_spacing > 0.0 ? std::max(1, static_cast<int>(std::ceil(extent / max_knot_spacing))) : 1;
      for (int k = 1; k < pieces; ++k) knots.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
      knots.push_back(b);
    }
    waypoint_knot.push_back(knots.size() - 1);
  }
  const std::size_t segments = knots.size() - 1;

  JointTrajectory traj;
  if (segments == 0) {
    traj.t = {0.0};
    traj.q = {knots.front()};
    traj.qd = {Vector7d::Zero()};
    traj.waypoint_t.assign(path.size(), 0.0);
    traj.knot_t = {0.0};
    traj.knot_q = traj.q;
    traj.knot_qd = traj.qd;
    return traj;
  }

  // Segment lengths, directions and the acceleration they allow along them.
  std::vector<double> length(segments), accel(segments);
  std::vector<Vector7d> dir(segments);
  for (std::size_t k = 0; k < segments; ++k) {
    const Vector7d delta = knots[k + 1] - knots[k];
    length[k] = delta.norm();
    dir[k] = delta / length[k];
    accel[k] = kInf;
    for (int j = 0; j < 7; ++j)
      if (dir[k][j] != 0.0) accel[k] = std::min(accel[k], amax[j] / std::abs(dir[k][j]));
  }
  // Knot velocity directions and the speed the velocity limits allow.
  std::vector<Vector7d> shape(knots.size(), Vector7d::Zero());
  std::vector<double> cap(knots.size(), 0.0);
  for (std::size_t k = 1; k < segments; ++k) {
    for (int j = 0; j < 7; ++j) {
      const double a = dir[k - 1][j], b = dir[k][j];
      if (a * b > 0.0) shape[k][j] = 2 * a * b / (a + b);
    }
    cap[k] = shape[k].isZero() ? 0.0 : kInf;
    for (int j = 0; j < 7; ++j)
      if (shape[k][j] != 0.0) cap[k] = std::min(cap[k], vmax[j] / std::abs(shape[k][j]));
  }

  // Speeds: forward/backward pass; lower the knots of infeasible segments and repeat.
  std::vector<double> scale(knots.size(), 1.0), speed(knots.size()), h(segments);
  std::vector<Vector7d> m(knots.size());
  constexpr int kMaxRounds = 200;  // then stop at every knot: always feasible
  // A segment's duration depends only on its knots and end velocities: rounds
  // that leave both ends as they were reuse it (two thirds of the calls).
  std::vector<Vector7d> m_done(knots.size());
  std::vector<char> h_done(segments, 0);
  for (int round = 0;; ++round) {
    SKILLSEQ_DEMAND(round <= kMaxRounds);
    if (round == kMaxRounds) std::fill(scale.begin(), scale.end(), 0.0);
    for (std::size_t k = 0; k < knots.size(); ++k) speed[k] = cap[k] * scale[k];
    for (std::size_t k = 0; k < segments; ++k)
      speed[k + 1] = std::min(speed[k + 1], std::sqrt(speed[k] * speed[k] + 2 * accel[k] * length[k]));
    for (std::size_t k = segments; k-- > 0;)
      speed[k] = std::min(speed[k], std::sqrt(speed[k + 1] * speed[k + 1] + 2 * accel[k] * length[k]));
    for (std::size_t k = 0; k < knots.size(); ++k) m[k] = speed[k] * shape[k];
    bool ok = true;
    for (std::size_t k = 0; k < segments; ++k) {
      if (!h_done[k] || m[k] != m_done[k] || m[k + 1] != m_done[k + 1])
        h[k] = segmentDuration(knots[k], knots[k + 1], m[k], m[k + 1], vmax, amax);
      h_done[k] = 1;
      if (std::isfinite(h[k])) continue;
      ok = false;
      // The speed pass makes a segment whose end velocities both point along
      // it feasible, so lower only the ends that turn (both if neither does).
      const Vector7d along = dir[k];
      const auto turns = [&](std::size_t end) {
        return !m[end].isZero() && (m[end] - m[end].dot(along) * along).norm() > 1e-12 * m[end].norm();
      };
      const bool any_turns = turns(k) || turns(k + 1);
      for (std::size_t end : {k, k + 1}) {
        if (any_turns && !turns(end)) continue;
        // Scale from the speed actually used, so a pass-limited knot drops too.
        scale[end] = cap[end] > 0.0 && std::isfinite(cap[end]) ? std::min(scale[end], speed[end] / cap[end]) * 0.9
                                                                : 0.0;
        if (scale[end] < 1e-3) scale[end] = 0.0;
      }
    }
    if (ok) break;
    m_done = m;
  }

  traj.knot_t.resize(knots.size());
  traj.knot_t[0] = 0.0;
  for (std::size_t k = 0; k < segments; ++k) traj.knot_t[k + 1] = traj.knot_t[k] + h[k];
  traj.knot_q = knots;
  traj.knot_qd = m;
  for (std::size_t knot : waypoint_knot) traj.waypoint_t.push_back(traj.knot_t[knot]);

  // Samples on the dt grid, up to the first grid time at or after the end.
  const double end = traj.knot_t.back();
  const auto samples = static_cast<std::size_t>(std::ceil(end / dt)) + 1;
  traj.t.resize(samples);
  traj.q.resize(samples);
  traj.qd.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    traj.t[i] = static_cast<double>(i) * dt;
    traj.sample(traj.t[i], traj.q[i], traj.qd[i]);
  }
  return traj;
}

}  // namespace skillseq::planning
