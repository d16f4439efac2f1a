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

/// Inputs: the observation mapped to [-1, 1] by the env's observation bounds
/// (plus a one-hot of the skill for the shared network). Outputs: (x, y)
/// mapped to [-1, 1] by the skill's parameter bounds, so J is the paper's cost
/// with each coordinate scaled by 2 / (bound width); actions are clipped to the bounds.
class ParameterPolicy {
 public:
  /// Initializes the network(s) from `init` (shared: one; else one per skill, in SkillId order).
  ParameterPolicy(const LowLevelConfig& config, const EnvSpec& spec, Rng& init);

  /// net(o) for `skill`, in env units, clipped to the skill's bounds.
  std::array<double, 2> predict(const Observation& obs, SkillId skill) const;
  /// With probability epsilon theta uniform in the skill's bounds, else predict().
  /// Draws one uniform01 for the coin, then two uniforms when exploring.
  std::array<double, 2> sample(const Observation& obs, SkillId skill, double epsilon, Rng& rng,
                               bool* explored = nullptr) const;

  /// `epochs` passes over data[indices] (each pass shuffled with `rng`, minibatches
  /// of batch_size, one Adam step each). Returns the mean minibatch loss of the
  /// last pass (0 if nothing was trained).
  double train(const Dataset& data, const std::vector<std::size_t>& indices, Rng& rng);

  /// Network input for `obs` and `skill` (exposed for unit testing only).
  Eigen::VectorXd input(const Observation& obs, SkillId skill) const;
  /// theta mapped to [-1, 1] by the skill's bounds (exposed for unit testing only).
  Eigen::Vector2d normalizeTheta(SkillId skill, double x, double y) const;

  int numNetworks() const { return static_cast<int>(nets_.size()); }
  Mlp& network(int i) { return nets_[static_cast<std::size_t>(i)]; }
  const Mlp& network(int i) const { return nets_[static_cast<std::size_t>(i)]; }
  Adam& optimizer(int i) { return adams_[static_cast<std::size_t>(i)]; }
  const Adam& optimizer(int i) const { return adams_[static_cast<std::size_t>(i)]; }
  int networkOf(SkillId skill) const { return config_.shared ? 0 : skillIndex(skill); }

 private:
  double trainNetwork(int net, const Dataset& data, std::vector<std::size_t> indices, Rng& rng);
  LowLevelConfig config_;
  EnvSpec spec_;
  std::vector<Mlp> nets_;
  std::vector<Adam> adams_;
};

}  // namespace skillseq::learning
