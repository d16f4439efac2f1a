// Experiment configs (data/experiments/*.yaml with `methods:` and `seeds:`):
// what `skillseq compare` and `skillseq sweep` run. Loading checks every key
// and value and stops with file:line:col before any run starts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bench/report/aggregate.h"
#include "learning/agent.h"

namespace skillseq::bench {

struct Variant {
  std::string name;     ///< Directory name under runs/ and the label in figures.
  std::string method;   ///< Agent registry name.
  YAML::Node learner;   ///< Overrides of the base learner config (deep-merged).
  std::string planner;  ///< Overrides the task file's planner.planner ("" = keep).
  /// This variant's run seeds, when it runs fewer or others than the study's
  /// (e.g. cheap-to-tell baselines at 3 seeds beside 10 of the method); empty = the study's.
  std::vector<std::uint64_t> seeds;
};

/// A family experiment's budget rule: each task's run length from the
/// expert's skill sequence, and evaluations spread evenly over it.
struct FamilyBudget {
  std::uint64_t steps_per_plan_skill{0};  ///< steps = this x the expert's plan length
  int evaluations{0};                     ///< eval.every = steps / evaluations
};

/// Which variants a family summary compares, for the paper's claims 1 and 2
/// per task (exploratory): the method against each baseline, and its
/// exploration against the traditional one.
struct FamilyRoles {
  std::string method;
  std::string traditional;
  std::vector<std::string> baselines;
};

struct Experiment {
  std::string path;
  std::string learner;  ///< Base learner config (absolute).
  std::uint64_t steps{10000};
  std::vector<std::uint64_t> seeds;
  YAML::Node eval;      ///< Overrides of the learner's eval: section.
  int jobs{1};
  std::vector<Variant> variants;
  /// A family experiment (`tasks:`): every variant on each task, each task in
  /// OUT/TASK/ (a results directory of its own); empty: the learner's task.
  std::vector<std::string> tasks;
  FamilyBudget budget;  ///< With `tasks:`, `budget:` instead of `steps:`.
  FamilyRoles roles;    ///< `claims:` of a family experiment (may be empty).

  /// The variant's seeds: its own list if it has one, else the study's.
  const std::vector<std::uint64_t>& seedsOf(const Variant& v) const { return v.seeds.empty() ? seeds : v.seeds; }
  /// Every seed some variant runs, in the study's order, then each variant's extras in order.
  std::vector<std::uint64_t> allSeeds() const;
  ExperimentIndex index;
};

/// Reads and checks an experiment config, and that its base learner config loads.
/// @throws ConfigError "file:line:col: key: ..." for the first problem.
Experiment loadExperiment(const std::string& path, const learning::AgentRegistry& agents);

/// Deep-merges the mapping `src` into `dst` (maps merge key by key; anything else replaces).
void mergeYaml(YAML::Node dst, const YAML::Node& src);

/// The learner config a variant runs with: the base learner file, the
/// experiment's eval: and the variant's learner: overrides merged in, its
/// method set (v null: the base with eval: only). A variant's
/// environment.task is resolved against the experiment file's directory, or
/// as a shipped task's name; `task` (if not null) gets that path, or "" when
/// the variant names no task of its own.
YAML::Node mergedVariantLearner(const Experiment& x, const Variant* v, std::string* task = nullptr);

/// True if the file at `path` is an experiment config (a mapping with `methods:`
/// or `seeds:`) rather than a learner config; false if it does not parse.
bool isExperimentConfig(const std::string& path);

}  // namespace skillseq::bench
