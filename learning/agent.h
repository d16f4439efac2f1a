// The interface every learner implements (the paper's agent, the random floor,
// and later baselines such as PPO and task schemas), and a registry by method name.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "learning/checkpoint.h"
#include "learning/dataset.h"
#include "learning/environment.h"
#include "learning/learner_config.h"
#include "world/rng.h"

namespace skillseq::learning {

/// One training action and how it was chosen.
struct Decision {
  Action action;
  bool skill_explored{false};   ///< The skill came from exploration, not the policy.
  bool params_explored{false};  ///< The parameters came from exploration.
};

/// The greedy (evaluation) policy of an agent: no exploration, no learning.
class Policy {
 public:
  virtual ~Policy() = default;
  virtual void beginEpisode() = 0;
  /// The policy's action; `rng` only breaks ties (or drives a stochastic policy).
  virtual Action act(const Observation& obs, Rng& rng) = 0;
  virtual void observe(const Action& action, const EnvStep& step) = 0;
};

/// A learner driven by the Trainer: one episode at a time, all randomness from
/// streams forked from the Rng it was built with, all state in save()/load().
class Agent {
 public:
  virtual ~Agent() = default;
  virtual const std::string& method() const = 0;
  /// Starts a training episode; returns which level explores in it
  /// ("both", "low", "high", "random", or "none").
  virtual std::string beginEpisode() = 0;
  virtual Decision act(const Observation& obs) = 0;
  /// `obs` is the observation the decision was made from; `step` what followed.
  virtual void observe(const Observation& obs, const Decision& decision, const EnvStep& step) = 0;
  /// Ends the episode with the updates its scheme prescribes. `truncated`: the
  /// step budget cut it (the last state is not terminal).
  virtual void endEpisode(bool truncated) = 0;
  /// The greedy policy over the agent's current state (valid while the agent lives).
  virtual std::unique_ptr<Policy> greedyPolicy() const = 0;
  /// Positive samples saved so far per stage (index 0 = stage 1).
  virtual StageCounts positiveSamples() const = 0;
  /// The same split by the source of each sample's theta and skill (sources.csv).
  /// Agents without an exploratory draw to tell apart (ppo, schema) report none explored.
  virtual SampleCounts positiveSampleSources() const {
    SampleCounts c = SampleCounts::zeros(static_cast<int>(positiveSamples().size()));
    c.total = positiveSamples();
    return c;
  }
  /// The low level's greedy (x, y) for `skill` at `obs`, if the agent has one (inspect).
  virtual std::optional<std::array<double, 2>> parameters(const Observation& obs, SkillIndex skill) const = 0;
  /// Human-readable state for `skillseq inspect` (the Q table, network sizes...).
  virtual void describe(std::ostream& out) const = 0;
  virtual void save(CheckpointWriter& out) const = 0;
  virtual void load(CheckpointReader& in) = 0;
};

/// Builds an agent for a method: config, the environment's spec, the agent's root stream.
using AgentFactory =
    std::function<std::unique_ptr<Agent>(const LearnerConfig& config, const EnvSpec& spec, Rng rng)>;

/// Maps method names to factories; an explicit object, filled by addDefaultAgents().
class AgentRegistry {
 public:
  void add(const std::string& method, AgentFactory factory);  ///< @throws Error on duplicates.
  /// @throws ConfigError "unknown method 'x'; known: ...".
  std::unique_ptr<Agent> make(const LearnerConfig& config, const EnvSpec& spec, Rng rng) const;
  std::vector<std::string> names() const;  ///< Sorted.
  bool has(const std::string& method) const { return factories_.count(method) > 0; }
  /// @throws ConfigError "unknown method 'x'; known: ..." unless has(method).
  void require(const std::string& method) const;

 private:
  std::map<std::string, AgentFactory> factories_;
};

/// traditional, improved, improved-literal (the paper's agent), random, and the
/// baselines ppo and schema.
void addDefaultAgents(AgentRegistry& registry);

}  // namespace skillseq::learning
