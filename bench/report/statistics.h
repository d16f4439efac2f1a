// Statistics for reporting results over a handful of seeds
// (/work/shared/facts/rl-statistics.md): the t distribution, moments and
// t-intervals, percentile bootstrap CIs over seeds (seeded with skillseq::Rng),
// Wilson intervals for pooled rates, Welch's t-test, paired tests for variants
// that share seeds and scenes (paired t, sign-flip permutation), and the
// Holm–Bonferroni step-down correction. Pure functions; no global RNG.
#pragma once

#include <cstdint>
#include <vector>

#include "world/rng.h"

namespace skillseq::bench {

/// Regularized incomplete beta I_x(a, b), a, b > 0, x in [0, 1] (continued fraction, Lentz).
double incompleteBeta(double a, double b, double x);
/// CDF of Student's t distribution with `df` > 0 degrees of freedom.
double studentTCdf(double t, double df);
/// Quantile of Student's t (p in (0, 1)), by bisection on studentTCdf.
double studentTQuantile(double p, double df);
/// Two-sided 95 % normal quantile z_{0.975}.
constexpr double kZ975 = 1.959963984540054;

struct Moments {
  int n{0};
  double mean{0.0};
  double std{0.0};  ///< Sample standard deviation (n - 1); 0 for n < 2.
};
/// Ignores NaN entries.
Moments moments(const std::vector<double>& v);

struct Interval {
  double lo{0.0};
  double hi{0.0};
};
/// mean ± t_{0.975, n-1} · s / sqrt(n); lo = hi = mean for n < 2. Not clipped.
Interval tInterval95(const std::vector<double>& v);
/// tInterval95 clipped to [lo, hi] (for rates: [0, 1]; clipping cannot drop a true value inside).
Interval clipped(Interval i, double lo, double hi);

/// Linear-interpolated quantile of ascending `sorted` at q in [0, 1]: h = (n-1) q
/// (numpy's default "linear", R type 7). @throws Error if empty.
double quantileSorted(const std::vector<double>& sorted, double q);

struct BootstrapOptions {
  int resamples{10000};                          ///< B; >= 1.
  double level{0.95};                            ///< Central coverage; in (0, 1).
  std::uint64_t seed{0x5EED'B007'57A7'0001ULL};  ///< Rng seed (logged in summaries).
};
/// Percentile bootstrap CI of the mean over the non-NaN entries of `x` (the
/// unit, e.g. one value per training seed): B resamples of n with replacement,
/// indices from Rng(seed).below(n). Stays inside [min x, max x], so a rate's
/// interval stays in [0, 1]. Empty input gives NaN; n = 1 gives [x, x].
Interval bootstrapMeanCi(const std::vector<double>& x, const BootstrapOptions& options = {});

/// Percentile bootstrap CI of mean(a) - mean(b) for independent groups (e.g. two
/// variants with different seeds): per resample, n_a seeds of `a` and n_b of `b`
/// drawn with replacement, each group on its own, from Rng(seed). NaN entries are
/// dropped; an empty group gives NaN; single values give [a - b, a - b].
Interval bootstrapMeanDifferenceCi(const std::vector<double>& a, const std::vector<double>& b,
                                   const BootstrapOptions& options = {});

/// Wilson score interval for k successes of n trials (Newcombe 1998, method 3);
/// always inside [0, 1]; lo = 0 at k = 0, hi = 1 at k = n. n = 0 gives [0, 1].
Interval wilsonInterval(std::uint64_t k, std::uint64_t n, double z = kZ975);
/// The same formula for a count with halves (ties counted half), 0 <= k <= n.
Interval wilsonIntervalHalves(double k, std::uint64_t n, double z = kZ975);

struct TestResult {
  double statistic{0.0};  ///< t (or the mean difference for permutation tests).
  double df{0.0};         ///< Degrees of freedom (t tests); 0 for permutation tests.
  double p{1.0};          ///< Two-sided.
  int n{0};               ///< Pairs (paired tests) or n_a + n_b.
  bool exact{false};      ///< Permutation tests: all 2^n sign patterns enumerated.
};

struct WelchResult {
  double t{0.0};
  double df{0.0};
  double p{1.0};  ///< Two-sided.
};
/// Welch's unequal-variance t-test of mean(a) vs mean(b); each needs n >= 2.
/// Both variances zero: p = 1 if the means are equal, else 0 (t = ±inf).
WelchResult welchTTest(const std::vector<double>& a, const std::vector<double>& b);

/// Paired t-test on d_i = a_i - b_i (same length >= 2, NaN pairs dropped).
/// All differences equal: p = 1 if they are 0, else 0.
TestResult pairedTTest(const std::vector<double>& a, const std::vector<double>& b);

/// Two-sided sign-flip permutation test of mean(a_i - b_i) = 0 for paired data:
/// p = #{sign patterns s: |mean(s·d)| >= |mean(d)|} / #patterns, counting the
/// observed one. Exact (all 2^n patterns) for n <= `exact_up_to`; otherwise
/// `resamples` random patterns from Rng(seed) with p = (1 + hits) / (1 + B).
TestResult signFlipTest(const std::vector<double>& a, const std::vector<double>& b, int exact_up_to = 20,
                        int resamples = 100000, std::uint64_t seed = 0x5EED'F11B'0000'0001ULL);

/// One-sided exact sign-flip test of mean(d) > 0 for paired differences d:
/// p = #{sign patterns s: sum(s·d) >= sum(d)} / 2^n, counting the observed one
/// (scipy.stats.permutation_test on the paired mean, alternative "greater").
/// For mean(d) < 0 pass -d. @throws Error for empty d or n > 24.
double signFlipPGreater(const std::vector<double>& d);

/// Interquartile mean: the mean of what remains after cutting floor(n / 4)
/// values from each end of the sorted sample (scipy.stats.trim_mean(x, 0.25),
/// rliable's IQM). @throws Error if empty.
double interquartileMean(std::vector<double> x);

/// Percentile bootstrap CI of the IQM over `x` (the unit: training seeds;
/// with one task, rliable's stratified bootstrap is this): B resamples of n
/// with replacement, indices from Rng(seed).below(n).
Interval bootstrapIqmCi(const std::vector<double>& x, const BootstrapOptions& options = {});

/// Holm–Bonferroni adjusted p-values, in the input order: sort ascending,
/// p~(k) = max_{j<=k} min(1, (m-j+1) p(j)). Reject H_i at level alpha iff p~_i <= alpha.
std::vector<double> holmAdjust(const std::vector<double>& p);

}  // namespace skillseq::bench
