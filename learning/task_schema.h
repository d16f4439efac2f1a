// The task-schema baseline of the paper's §IV-C (Chitnis, Tulsiani, Gupta and
// Gupta, "Efficient Bimanual Manipulation Using Learned Task Schemas", ICRA
// 2020): a state-independent sequence of skills -- one categorical distribution
// (free logits) per time step of the episode -- plus a state-dependent policy
// for the skills' continuous parameters (here the 32-64-32 MLP of the paper,
// with per-skill Gaussian (x, y) heads and a value head), trained jointly by
// PPO (their §IV: policy gradient with PPO over the schema logits and the
// parameter policy). It is HybridPpoAgent with its skill head replaced by the
// schema table; see ppo.h for the shared machinery.
#pragma once

#include <memory>
#include <vector>

#include "learning/ppo.h"

namespace skillseq::learning {

/// Method "schema": a HybridPpoAgent whose skill logits are a num_skills x
/// max_steps table indexed by the time step (steps beyond max_steps reuse the last column).
std::unique_ptr<Agent> makeTaskSchemaAgent(const LearnerConfig& config, const EnvSpec& spec, Rng rng);

/// The greedy schema: the most probable skill per time step (first on ties).
std::vector<SkillIndex> greedySchema(const HybridPolicyModel& model);

}  // namespace skillseq::learning
