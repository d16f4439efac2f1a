#include "learning/q_table.h"

#include <algorithm>

namespace skillseq::learning {

QValues QTable::values(const History& h) const {
  const auto it = table_.find(h);
  return it == table_.end() ? QValues{} : it->second;
}

void QTable::set(const History& h, SkillId a, double q) {
  table_[h][static_cast<std::size_t>(skillIndex(a))] = q;
}

double QTable::update(const History& h, SkillId a, double r, const History& h_next, double lr, double gamma,
                      bool bootstrap) {
  const QValues next = values(h_next);
  const double max_next = bootstrap ? *std::max_element(next.begin(), next.end()) : 0.0;
  const double q = value(h, a);
  const double updated = q + lr * (r + gamma * max_next - q);
  set(h, a, updated);
  return updated;
}

SkillId QTable::greedy(const History& h, Rng& rng) const {
  const QValues q = values(h);
  const double best = *std::max_element(q.begin(), q.end());
  int ties[kNumSkills];
  int n = 0;
  for (int i = 0; i < kNumSkills; ++i)
    if (q[static_cast<std::size_t>(i)] == best) ties[n++] = i;
  if (n == 1) return skillAt(ties[0]);
  return skillAt(ties[rng.below(static_cast<std::uint64_t>(n))]);
}

SkillId QTable::epsilonGreedy(const History& h, double epsilon, Rng& rng, bool* explored) const {
  const bool explore = rng.uniform01() < epsilon;
  if (explored) *explored = explore;
  if (explore) return skillAt(static_cast<int>(rng.below(kNumSkills)));
  return greedy(h, rng);
}

}  // namespace skillseq::learning
