// The PPO baselines of the paper's §IV-C: PPO (Schulman et al., "Proximal Policy
// Optimization Algorithms", 2017) on the hybrid action (skill, x, y) in the
// style of H-PPO (Fan et al., "Hybrid Actor-Critic Reinforcement Learning in
// Parameterized Action Space", 2019), and the same machinery with a
// state-independent skill sequence (task schema, see task_schema.h).
//
// The policy sees the current observation only (no skill history: the paper's
// point). A shared MLP trunk (32-64-32) feeds a categorical head over the
// task's skill instances (ppo only), a diagonal Gaussian head per skill for its
// (x, y), and a value head; every size comes from the environment's spec. Squashing: the Gaussians live in the skill's parameter box mapped
// to [-1, 1]; a sample u is unbounded, its log-prob is that of u, and only the
// action sent to the env is clipped to [-1, 1] and mapped to the box (CleanRL's
// ppo_continuous_action: clip for the env only, no log-prob correction).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "learning/adam.h"
#include "learning/agent.h"
#include "learning/mlp.h"
#include "learning/ppo_config.h"

namespace skillseq::learning {

/// Running mean and variance (gym's RunningMeanStd: count starts at 1e-4).
struct RunningMeanStd {
  Eigen::VectorXd mean, var;
  double count{1e-4};
  RunningMeanStd() = default;
  explicit RunningMeanStd(int size) : mean(Eigen::VectorXd::Zero(size)), var(Eigen::VectorXd::Ones(size)) {}
  void update(const Eigen::VectorXd& x);  ///< One sample (Chan et al.'s parallel formula).
};

/// The networks and free parameters of a hybrid policy over K skills. Flat
/// parameter layout (what Adam and the gradient see): [MLP | log_std
/// (skill-major, x then y) | schema logits (K per time step, time-major; schema only)].
class HybridPolicyModel {
 public:
  HybridPolicyModel() = default;
  /// `schema_steps` > 0: skill logits are a free num_skills x schema_steps table
  /// indexed by the time step (task schema); 0: a categorical head on the trunk (ppo).
  HybridPolicyModel(int observation_size, int num_skills, const PpoConfig& config, int schema_steps);
  /// Glorot trunk (Mlp::initialize), then the policy output rows scaled by 0.01
  /// (CleanRL's small-gain actor output layer), log_std = log_std_init, logits 0.
  void initialize(Rng& rng);

  struct Heads {
    Eigen::VectorXd logits;                          ///< Skill logits, one per skill.
    Eigen::Matrix<double, 2, Eigen::Dynamic> mean;   ///< (x, y) means per skill, normalized box.
    double value{0.0};
  };
  /// Heads for a normalized observation at time step `t` (used by the schema).
  Heads heads(const Eigen::VectorXd& obs, int t) const;
  /// Heads from a column of the trunk's output.
  Heads headsFromOutput(const Eigen::VectorXd& out, int t) const;

  bool isSchema() const { return schema_steps_ > 0; }
  int schemaSteps() const { return schema_steps_; }
  int numSkills() const { return num_skills_; }
  int logitRows() const { return isSchema() ? 0 : num_skills_; }
  int meanRow(int skill) const { return logitRows() + 2 * skill; }  ///< x; y is the next row.
  int valueRow() const { return logitRows() + 2 * num_skills_; }
  /// The time step a schema uses at step t (the last one beyond its length).
  int schemaColumn(int t) const { return std::min(t, schema_steps_ - 1); }

  Mlp& net() { return net_; }
  const Mlp& net() const { return net_; }
  Eigen::VectorXd& logStd() { return log_std_; }
  const Eigen::VectorXd& logStd() const { return log_std_; }
  Eigen::MatrixXd& schemaLogits() { return schema_; }  ///< num_skills x schema_steps.
  const Eigen::MatrixXd& schemaLogits() const { return schema_; }

  Eigen::Index numParameters() const;
  Eigen::VectorXd flatParameters() const;
  void setFlatParameters(const Eigen::VectorXd& p);

 private:
  Mlp net_;
  Eigen::VectorXd log_std_;
  Eigen::MatrixXd schema_;
  int schema_steps_{0};
  int num_skills_{0};
};

/// One minibatch of a rollout.
struct PpoBatch {
  Eigen::MatrixXd obs;            ///< Normalized observations, one column per sample.
  std::vector<int> skill;         ///< Sampled skill index.
  std::vector<int> t;             ///< Time step in the episode (schema column).
  Eigen::MatrixXd u;              ///< 2 x n unclipped Gaussian samples (normalized box).
  Eigen::VectorXd old_logp;       ///< log pi_old(skill, u | obs).
  Eigen::VectorXd advantages;     ///< As used (already normalized if so configured).
  Eigen::VectorXd returns;        ///< GAE returns (value targets).
};

struct PpoLoss {
  double total{0.0};      ///< policy - entropy_coef * entropy + value_coef * value.
  double policy{0.0};     ///< Mean clipped surrogate, negated.
  double value{0.0};      ///< Mean 0.5 (V - R)^2.
  double entropy{0.0};    ///< Mean entropy of the hybrid distribution.
  double approx_kl{0.0};  ///< Mean (r - 1) - log r (Schulman's k3 estimator).
  double clip_fraction{0.0};
};

/// log pi(skill, u) = log softmax(logits)[skill] + log N(u; mean_skill, exp(log_std_skill)).
double hybridLogProb(const HybridPolicyModel::Heads& h, const Eigen::VectorXd& log_std, int skill,
                     const Eigen::Vector2d& u);

/// The PPO loss on `batch` and, if `grad` is given, its exact gradient with
/// respect to model.flatParameters(). Entropy is that of the joint distribution:
/// H(skill) + sum_k p_k H(Gaussian_k).
PpoLoss ppoLoss(const HybridPolicyModel& model, const PpoConfig& config, const PpoBatch& batch,
                Eigen::VectorXd* grad);

/// Generalized advantage estimation (Schulman et al. 2016) over one rollout.
/// done[i]: step i ended its episode; `last_value` bootstraps after the last step.
void computeGae(const std::vector<double>& rewards, const std::vector<double>& values, const std::vector<bool>& done,
                double last_value, double gamma, double lambda, std::vector<double>& advantages,
                std::vector<double>& returns);

/// PPO on the hybrid action; method "ppo" (categorical skill head) or "schema"
/// (task schema: state-independent skill logits per time step). Streams forked
/// from the agent's Rng: "init", "sample", "shuffle". Updates after every
/// `ppo.rollout_steps` env steps (rollouts cross episode boundaries, as in
/// CleanRL); an episode's end, including the env's step limit, is terminal.
class HybridPpoAgent final : public Agent {
 public:
  HybridPpoAgent(const LearnerConfig& config, const EnvSpec& spec, bool schema, Rng rng);

  const std::string& method() const override { return method_; }
  std::string beginEpisode() override;
  Decision act(const Observation& obs) override;
  void observe(const Observation& obs, const Decision& decision, const EnvStep& step) override;
  void endEpisode(bool truncated) override;
  std::unique_ptr<Policy> greedyPolicy() const override;
  StageCounts positiveSamples() const override { return counts_; }
  std::optional<std::array<double, 2>> parameters(const Observation& obs, SkillIndex skill) const override;
  void describe(std::ostream& out) const override;
  void save(CheckpointWriter& out) const override;
  void load(CheckpointReader& in) override;

  const HybridPolicyModel& model() const { return model_; }
  HybridPolicyModel& model() { return model_; }
  std::uint64_t updates() const { return updates_; }
  const PpoLoss& lastLoss() const { return last_loss_; }
  /// The observation as the networks see it (running normalization, no update).
  Eigen::VectorXd normalize(const Observation& obs) const;
  /// A normalized-box value mapped to the skill's bounds (clipped to [-1, 1] first).
  std::array<double, 2> toEnv(SkillIndex skill, double ux, double uy) const;
  /// The greedy action: argmax skill (first on ties), the mean parameters.
  Action greedyAction(const Observation& obs, int t) const;

 private:
  struct Sample {
    Eigen::VectorXd obs;
    int t{0};
    int skill{0};
    Eigen::Vector2d u;
    double logp{0.0};
    double value{0.0};
    double reward{0.0};  ///< As trained on (normalized if so configured).
    bool done{false};
  };
  void update(double last_value);

  LearnerConfig config_;
  PpoConfig ppo_;
  EnvSpec spec_;
  std::string method_;
  Rng sample_, shuffle_;
  HybridPolicyModel model_;
  Adam adam_;         ///< MLP and log stds.
  Adam schema_adam_;  ///< Schema logits (empty for ppo).
  RunningMeanStd obs_rms_, ret_rms_;
  double running_return_{0.0};
  int t_{0};
  Sample pending_;
  std::vector<Sample> buffer_;
  StageCounts counts_;
  std::uint64_t updates_{0};
  PpoLoss last_loss_;
};

}  // namespace skillseq::learning
