// Settings of the PPO-trained baselines (`ppo:` in learner.yaml), shared by the
// methods ppo (H-PPO) and schema (task schema): the conventional CleanRL / SB3
// defaults, adjusted only where this task's tiny step budget demands it.
#pragma once

#include <string>
#include <vector>

#include "learning/adam.h"

namespace skillseq::learning {

/// Field names are the keys under `ppo:`.
struct PpoConfig {
  /// Env steps per rollout (one update each); in [1, 1000000]. CleanRL/SB3 use
  /// 2048, but a whole run here is 10 000 skill calls (~0.1 s each): 2048 would
  /// give 4 updates per run, 128 gives 78.
  int rollout_steps{128};
  int minibatch_size{64};      ///< Samples per Adam step (SB3 batch_size 64); in [1, 1000000].
  int epochs{10};              ///< Passes over each rollout, shuffled (CleanRL/SB3 10); in [1, 1000].
  double gamma{0.99};          ///< Discount; in [0, 1].
  double gae_lambda{0.95};     ///< GAE lambda; in [0, 1].
  double clip{0.2};            ///< Surrogate clip range epsilon; in (0, 1].
  double entropy_coef{0.01};   ///< Entropy bonus weight (CleanRL discrete 0.01); >= 0.
  double value_coef{0.5};      ///< Value-loss weight; >= 0.
  double max_grad_norm{0.5};   ///< Global gradient-norm clip; > 0.
  bool normalize_advantages{true};  ///< Per minibatch, (A - mean) / (std + 1e-8).
  bool normalize_observations{true};  ///< Running mean/std of observations (gym NormalizeObservation).
  double clip_observations{10.0};     ///< |normalized obs| cap; > 0.
  bool normalize_rewards{true};       ///< Divide by the running std of the discounted return (gym NormalizeReward).
  double clip_rewards{10.0};          ///< |normalized reward| cap; > 0.
  double log_std_init{0.0};   ///< Initial log std of the (x, y) Gaussians, in the [-1, 1]-normalized box; in [-10, 2].
  std::vector<int> hidden{32, 64, 32};  ///< Trunk widths (the paper's 32-64-32); each in [1, 4096].
  std::string activation{"tanh"};       ///< "tanh" (CleanRL's PPO) or "relu".
  /// `adam:` lr 3e-4 and eps 1e-5 as CleanRL.
  AdamConfig adam{3e-4, 0.9, 0.999, 1e-5};
  /// Adam step size of the schema logits (method schema only; otherwise as `adam`);
  /// in (0, 1]. Adam moves a parameter by about its step size per step, so a free
  /// logit table at 3e-4 moves by < 1 in a 10 000-step run; 1e-2 lets it commit.
  double schema_learning_rate{1e-2};

  void validate() const;  ///< @throws ConfigError naming `ppo.<field>`.
};

}  // namespace skillseq::learning
