#include "learning/random_agent.h"

namespace skillseq::learning {
namespace {

std::string sampleKey(int stage_index) {
  std::string key = "samples_";
  key += std::to_string(stage_index + 1);
  return key;
}

// Each action mixes one draw of the evaluation's per-scene stream with the
// run's key: with the scene stream alone every run seed would score the same.
class RandomPolicy final : public Policy {
 public:
  RandomPolicy(const EnvSpec& spec, std::uint64_t run_key) : spec_(spec), run_key_(run_key) {}
  void beginEpisode() override {}
  Action act(const Observation&, Rng& rng) override {
    Rng r = Rng(rng.nextU64()).fork(run_key_);
    return RandomAgent::randomAction(spec_, r);
  }
  void observe(const Action&, const EnvStep&) override {}

 private:
  const EnvSpec& spec_;
  std::uint64_t run_key_;
};

}  // namespace

RandomAgent::RandomAgent(const LearnerConfig&, const EnvSpec& spec, Rng rng)
    : spec_(spec),
      explore_(rng.fork("explore")),
      eval_key_(rng.fork("eval").nextU64()),
      counts_(static_cast<std::size_t>(spec.num_stages), 0) {}

Action RandomAgent::randomAction(const EnvSpec& spec, Rng& rng) {
  const SkillIndex s = static_cast<SkillIndex>(rng.below(static_cast<std::uint64_t>(spec.num_skills)));
  const ParamBounds& b = spec.boundsOf(s);
  const double x = rng.uniform(b.x[0], b.x[1]);
  const double y = rng.uniform(b.y[0], b.y[1]);
  return {s, x, y};
}

Decision RandomAgent::act(const Observation&) { return {randomAction(spec_, explore_), true, true}; }

void RandomAgent::observe(const Observation&, const Decision&, const EnvStep& step) {
  if (step.reward > 0.0 && step.new_stage > 0) ++counts_[static_cast<std::size_t>(step.new_stage - 1)];
}

std::unique_ptr<Policy> RandomAgent::greedyPolicy() const { return std::make_unique<RandomPolicy>(spec_, eval_key_); }

void RandomAgent::describe(std::ostream& out) const {
  out << "agent: random (uniform skills and parameters; nothing learned)\n";
  out << "positive samples per stage:";
  for (std::uint64_t c : counts_) out << ' ' << c;
  out << "\n";
}

void RandomAgent::save(CheckpointWriter& w) const {
  w.token("agent", method_);
  w.u64("rng_explore", explore_.state());
  for (std::size_t s = 0; s < counts_.size(); ++s) w.u64(sampleKey(static_cast<int>(s)), counts_[s]);
}

void RandomAgent::load(CheckpointReader& r) {
  const std::string m = r.token("agent");
  if (m != method_) r.fail("checkpoint is of method '" + m + "', not '" + method_ + "'");
  explore_.setState(r.u64("rng_explore"));
  for (std::size_t s = 0; s < counts_.size(); ++s) counts_[s] = r.u64(sampleKey(static_cast<int>(s)));
}

}  // namespace skillseq::learning
