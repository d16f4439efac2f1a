#include "learning/evaluation.h"

namespace skillseq::learning {

std::vector<std::uint64_t> evalSeeds(std::uint64_t seed_base, int count) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < count; ++i) out.push_back(seed_base + static_cast<std::uint64_t>(i));
  return out;
}

EvalResult evaluate(Policy& policy, Environment& env, const std::vector<std::uint64_t>& seeds) {
  EvalResult r;
  r.episodes = static_cast<int>(seeds.size());
  const int stages = env.spec().num_stages;
  std::vector<int> reached(static_cast<std::size_t>(stages), 0);
  r.stage_success.assign(static_cast<std::size_t>(stages), 0.0);
  double total_return = 0.0, total_steps = 0.0;
  for (std::uint64_t seed : seeds) {
    Rng rng = Rng(seed).fork("eval-policy");
    EpisodeOutcome e;
    e.seed = seed;
    Observation obs = env.reset(seed);
    policy.beginEpisode();
    for (;;) {
      const Action a = policy.act(obs, rng);
      const EnvStep s = env.step(a.skill, a.x, a.y);
      policy.observe(a, s);
      e.actions.push_back(a);
      e.ret += s.reward;
      e.stage = s.stage;
      ++e.steps;
      obs = s.observation;
      if (s.done) break;
    }
    for (int k = 0; k < e.stage; ++k) ++reached[static_cast<std::size_t>(k)];
    total_return += e.ret;
    total_steps += e.steps;
    r.outcomes.push_back(std::move(e));
  }
  if (r.episodes > 0) {
    for (int k = 0; k < stages; ++k)
      r.stage_success[static_cast<std::size_t>(k)] = static_cast<double>(reached[static_cast<std::size_t>(k)]) / r.episodes;
    r.mean_return = total_return / r.episodes;
    r.mean_steps = total_steps / r.episodes;
  }
  return r;
}

}  // namespace skillseq::learning
