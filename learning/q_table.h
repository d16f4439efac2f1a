// Tabular Q-learning over skill histories, the paper's high-level policy
// (Li et al., "Learning a Skill-sequence-dependent Policy...", eq. 1).
#pragma once

#include <map>
#include <vector>

#include "learning/history.h"
#include "world/rng.h"

namespace skillseq::learning {

/// Q(h, a) for every skill instance a of the task.
using QValues = std::vector<double>;

class QTable {
 public:
  /// A table over `num_skills` actions (the environment's skill instances).
  explicit QTable(int num_skills = 0) : num_skills_(num_skills) {}
  int numSkills() const { return num_skills_; }

  /// Q(h, ·); zeros for a history never updated.
  QValues values(const History& h) const;
  double value(const History& h, SkillIndex a) const { return values(h)[static_cast<std::size_t>(a)]; }
  void set(const History& h, SkillIndex a, double q);

  /// Equation (1): Q(h,a) += lr * (r + gamma * max_b Q(h_next, b) - Q(h,a)).
  /// With `bootstrap` false the max term is dropped (a terminal h_next).
  /// Returns the new Q(h, a).
  double update(const History& h, SkillIndex a, double r, const History& h_next, double lr, double gamma,
                bool bootstrap = true);

  /// argmax_a Q(h, a); ties are broken uniformly with `rng` (one draw only on a tie).
  SkillIndex greedy(const History& h, Rng& rng) const;
  /// With probability epsilon a uniformly random skill, else greedy(h).
  /// Always draws one uniform01 for the coin; `explored` says which branch ran.
  SkillIndex epsilonGreedy(const History& h, double epsilon, Rng& rng, bool* explored = nullptr) const;

  const std::map<History, QValues>& entries() const { return table_; }
  std::size_t size() const { return table_.size(); }
  void clear() { table_.clear(); }

 private:
  int num_skills_;
  std::map<History, QValues> table_;  // ordered: stable checkpoints and dumps
};

}  // namespace skillseq::learning
