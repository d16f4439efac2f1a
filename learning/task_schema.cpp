#include "learning/task_schema.h"

namespace skillseq::learning {

std::unique_ptr<Agent> makeTaskSchemaAgent(const LearnerConfig& config, const EnvSpec& spec, Rng rng) {
  return std::make_unique<HybridPpoAgent>(config, spec, /*schema=*/true, rng);
}

std::vector<SkillIndex> greedySchema(const HybridPolicyModel& model) {
  std::vector<SkillIndex> out;
  for (int t = 0; t < model.schemaSteps(); ++t) {
    const Eigen::VectorXd z = model.schemaLogits().col(t);
    int best = 0;
    for (int k = 1; k < model.numSkills(); ++k)
      if (z[k] > z[best]) best = k;
    out.push_back(best);
  }
  return out;
}

}  // namespace skillseq::learning
