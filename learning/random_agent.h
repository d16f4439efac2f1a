// The floor: uniformly random skills and parameters, no learning.
#pragma once

#include "learning/agent.h"

namespace skillseq::learning {

/// Skill uniform over the four, (x, y) uniform in its bounds, from stream
/// "explore" in training and from the caller's stream in evaluation.
class RandomAgent final : public Agent {
 public:
  RandomAgent(const LearnerConfig& config, const EnvSpec& spec, Rng rng);
  const std::string& method() const override { return method_; }
  std::string beginEpisode() override { return "random"; }
  Decision act(const Observation& obs) override;
  void observe(const Observation& obs, const Decision& decision, const EnvStep& step) override;
  void endEpisode(bool) override {}
  std::unique_ptr<Policy> greedyPolicy() const override;
  StageCounts positiveSamples() const override { return counts_; }
  SampleCounts positiveSampleSources() const override { return {counts_, counts_, counts_}; }  ///< All random.
  std::optional<std::array<double, 2>> parameters(const Observation&, SkillIndex) const override { return std::nullopt; }
  void describe(std::ostream& out) const override;
  void save(CheckpointWriter& out) const override;
  void load(CheckpointReader& in) override;

  /// A uniformly random action (exposed for the policy and tests).
  static Action randomAction(const EnvSpec& spec, Rng& rng);

 private:
  std::string method_{"random"};
  EnvSpec spec_;
  Rng explore_;
  std::uint64_t eval_key_;  ///< From the run's stream: evaluations differ between run seeds.
  StageCounts counts_;
};

}  // namespace skillseq::learning
