// The summary of a family experiment: one results directory per task
// (DIR/TASK/, aggregated as any study), and over them DIR/family.md,
// DIR/family.csv and DIR/figures/family_success.*: final-stage success per
// task and method with intervals over seeds, steps to 50 % and 80 %, positive
// samples per stage, where each method stops, and the paper's claims 1 and 2
// per task (exploratory: effect and interval, no verdict).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/report/aggregate.h"

namespace skillseq::bench {

struct FamilyTask {
  std::string name;
  int plan_length{0};         ///< The expert's skill sequence.
  std::uint64_t steps{0};     ///< Env steps per run.
  std::vector<std::string> stages;  ///< Goal stage names, in order.
};

/// DIR/family.txt, written by compare: the tasks, the variants and the roles.
struct FamilyIndex {
  std::vector<FamilyTask> tasks;
  std::vector<std::string> variants;  ///< Config order.
  std::string method, traditional;    ///< claims: roles ("" if not given).
  std::vector<std::string> baselines;
  std::uint64_t steps_per_plan_skill{0};  ///< The budget rule (0: one steps: for all).
};

void writeFamilyIndex(const std::string& dir, const FamilyIndex& index);
/// @throws Error if DIR/family.txt is missing or malformed.
FamilyIndex readFamilyIndex(const std::string& dir);
/// DIR holds a family experiment (DIR/family.txt exists).
bool isFamilyDir(const std::string& dir);

/// Writes DIR/family.{md,csv} and the family figure from the finished runs of
/// every task directory (a task without finished runs is listed as such).
/// Returns the number of runs read.
int summarizeFamily(const std::string& dir, bool plots);

/// aggregate() of every task directory holding a finished run, then
/// summarizeFamily. Returns the number of runs.
int aggregateFamily(const std::string& dir, const AggregateOptions& options);

}  // namespace skillseq::bench
