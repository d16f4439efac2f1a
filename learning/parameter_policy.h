// The low-level policy: theta = net(o) for the chosen skill (paper §III-B),
// trained by minimizing J = (net(o) - theta)^2 over the saved successes.
#pragma once

#include <array>
#include <vector>

#include "learning/adam.h"
#include "learning/dataset.h"
#include "learning/environment.h"
#include "learning/learner_config.h"
#include "learning/mlp.h"

namespace skillseq::learning {

/// Inputs (low_level.input: observation): the observation mapped to [-1, 1] by
/// the env's observation bounds (low_level.input_bounds: the workspace or the
/// sampled ranges), plus a one-hot of the skill instance for the shared
/// network; (input: target) the instance's target (3 entries, same bounds) plus
/// a one-hot of its skill, sized independently of the task's objects; (input:
/// target_contents) also what the target holds: up to kContentSlots blocks
/// inside it (a Put into a drawer), in the task's block order, each its offset
/// from the target scaled by the target's half sizes and a 1 (0, 0, 0 for an
/// empty slot), so a second and third Put can aim where the drawer is free. Outputs: (x, y) in the network's frame
/// (low_level.parameter_frame: world, or relative to the skill's reference
/// point) mapped to [-1, 1] by that frame's box, so J is the paper's cost with
/// each coordinate scaled by 2 / (box width); actions are clipped to the box.
/// Every returned theta is in the world frame, which is what the skill receives.
/// Skills listed in low_level.grid_skills take theta from a grid head instead
/// (learning/grid_head.h): a network of the same inputs whose outputs are the
/// logits of the cells over the same box; predict() gives the most probable
/// cell's centre. Its networks follow the regression ones in network(i) (one
/// if shared, else one per instance of a grid skill), so checkpoints hold both.
class ParameterPolicy {
 public:
  /// input: target: the target's x, y, z.
  static constexpr int kTargetInputs = 3;
  /// input: target_contents: blocks reported per target (x, y offset and a flag each).
  static constexpr int kContentSlots = 3;

  /// Initializes the network(s) from `init` (shared: one; else one per skill instance, in order).
  ParameterPolicy(const LowLevelConfig& config, const EnvSpec& spec, Rng& init);

  /// net(o) for `skill`, in env units, clipped to the skill's bounds.
  std::array<double, 2> predict(const Observation& obs, SkillIndex skill) const;
  /// With probability epsilon an exploratory theta, else predict(). Draws one
  /// uniform01 for the coin, then, when exploring, two uniforms (exploration
  /// "uniform": theta uniform in the frame's box) or two normals (exploration
  /// "gaussian": clip(net(o) + N(0, noise^2)) per coordinate, in the box's [-1, 1] units).
  std::array<double, 2> sample(const Observation& obs, SkillIndex skill, double epsilon, Rng& rng,
                               bool* explored = nullptr) const;

  /// low_level.steps_per_update 0: `epochs` passes over data[indices] (each pass
  /// shuffled with `rng`, minibatches of batch_size, one Adam step each); K > 0:
  /// K Adam steps per network, each on min(batch_size, n) of its samples drawn
  /// without replacement with `rng`. Grid heads train after the regression
  /// networks, the same way, on their skills' samples. Returns the mean over the
  /// trained networks of the mean minibatch loss of the last pass (of the K
  /// steps; cross-entropy for a grid head), 0 if nothing was trained.
  double train(const Dataset& data, const std::vector<std::size_t>& indices, Rng& rng);

  /// Network input for `obs` and `skill` (exposed for unit testing only).
  Eigen::VectorXd input(const Observation& obs, SkillIndex skill) const;
  /// theta in the network's frame mapped to [-1, 1] by that frame's box (exposed for unit testing only).
  Eigen::Vector2d normalizeTheta(SkillIndex skill, double x, double y) const;
  /// The origin of the network's frame for `skill` at `obs` in world coordinates:
  /// (0, 0) in the world frame, the skill's reference point in the object frame.
  std::array<double, 2> origin(const Observation& obs, SkillIndex skill) const;
  /// The box theta lives in, in the network's frame (the world or the relative box).
  const ParamBounds& box(SkillIndex skill) const;
  /// World theta -> the network's frame (the training target before normalizeTheta).
  std::array<double, 2> toFrame(const Observation& obs, SkillIndex skill, double x, double y) const;
  /// The network's frame -> world theta.
  std::array<double, 2> toWorld(const Observation& obs, SkillIndex skill, double u, double v) const;

  /// Inputs before the skill one-hot: the target's 3, and 3 per content slot (input: target_contents).
  int targetInputs() const { return kTargetInputs + (contents_inputs_ ? 3 * kContentSlots : 0); }
  int numNetworks() const { return static_cast<int>(nets_.size()); }
  Mlp& network(int i) { return nets_[static_cast<std::size_t>(i)]; }
  const Mlp& network(int i) const { return nets_[static_cast<std::size_t>(i)]; }
  Adam& optimizer(int i) { return adams_[static_cast<std::size_t>(i)]; }
  const Adam& optimizer(int i) const { return adams_[static_cast<std::size_t>(i)]; }
  int networkOf(SkillIndex skill) const { return config_.shared ? 0 : skill; }
  /// The grid head's network for `skill` in network(i), or -1 if it regresses theta.
  int gridNetworkOf(SkillIndex skill) const { return grid_net_[static_cast<std::size_t>(skill)]; }
  /// The network's output for `skill` at `obs` in [-1, 1] units (unclipped for
  /// regression; the most probable cell's centre for a grid skill).
  Eigen::Vector2d outputUnits(const Observation& obs, SkillIndex skill) const;

 private:
  double trainNetwork(int net, bool grid, const Dataset& data, std::vector<std::size_t> indices, Rng& rng);
  /// One Adam step on data[indices[begin, end)]; returns the minibatch loss.
  double trainStep(int net, bool grid, const Dataset& data, const std::vector<std::size_t>& indices,
                   std::size_t begin, std::size_t end, Eigen::VectorXd& grad);
  /// [-1, 1] network units (clipped) -> world theta.
  std::array<double, 2> fromUnits(const Observation& obs, SkillIndex skill, double u, double v) const;
  LowLevelConfig config_;
  EnvSpec spec_;
  bool object_frame_{false};
  bool gaussian_{false};
  bool sampled_inputs_{false};  ///< input_bounds: randomization (spec_.sampled_low/high).
  bool target_inputs_{false};   ///< input: target or target_contents (the instance's target, a skill one-hot).
  bool contents_inputs_{false};  ///< input: target_contents (and the blocks inside the target).
  std::vector<int> skill_kinds_;  ///< input: target; per instance, its skill (SkillId) for the one-hot.
  std::vector<int> grid_net_;  ///< Per instance: its grid network's index in nets_, or -1.
  int regression_nets_{0};     ///< nets_[0, this) regress theta; the rest are grid heads.
  std::vector<Mlp> nets_;
  std::vector<Adam> adams_;
};

}  // namespace skillseq::learning
