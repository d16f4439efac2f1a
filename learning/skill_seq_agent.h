// The paper's hierarchical agent (Li et al., "Learning a Skill-sequence-dependent
// Policy for Long-horizon Manipulation Tasks", §III): Q-learning over skill
// histories picks the skill, an MLP maps the observation to its parameters,
// trained on the saved successes with random under-sampling, explored with
// Algorithm 1 or 2.
#pragma once

#include <string_view>

#include "learning/agent.h"
#include "learning/dataset.h"
#include "learning/parameter_policy.h"
#include "learning/q_table.h"

namespace skillseq::learning {

enum class ExplorationScheme {
  kTraditional,     ///< Algorithm 1: both levels epsilon-greedy every episode, both updated.
  kImproved,        ///< Algorithm 2 as the text says: a coin (exploration.coin, fair by default) picks
                    ///< the level that explores, the other is greedy; low-explore episodes update only
                    ///< the low level (exploration.high_updates: always, both).
  kImprovedLiteral, ///< Algorithm 2's pseudocode: as kImproved, but the high level is epsilon-greedy
                    ///< in both branches.
};

std::string_view toString(ExplorationScheme s);  ///< "traditional", "improved", "improved-literal".

class SkillSeqAgent final : public Agent {
 public:
  /// Streams forked from `rng` by name: "init" (weights), "coin", "explore-high",
  /// "explore-low", "undersample", "train" (minibatch shuffles).
  SkillSeqAgent(const LearnerConfig& config, const EnvSpec& spec, ExplorationScheme scheme, Rng rng);

  const std::string& method() const override { return method_; }
  std::string beginEpisode() override;
  Decision act(const Observation& obs) override;
  void observe(const Observation& obs, const Decision& decision, const EnvStep& step) override;
  void endEpisode(bool truncated) override;
  std::unique_ptr<Policy> greedyPolicy() const override;
  StageCounts positiveSamples() const override { return data_.counts(); }
  SampleCounts positiveSampleSources() const override { return data_.sourceCounts(); }
  std::optional<std::array<double, 2>> parameters(const Observation& obs, SkillIndex skill) const override {
    return low_.predict(obs, skill);
  }
  void describe(std::ostream& out) const override;
  void save(CheckpointWriter& out) const override;
  void load(CheckpointReader& in) override;

  /// What the current episode does (set by beginEpisode).
  struct Mode {
    bool high_explores{true};
    bool low_explores{true};
    bool update_high{true};
    bool update_low{true};
  };
  const Mode& mode() const { return mode_; }
  const QTable& qTable() const { return q_; }
  QTable& qTable() { return q_; }
  const ParameterPolicy& lowLevel() const { return low_; }
  const Dataset& dataset() const { return data_; }
  const History& history() const { return history_; }
  /// The low level's exploration probability now: low_level.epsilon, raised
  /// while the stage the episode is at next has few samples (scarce_samples).
  double lowEpsilon() const;
  std::uint64_t highUpdates() const { return high_updates_; }  ///< Episodes that updated Q.
  std::uint64_t lowUpdates() const { return low_updates_; }    ///< Episodes that trained the net.
  const std::vector<std::size_t>& lastTrainingSet() const { return last_training_set_; }
  double lastLoss() const { return last_loss_; }

 private:
  struct Transition {
    History h;
    SkillIndex a;
    double r;
    History next;
  };
  static ParameterPolicy makeLowLevel(const LearnerConfig& c, const EnvSpec& spec, const Rng& rng);
  /// high_level.state: skills_outcomes (histories mark the skills that finished a stage).
  bool outcomes() const { return config_.high_level.state == "skills_outcomes"; }

  LearnerConfig config_;
  EnvSpec spec_;
  ExplorationScheme scheme_;
  std::string method_;
  Rng coin_, explore_high_, explore_low_, undersample_, train_;
  QTable q_;
  ParameterPolicy low_;
  Dataset data_;
  Mode mode_;
  History history_;
  int stage_{0};  ///< Stages the current episode has reached (the next one is stage_ + 1).
  std::vector<std::size_t> unconfirmed_;  ///< This episode's samples awaiting confirm_stages more stages.
  std::vector<Transition> episode_;
  std::uint64_t episodes_{0};
  std::uint64_t high_updates_{0}, low_updates_{0};
  std::vector<std::size_t> last_training_set_;
  double last_loss_{0.0};
};

}  // namespace skillseq::learning
