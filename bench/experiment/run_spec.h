// The runs of an experiment on disk: each variant's resolved config, one
// directory per (variant, seed), and which of them can be resumed or counted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/experiment/experiment_config.h"
#include "bench/report/report_text.h"
#include "learning/agent.h"

namespace skillseq::bench {

/// One `skillseq train` run of an experiment.
struct RunSpec {
  std::string variant, method;
  std::string config;  ///< OUT/configs/VARIANT.yaml (absolute).
  std::uint64_t seed{0};
  std::uint64_t steps{0};  ///< Its budget (the experiment's steps).
  std::string dir;     ///< OUT/runs/VARIANT/seedS
  std::string marker;  ///< DIR.done, written last: a run is done only once it exists.
  std::string log;     ///< OUT/logs/VARIANT_seedS.log
};

/// Writes OUT/configs/ (each variant's learner config, checked by loading it),
/// OUT/experiment.txt and, for planner variants, OUT/plan_bench.csv; returns the
/// runs seed-major, so a study stopped early has every variant at the same seeds.
/// @throws skillseq::ConfigError naming the variant whose overrides are wrong.
std::vector<RunSpec> prepareRuns(const Experiment& x, const std::string& out, const learning::AgentRegistry& agents,
                                 bool rerun_stale);

/// Runs (done or started) whose recorded revision or input hashes differ from
/// what they would run now: removed with `rerun_stale`, else an Error listing them.
void checkStaleRuns(const std::vector<RunSpec>& runs, bool rerun_stale, const learning::AgentRegistry& agents);

/// The argv of the run's `skillseq train`: `--resume` with every start flag, so
/// the process that gets the run's lock starts it or resumes it, whichever its
/// directory needs then (deciding before the lock would race another process).
/// `wait`: wait for a run another process holds instead of skipping it.
std::vector<std::string> trainArgs(const std::string& exe, const RunSpec& r, std::uint64_t steps, bool wait);
bool startedRun(const RunSpec& r);  ///< Its config.yaml exists.
/// env_steps of the last line of DIR/episodes.csv (0 if none).
std::uint64_t runSteps(const std::string& dir);

/// This program's path (/proc/self/exe): the runs are its own child processes.
std::string selfExe();
/// selfExe() as a user would type it here: relative when under the working directory.
std::string displayExe();

}  // namespace skillseq::bench
