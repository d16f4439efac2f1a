#include "planning/cartesian_path.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::planning {

std::string_view toString(CartesianPath::Status status) {
  switch (status) {
    case CartesianPath::Status::kOk: return "ok";
    case CartesianPath::Status::kIkFailed: return "ik_failed";
    case CartesianPath::Status::kJointJump: return "joint_jump";
    case CartesianPath::Status::kInvalid: return "invalid";
  }
  return "unknown";
}

void CartesianConfig::validate() const {
  requireThat(step > 0.0 && std::isfinite(step), "cartesian.step", step, "must be > 0");
  requireThat(rotation_step > 0.0 && std::isfinite(rotation_step), "cartesian.rotation_step",
              rotation_step, "must be > 0");
  requireThat(max_joint_jump > 0.0 && std::isfinite(max_joint_jump), "cartesian.max_joint_jump",
              max_joint_jump, "must be > 0");
}

CartesianConfig CartesianConfig::read(ConfigMap& map) { return read(map, CartesianConfig{}); }

CartesianConfig CartesianConfig::read(ConfigMap& map, const CartesianConfig& defaults) {
  CartesianConfig c = defaults;
  map.read("step", c.step, 1e-6, 1.0);
  map.read("rotation_step", c.rotation_step, 1e-6, 3.2);
  map.read("max_joint_jump", c.max_joint_jump, 1e-6, 6.3);
  c.validate();
  return c;
}

CartesianPath planCartesianLine(const Kinematics& kin, const Vector7d& q_start,
                                const Eigen::Isometry3d& X_WT_goal, const CartesianConfig& config,
                                const IkConfig& ik_config, Rng& rng,
                                const std::function<bool(const Vector7d&)>& valid) {
  CartesianPath path;
  path.waypoints.push_back(q_start);

  const Eigen::Isometry3d X_start = kin.tcpPose(q_start);
  const Eigen::Vector3d p0 = X_start.translation();
  const Eigen::Vector3d p1 = X_WT_goal.translation();
  const Eigen::Quaterniond r0(X_start.linear());
  const Eigen::Quaterniond r1(X_WT_goal.linear());
  const double distance = (p1 - p0).norm();
  const double angle = r0.angularDistance(r1);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(distance / config.step,
                                                                angle / config.rotation_step))));
  path.waypoints.reserve(static_cast<std::size_t>(n) + 1);

  IkConfig ik = ik_config;
  ik.restarts = 0;
  Vector7d q_prev = q_start;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = i == n ? p1 : Eigen::Vector3d(p0 + s * (p1 - p0));
    X.linear() = (i == n ? r1 : r0.slerp(s, r1)).toRotationMatrix();

    const IkResult r = solveIk(kin, X, q_prev, ik, rng);
    std::ostringstream why;
    if (!r.solved()) {
      path.status = CartesianPath::Status::kIkFailed;
      why << "IK " << toString(r.status) << " at point " << i << '/' << n << " (s = " << s
          << "): position error " << r.position_error << " m, orientation error "
          << r.orientation_error << " rad";
    } else if (const double jump = (r.q - q_prev).lpNorm<Eigen::Infinity>();
               jump > config.max_joint_jump) {
      path.status = CartesianPath::Status::kJointJump;
      why << "joint jump " << jump << " rad > " << config.max_joint_jump << " at point " << i
          << '/' << n << " (s = " << s << ")";
    } else if (valid && !valid(r.q)) {
      path.status = CartesianPath::Status::kInvalid;
      why << "invalid configuration at point " << i << '/' << n << " (s = " << s << ")";
    } else {
      path.waypoints.push_back(r.q);
      path.fraction = s;
      q_prev = r.q;
      continue;
    }
    path.detail = why.str();
    return path;
  }
  path.fraction = 1.0;
  return path;
}

}  // namespace skillseq::planning
