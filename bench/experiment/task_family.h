// A family experiment (`tasks:` in an experiment config) as one experiment per
// task: every variant on that task, its run length from the budget rule, in a
// results directory of its own (OUT/TASK/), so each task aggregates as any
// single-task study does and the family summary reads them all.
#pragma once

#include <string>
#include <vector>

#include "bench/experiment/experiment_config.h"
#include "bench/experiment/run_spec.h"
#include "bench/report/family_summary.h"

namespace skillseq::bench {

struct TaskStudy {
  FamilyTask task;  ///< Name, expert plan length, steps per run.
  Experiment x;     ///< The variants on this task (no tasks: of its own).
  std::string out;  ///< OUT/TASK
};

/// One study per task of `x.tasks`, in that order. A task's budget is
/// budget.steps_per_plan_skill x the expert's plan length from scene 1's start
/// (or `steps`), its evaluations every budget / budget.evaluations steps.
std::vector<TaskStudy> expandFamily(const Experiment& x, const std::string& out);

/// The family index (OUT/family.txt) of these studies.
FamilyIndex familyIndex(const Experiment& x, const std::vector<TaskStudy>& studies);

/// The runs of any experiment: prepareRuns for one task; for a family, each
/// task's and OUT/family.txt, interleaved seed-major across the tasks so a
/// study stopped early has every task and variant at its first seeds.
/// `results` receives the results directories (OUT, or each OUT/TASK).
std::vector<RunSpec> prepareExperimentRuns(const Experiment& x, const std::string& out,
                                           const learning::AgentRegistry& agents, bool rerun_stale,
                                           std::vector<std::string>* results);

}  // namespace skillseq::bench
