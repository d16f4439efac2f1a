#include "learning/q_table.h"

#include <algorithm>

namespace skillseq::learning {

QValues QTable::values(const History& h) const {
  const auto it = table_.find(h);
  return it == table_.end() ? QValues(static_cast<std::size_t>(num_skills_), 0.0) : it->second;
}

void QTable::set(const History& h, SkillIndex a, double q) {
  auto [it, added] = table_.try_emplace(h);
  if (added) it->second.assign(static_cast<std::size_t>(num_skills_), 0.0);
  it->second[static_cast<std::size_t>(a)] = q;
}

double QTable::update(const History& h, SkillIndex a, double r, const History& h_next, double lr, double gamma,
                      bool bootstrap) {
  const QValues next = values(h_next);
  const double max_next = bootstrap ? *std::max_element(next.begin(), next.end()) : 0.0;
  const double q = value(h, a);
  const double updated = q + lr * (r + gamma * max_next - q);
  set(h, a, updated);
  return updated;
}

SkillIndex QTable::greedy(const History& h, Rng& rng) const {
  const QValues q = values(h);
  const double best = *std::max_element(q.begin(), q.end());
  std::vector<int> ties;
  for (int i = 0; i < num_skills_; ++i)
    if (q[static_cast<std::size_t>(i)] == best) ties.push_back(i);
  if (ties.size() == 1) return ties[0];
  return ties[rng.below(static_cast<std::uint64_t>(ties.size()))];
}

SkillIndex QTable::epsilonGreedy(const History& h, double epsilon, Rng& rng, bool* explored) const {
  const bool explore = rng.uniform01() < epsilon;
  if (explored) *explored = explore;
  if (explore) return static_cast<SkillIndex>(rng.below(static_cast<std::uint64_t>(num_skills_)));
  return greedy(h, rng);
}

}  // namespace skillseq::learning
