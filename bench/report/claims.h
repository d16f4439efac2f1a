// The paper's experimental claims (§IV, Figs. 4–7) checked against compare/sweep
// results directories: one row per claim and regime (results dir × variant pair),
// with an effect size, a bootstrap CI over seeds, a paired sign-flip or Welch
// test, Holm–Bonferroni across the whole table and a verdict (docs/claims.md).
#pragma once

#include <string>
#include <vector>

#include "bench/report/aggregate.h"

namespace skillseq::bench {

/// One claim in one regime. `applicable` false: the results dir lacks the
/// variants the claim needs (an "n/a" row; no test, not in the Holm family).
struct ClaimRow {
  int claim{0};  ///< 1..5, as in claimText().
  std::string results_dir;
  bool applicable{true};
  std::string variant_a, method_a;  ///< The side the paper says is better.
  std::string variant_b, method_b;
  int n_a{0}, n_b{0};  ///< Finished seeds.
  std::vector<double> per_seed_a, per_seed_b;  ///< The metric per seed, in seed order.
  double mean_a{0.0}, mean_b{0.0};
  double effect{0.0};  ///< mean_a - mean_b (paired: mean of per-seed differences, the same number).
  Interval ci;         ///< 95 % percentile bootstrap of the effect over seeds.
  bool paired{false};  ///< Same seeds and evaluation scenes: sign-flip test on per-seed differences.
  std::string test;    ///< "sign-flip (paired)", "Welch" or "none".
  double p{0.0};       ///< Two-sided; NaN without a test.
  double holm_p{0.0};  ///< Holm–Bonferroni over every tested row of the table; NaN without a test.
  std::string verdict;  ///< "holds", "does not hold", "inconclusive" or "n/a".
  std::string reason;   ///< Why that verdict.
  std::string note;     ///< Per-stage detail, config differences, what was missing.
};

struct ClaimsTable {
  std::vector<ClaimRow> rows;
  int holm_m{0};                      ///< Distinct tests (the Holm family).
  int duplicates{0};                  ///< Tested rows repeating an earlier row's test exactly (not in the family).
  std::vector<std::string> summaries;  ///< One line per claim 1..5.
};

/// The paper's figure (e.g. "Fig. 6") and statement of claim 1..5.
std::string claimFigure(int claim);
std::string claimText(int claim);
/// The per-seed metric the claim's effect is computed from.
std::string claimMetric(int claim);

/// Mean greedy evaluation return over the run: trapezoidal area under
/// (nominal evaluation step, mean_return) divided by the steps it spans
/// (the value itself for a single evaluation).
double meanReturnArea(const RunData& run);

/// Evaluates claims 1..5 in every regime of every results dir.
/// @throws Error for a dir that is not a results dir or has no finished run.
ClaimsTable evaluateClaims(const std::vector<std::string>& results_dirs);

/// Writes OUT/claims.md and OUT/claims.csv (creating OUT). @throws Error on a failed write.
void writeClaims(const ClaimsTable& table, const std::string& out_dir);

}  // namespace skillseq::bench
