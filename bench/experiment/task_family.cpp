// A family experiment as one experiment per task, and its runs interleaved across tasks.
#include "bench/experiment/task_family.h"

#include <filesystem>

#include "skills/oracle.h"
#include "skills/task_config.h"
#include "skills/task_env.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

std::vector<TaskStudy> expandFamily(const Experiment& x, const std::string& out) {
  std::vector<TaskStudy> studies;
  for (const std::string& name : x.tasks) {
    TaskStudy s;
    const std::string path = skills::resolveTaskPath(name);
    // The expert's skill sequence from the first scene's start: the symbolic
    // plan, the same from every scene of a task (tasks_expert_check).
    const skills::TaskConfig config = skills::TaskConfig::load(path);
    skills::TaskEnv env(config);
    env.reset(1);
    s.task.name = name;
    s.task.plan_length = static_cast<int>(skills::oraclePlan(env).size());
    for (const skills::GoalStage& g : config.task.stages) s.task.stages.push_back(g.name);
    s.task.steps = x.budget.steps_per_plan_skill > 0 ? x.budget.steps_per_plan_skill * s.task.plan_length : x.steps;
    s.x = x;
    s.x.tasks.clear();
    s.x.steps = s.task.steps;
    s.x.index.steps = s.task.steps;
    s.x.eval = x.eval.IsMap() ? YAML::Clone(x.eval) : YAML::Node(YAML::NodeType::Map);
    if (x.budget.evaluations > 0) s.x.eval["every"] = s.task.steps / static_cast<std::uint64_t>(x.budget.evaluations);
    for (Variant& v : s.x.variants) {
      v.learner = v.learner.IsMap() ? YAML::Clone(v.learner) : YAML::Node(YAML::NodeType::Map);
      v.learner["environment"]["task"] = path;  // absolute: as variantTask resolves it
    }
    s.out = (fs::path(out) / name).string();
    studies.push_back(std::move(s));
  }
  return studies;
}

FamilyIndex familyIndex(const Experiment& x, const std::vector<TaskStudy>& studies) {
  FamilyIndex index;
  for (const TaskStudy& s : studies) index.tasks.push_back(s.task);
  index.method = x.roles.method;
  index.traditional = x.roles.traditional;
  index.baselines = x.roles.baselines;
  index.steps_per_plan_skill = x.budget.steps_per_plan_skill;
  for (const Variant& v : x.variants) index.variants.push_back(v.name);
  return index;
}

std::vector<RunSpec> prepareExperimentRuns(const Experiment& x, const std::string& out,
                                           const learning::AgentRegistry& agents, bool rerun_stale,
                                           std::vector<std::string>* results) {
  results->clear();
  if (x.tasks.empty()) {
    results->push_back(out);
    return prepareRuns(x, out, agents, rerun_stale);
  }
  const std::vector<TaskStudy> studies = expandFamily(x, out);
  writeFamilyIndex(out, familyIndex(x, studies));
  std::vector<std::vector<RunSpec>> per_task;
  for (const TaskStudy& s : studies) {
    per_task.push_back(prepareRuns(s.x, s.out, agents, rerun_stale));
    results->push_back(s.out);
  }
  std::vector<RunSpec> runs;
  for (std::uint64_t seed : x.allSeeds())
    for (const auto& task_runs : per_task)
      for (const RunSpec& r : task_runs)
        if (r.seed == seed) runs.push_back(r);
  return runs;
}

}  // namespace skillseq::bench
