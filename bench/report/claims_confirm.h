// The confirmatory mode of `skillseq claims`: a pre-registration file's
// hypotheses decided on the runs of the study it names, by the tests, order
// and rules written in it (docs/claims.md, "Confirmatory mode").
#pragma once

#include <string>
#include <vector>

#include "bench/report/statistics.h"

namespace skillseq::bench {

/// One pre-registered hypothesis: variant `a` beats every variant of `b` on
/// every metric (an intersection-union test when there are several).
struct PreregHypothesis {
  int claim{0};
  std::string figure, statement;
  std::vector<std::string> metrics;  ///< success_4, success_2_4, return_area, samples_2..samples_4.
  std::string a;
  std::vector<std::string> b;
  double sesoi{0.0};     ///< Smallest effect of interest, in the metric's unit (the TOST margin).
  bool underpowered{false};  ///< status: underpowered (reported, never decided).
};

/// A pre-registration (data/experiments/claims/confirm_prereg.yaml).
struct Prereg {
  std::string path;
  std::string study;  ///< The experiment config it pre-registers, resolved against the file's folder.
  double alpha{0.05};
  std::vector<int> sequence;  ///< Fixed testing order of the primaries' superiority tests.
  std::uint64_t bootstrap_seed{27};
  std::vector<PreregHypothesis> hypotheses;
};

/// Reads a pre-registration. @throws ConfigError naming the file, the line and
/// the key for unknown keys, missing or bad values, and a sequence that does
/// not list every primary exactly once.
Prereg readPrereg(const std::string& path);

/// One leg of a hypothesis: a against one b on one metric, over the paired seeds.
struct ConfirmLeg {
  std::string b, metric;
  std::vector<double> a_values, b_values;  ///< Per seed, in seed order.
  double mean_a{0.0}, mean_b{0.0};
  double effect{0.0};  ///< Mean per-seed difference a - b.
  Interval t_ci;       ///< 95 % paired t-interval of the effect.
  double p_greater{1.0};  ///< One-sided exact sign-flip p of effect > 0.
  double p_less{1.0};     ///< Of effect < 0 (a reversal).
  double p_tost{1.0};     ///< Equivalence within +-sesoi: the larger of the two shifted one-sided p.
  double iqm_a{0.0}, iqm_b{0.0};
  Interval iqm_a_ci, iqm_b_ci;  ///< Bootstrap (stratified: one task) 95 % intervals.
  double improvement{0.0};      ///< Share of seeds with a > b (ties half).
  Interval improvement_ci;      ///< Wilson 95 % on that share.
};

struct ConfirmRow {
  PreregHypothesis h;
  int n{0};  ///< Paired seeds.
  std::vector<std::uint64_t> seeds;
  std::vector<ConfirmLeg> legs;
  double p_superiority{1.0};  ///< Intersection-union: the largest leg p_greater.
  double p_not{1.0};          ///< For "does not hold": min(reversal, TOST) per leg, Bonferroni over legs.
  double holm_p_not{1.0};     ///< Holm over the claims tested for "does not hold" (NaN if not tested).
  bool tested_not{false};
  std::string verdict;  ///< holds, does not hold, inconclusive, underpowered.
  std::string reason;
};

struct ConfirmTable {
  Prereg prereg;
  std::string results_dir;
  std::vector<ConfirmRow> rows;  ///< In the pre-registration's order.
  std::vector<std::string> revisions;  ///< Distinct git revisions of the runs.
};

/// Decides every hypothesis of `prereg` on the finished runs of `results_dir`.
/// @throws Error if a variant is missing, the variants' seeds or evaluation
/// scenes differ (nothing would pair), or a run is unfinished.
ConfirmTable evaluateConfirm(const Prereg& prereg, const std::string& results_dir);

/// Writes OUT/confirm.md, OUT/confirm.csv and OUT/figures/ (per-seed values and
/// the performance profile of final stage-4 success, CSV + gnuplot; the PNGs
/// when `plots`).
void writeConfirm(const ConfirmTable& table, const std::string& out_dir, bool plots = true);

}  // namespace skillseq::bench
