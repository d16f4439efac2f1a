// Tabular Q-learning over skill histories, the paper's high-level policy
// (Li et al., "Learning a Skill-sequence-dependent Policy...", eq. 1).
#pragma once

#include <array>
#include <map>

#include "learning/history.h"
#include "world/rng.h"

namespace skillseq::learning {

using QValues = std::array<double, kNumSkills>;

class QTable {
 public:
  /// Q(h, ·); zeros for a history never updated.
  QValues values(const History& h) const;
  double value(const History& h, SkillId a) const { return values(h)[static_cast<std::size_t>(skillIndex(a))]; }
  void set(const History& h, SkillId a, double q);

  /// Equation (1): Q(h,a) += lr * (r + gamma * max_b Q(h_next, b) - Q(h,a)).
  /// With `bootstrap` false the max term is dropped (a terminal h_next).
  /// Returns the new Q(h, a).
  double update(const History& h, SkillId a, double r, const History& h_next, double lr, double gamma,
                bool bootstrap = true);

  /// argmax_a Q(h, a); ties are broken uniformly with `rng` (one draw only on a tie).
  SkillId greedy(const History& h, Rng& rng) const;
  /// With probability epsilon a uniformly random skill, else greedy(h).
  /// Always draws one uniform01 for the coin; `explored` says which branch ran.
  SkillId epsilonGreedy(const History& h, double epsilon, Rng& rng, bool* explored = nullptr) const;

  const std::map<History, QValues>& entries() const { return table_; }
  std::size_t size() const { return table_.size(); }
  void clear() { table_.clear(); }

 private:
  std::map<History, QValues> table_;  // ordered: stable checkpoints and dumps
};

}  // namespace skillseq::learning
