// Greedy evaluation of a policy on fixed scenes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "learning/agent.h"
#include "learning/environment.h"

namespace skillseq::learning {

struct EpisodeOutcome {
  std::uint64_t seed{0};
  double ret{0.0};   ///< Return (sum of rewards).
  int stage{0};      ///< Highest stage reached.
  int steps{0};      ///< Skill executions.
  std::vector<Action> actions;
};

struct EvalResult {
  int episodes{0};
  std::vector<double> stage_success;  ///< Per stage: fraction of scenes reaching stage k or beyond.
  double mean_return{0.0};
  double mean_steps{0.0};
  std::vector<EpisodeOutcome> outcomes;
};

/// seed_base, seed_base + 1, ..., seed_base + count - 1.
std::vector<std::uint64_t> evalSeeds(std::uint64_t seed_base, int count);

/// One episode of `policy` per seed. Ties and stochastic policies draw from
/// Rng(seed).fork("eval-policy"), so a scene's episode depends only on the
/// policy's state and the seed.
EvalResult evaluate(Policy& policy, Environment& env, const std::vector<std::uint64_t>& seeds);

}  // namespace skillseq::learning
