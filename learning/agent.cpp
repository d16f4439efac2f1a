#include "learning/agent.h"

#include "learning/ppo.h"
#include "learning/random_agent.h"
#include "learning/skill_seq_agent.h"
#include "learning/task_schema.h"
#include "world/error.h"

namespace skillseq::learning {

void AgentRegistry::add(const std::string& method, AgentFactory factory) {
  if (!factories_.emplace(method, std::move(factory)).second) throw Error("method '" + method + "' registered twice");
}

void AgentRegistry::require(const std::string& method) const {
  if (has(method)) return;
  std::string known;
  for (const auto& entry : factories_) {
    if (!known.empty()) known += ", ";
    known += entry.first;
  }
  throw ConfigError("unknown method '" + method + "'; known: " + known);
}

std::unique_ptr<Agent> AgentRegistry::make(const LearnerConfig& config, const EnvSpec& spec, Rng rng) const {
  require(config.method);
  return factories_.at(config.method)(config, spec, rng);
}

std::vector<std::string> AgentRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& entry : factories_) out.push_back(entry.first);
  return out;
}

void addDefaultAgents(AgentRegistry& registry) {
  for (ExplorationScheme s : {ExplorationScheme::kTraditional, ExplorationScheme::kImproved,
                              ExplorationScheme::kImprovedLiteral}) {
    registry.add(std::string(toString(s)), [s](const LearnerConfig& c, const EnvSpec& spec, Rng rng) {
      return std::unique_ptr<Agent>(std::make_unique<SkillSeqAgent>(c, spec, s, rng));
    });
  }
  registry.add("random", [](const LearnerConfig& c, const EnvSpec& spec, Rng rng) {
    return std::unique_ptr<Agent>(std::make_unique<RandomAgent>(c, spec, rng));
  });
  // Baselines of §IV-C (ppo.h, task_schema.h).
  registry.add("ppo", [](const LearnerConfig& c, const EnvSpec& spec, Rng rng) {
    return std::unique_ptr<Agent>(std::make_unique<HybridPpoAgent>(c, spec, /*schema=*/false, rng));
  });
  registry.add("schema", [](const LearnerConfig& c, const EnvSpec& spec, Rng rng) {
    return makeTaskSchemaAgent(c, spec, rng);
  });
}

}  // namespace skillseq::learning
