// How far the arm's bodies can move when its joints change: the bound that lets
// the world advance a stretch of free motion without collision detection.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "world/robot_model.h"
#include "world/world_state.h"

namespace skillseq::world::detail {

/// For a point p on a moving robot body b, |p(q + dq, s + ds) - p(q, s)| <=
/// sum_j reach(b, j) |dq_j| + |ds_b|, in every configuration: reach(b, j)
/// bounds the distance from joint j's origin (on its axis) to any point of b's
/// collision shapes, over the chain's lengths and the prismatic ranges between
/// them; ds_b is b's own finger slider (0 for arm links). Along the straight
/// joint-space segment a point's speed is at most sum_j |qdot_j| |p - o_j|.
class MotionBound {
 public:
  /// One rigid body: the link whose frame it follows and every link merged
  /// into it by fixed joints (ref_link included).
  struct Body {
    int ref_link{-1};
    std::vector<int> links;
  };

  MotionBound() = default;
  MotionBound(const RobotModel& robot, const std::vector<Body>& bodies);

  /// The bound for body `body` given |dq| per arm joint and its finger's |ds| [m].
  double displacement(std::size_t body, const Vector7d& abs_dq, double abs_ds) const {
    const std::array<double, 7>& r = reach_[body];
    double d = abs_ds;
    for (int j = 0; j < 7; ++j) d += r[static_cast<std::size_t>(j)] * abs_dq[j];
    return d;
  }
  /// reach(b, j) [m]; 0 where joint j does not move body b.
  const std::array<double, 7>& reach(std::size_t body) const { return reach_[body]; }
  std::size_t bodies() const { return reach_.size(); }

 private:
  std::vector<std::array<double, 7>> reach_;
};

/// Radius of a ball about the shape's origin that contains it [m].
double boundingRadius(const Shape& shape);

}  // namespace skillseq::world::detail
