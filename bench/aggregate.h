// Aggregation of a compare/sweep results directory: per-run curves on common
// step grids, means and ±1 std bands over seeds, the summary tables (final
// success with t-intervals, steps to thresholds, positive samples, Welch's
// t-test against `improved`) and the figures (bench/plots.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skillseq::bench {

// ---- statistics (exposed for unit testing) ---------------------------------

/// Regularized incomplete beta I_x(a, b), a, b > 0, x in [0, 1] (continued fraction, Lentz).
double incompleteBeta(double a, double b, double x);
/// CDF of Student's t distribution with `df` > 0 degrees of freedom.
double studentTCdf(double t, double df);
/// Quantile of Student's t (p in (0, 1)), by bisection on studentTCdf.
double studentTQuantile(double p, double df);

struct Moments {
  int n{0};
  double mean{0.0};
  double std{0.0};  ///< Sample standard deviation (n - 1); 0 for n < 2.
};
/// Ignores NaN entries.
Moments moments(const std::vector<double>& v);

/// mean ± t_{0.975, n-1} · s / sqrt(n); lo = hi = mean for n < 2.
struct Interval {
  double lo{0.0};
  double hi{0.0};
};
Interval tInterval95(const std::vector<double>& v);

struct WelchResult {
  double t{0.0};
  double df{0.0};
  double p{1.0};  ///< Two-sided.
};
/// Welch's unequal-variance t-test of mean(a) vs mean(b); each needs n >= 2.
/// Both variances zero: p = 1 if the means are equal, else 0 (t = ±inf).
WelchResult welchTTest(const std::vector<double>& a, const std::vector<double>& b);

// ---- runs and curves --------------------------------------------------------

/// One training run's files (RUN/eval.csv, RUN/episodes.csv, RUN/sources.csv if present, RUN/config.yaml).
struct RunData {
  std::string variant;
  std::string method;
  std::uint64_t seed{0};
  std::uint64_t steps{0};       ///< Budget (config.yaml run.steps).
  std::uint64_t eval_every{0};  ///< config.yaml eval.every.
  bool finished{false};         ///< Its last evaluation is at the budget.
  double wall_seconds{-1.0};    ///< From the done marker; < 0 unknown.
  struct Eval {
    std::uint64_t env_steps;
    std::array<double, 4> success;
    double mean_return;
  };
  struct Episode {
    std::uint64_t env_steps;
    double ret;
    int stage;                             ///< Highest stage the training episode reached.
    std::array<double, 4> samples;
    std::array<double, 4> theta_explored;  ///< Of samples, theta from exploration (sources.csv; NaN without it).
  };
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
std::vector<double> evalCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int what);  ///< what: 0..3 stage success, 4 mean return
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

struct AggregateOptions {
  bool plots{true};  ///< Run gnuplot (the .gp and data files are written regardless).
};

/// Builds RESULTS/figures/* and RESULTS/summary.{md,csv} from every finished run
/// under RESULTS/runs/VARIANT/seedS. Returns the number of runs used.
int aggregate(const std::string& results_dir, const AggregateOptions& options = {});

}  // namespace skillseq::bench
