// Aggregation of a compare/sweep results directory: per-run curves on common
// step grids, means and ±1 std bands over seeds, the summary tables (final
// success with bootstrap and Wilson intervals, steps to thresholds, positive
// samples, paired or Welch tests against `improved` with Holm's correction;
// bench/statistics.h) and the figures (bench/plots.h).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bench/report/statistics.h"

namespace skillseq::bench {

// ---- runs and curves --------------------------------------------------------

/// One training run's files (RUN/eval.csv, RUN/episodes.csv, RUN/sources.csv if present, RUN/config.yaml).
struct RunData {
  std::string dir;  ///< The run directory it was read from.
  std::string variant;
  std::string method;
  std::uint64_t seed{0};
  std::uint64_t steps{0};       ///< Budget (config.yaml run.steps).
  std::uint64_t eval_every{0};  ///< config.yaml eval.every.
  int eval_episodes{10};        ///< config.yaml eval.episodes: scenes per evaluation.
  std::uint64_t eval_seed_base{1000000000};  ///< config.yaml eval.seed_base: which scenes.
  bool finished{false};         ///< Its last evaluation is at the budget.
  double wall_seconds{-1.0};    ///< From the done marker; < 0 unknown.
  std::string git_revision;     ///< config.yaml run.git_revision ("" if not recorded).
  bool git_dirty{false};        ///< config.yaml run.git_dirty.
  /// config.yaml run.inputs: role (learner, task, scene, urdf) -> (hash hex, path).
  std::map<std::string, std::pair<std::string, std::string>> inputs;
  int num_stages{0};  ///< The task's goal stages (eval.csv's success_K columns).
  struct Eval {
    std::uint64_t env_steps;
    std::vector<double> success;  ///< Per stage.
    double mean_return;
  };
  struct Episode {
    std::uint64_t env_steps;
    double ret;
    int stage;                             ///< Highest stage the training episode reached.
    std::vector<double> samples;         ///< Per stage.
    std::vector<double> theta_explored;  ///< Of samples, theta from exploration (sources.csv; NaN without it).
    int solver_messages{0};  ///< ODE solver messages in the episode (episodes.csv solver_messages).
    bool diverged{false};    ///< The physics diverged (episodes.csv diverged).
  };
  bool has_physics_columns{false};  ///< episodes.csv has solver_messages and diverged.
  std::vector<Eval> evals;
  std::vector<Episode> episodes;
};

/// Reads a run directory. @throws Error for missing or malformed files.
RunData readRun(const std::string& dir);

/// The nominal step of an evaluation at env step `e`: the eval.every multiple
/// whose crossing triggered it (it runs at the end of that episode), or the
/// budget for the final one.
std::uint64_t nominalEvalStep(std::uint64_t e, std::uint64_t every, std::uint64_t budget);

/// Per-run value on `grid`, holding the last value at or before each x (NaN before the first).
std::vector<double> evalCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int what);  ///< what: 0..stages-1 stage success, stages: mean return
std::vector<double> samplesCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage);  ///< 0 before the first episode
/// Mean return of the last `window` training episodes that ended at or before x.
std::vector<double> returnCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int window);
/// Fraction of the last `window` training episodes ended at or before x that reached stage + 1.
std::vector<double> trainSuccessCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage,
                                      int window);
/// Cumulative positive samples of stage + 1 whose theta came from the network
/// (from_network) or from exploration, as samplesCurve (NaN without sources.csv).
std::vector<double> sourceCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage,
                                bool from_network);

/// First grid x where `mean` >= threshold; 0 = not reached.
std::uint64_t stepsToReach(const std::vector<std::uint64_t>& grid, const std::vector<double>& mean, double threshold);

/// Variant order and figure roles, from RESULTS/experiment.txt (written by compare and sweep).
struct ExperimentIndex {
  std::vector<std::pair<std::string, std::string>> variants;  ///< (name, method), in config order.
  std::vector<std::pair<std::string, std::vector<std::string>>> figures;  ///< role -> variant names.
  std::uint64_t steps{0};
};
ExperimentIndex readExperimentIndex(const std::string& results_dir);
void writeExperimentIndex(const std::string& results_dir, const ExperimentIndex& index);

/// One variant's finished runs, sorted by seed.
struct VariantRuns {
  std::string name, method;
  std::vector<RunData> runs;
};

/// The finished runs of a results directory, by variant: experiment.txt's
/// order, then any other directory under runs/ (sorted).
struct ResultsRuns {
  ExperimentIndex index;
  std::vector<VariantRuns> variants;  ///< Only variants with at least one finished run.
  int used{0};     ///< Finished runs.
  int skipped{0};  ///< Unfinished runs left out.
};
/// Reads every finished run under RESULTS/runs/VARIANT/seedS (wall time from its .done marker).
/// @throws Error if RESULTS/runs is missing or holds no finished run.
ResultsRuns readFinishedRuns(const std::string& results_dir);

/// Both variants ran the same training seeds on the same evaluation scenes, so
/// their final values pair by seed (sign-flip and paired t tests apply).
bool sameDesign(const VariantRuns& a, const VariantRuns& b);

/// Each run's final evaluation, in seed order: what 0..3 stage success, 4 mean return.
std::vector<double> finalValues(const VariantRuns& v, int what);
/// @throws Error naming `dir`, the first run with another number of stages and `why`.
void requireStages(const ResultsRuns& runs, int stages, const std::string& dir, const std::string& why);

struct AggregateOptions {
  bool plots{true};  ///< Run gnuplot (the .gp and data files are written regardless).
  /// Aggregate runs of different git revisions, or (within a variant) different
  /// input files; otherwise that is an Error naming the first difference.
  bool allow_mixed{false};
};

/// Builds RESULTS/figures/* and RESULTS/summary.{md,csv} from every finished run
/// under RESULTS/runs/VARIANT/seedS. Returns the number of runs used.
/// @throws Error if the runs mix git revisions (or dirty and clean builds),
/// scene or URDF files, or, within one variant, learner or task files, unless
/// options.allow_mixed; summary.md lists the revisions and input hashes.
/// `runs`, if given, receives the runs it aggregated (for the closing lines).
int aggregate(const std::string& results_dir, const AggregateOptions& options = {}, ResultsRuns* runs = nullptr);

}  // namespace skillseq::bench
