// bench/report/statistics: the t distribution, Welch, paired t, sign-flip permutation,
// Wilson, percentile bootstrap and Holm against textbook and closed-form values.
// Known values: Student's sleep data (Cushny & Peebles, R `sleep`: t.test gives
// Welch t = -1.8608, df = 17.776, p = 0.07939; paired t = -4.0621, df = 9,
// p = 0.002833), Newcombe (1998) Table I for Wilson, R `p.adjust(..., "holm")`.
#include <algorithm>
#include <cmath>
#include <vector>

#define BOOST_TEST_MODULE statistics_test
#include <boost/test/unit_test.hpp>

#include "bench/report/statistics.h"
#include "world/error.h"
#include "world/rng.h"

using namespace skillseq::bench;

namespace {

// R's `sleep`: extra hours of sleep with drug 1 and drug 2, the same 10 patients.
const std::vector<double> kSleep1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kSleep2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

}  // namespace

BOOST_AUTO_TEST_CASE(incomplete_beta_closed_forms) {
  // I_x(2, 3) = sum_{j=2..4} C(4, j) x^j (1-x)^(4-j); at 0.4: 0.3456 + 0.1536 + 0.0256.
  BOOST_TEST(incompleteBeta(2, 3, 0.4) == 0.5248, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(incompleteBeta(1, 1, 0.3) == 0.3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(incompleteBeta(0.5, 0.5, 0.5) == 0.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(incompleteBeta(3, 2, 0.9) == 1.0 - incompleteBeta(2, 3, 0.1), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(student_t_known_values) {
  const auto tol = boost::test_tools::tolerance(1e-9);
  BOOST_TEST(studentTCdf(1.0, 1.0) == 0.75, tol);                            // Cauchy
  BOOST_TEST(studentTCdf(1.0, 2.0) == 0.5 + 1.0 / (2.0 * std::sqrt(3.0)), tol);  // df 2 closed form
  BOOST_TEST(studentTCdf(0.0, 7.0) == 0.5, tol);
  BOOST_TEST(studentTCdf(2.228138851986, 10.0) == 0.975, tol);   // table value t_{0.975,10}
  BOOST_TEST(studentTCdf(-2.015048372669, 5.0) == 0.05, tol);    // t_{0.95,5}
  BOOST_TEST(studentTCdf(1.0, 3.0) == 0.8044988905221, tol);     // numerical integration of the pdf
  BOOST_TEST(studentTQuantile(0.975, 4.0) == 2.776445105198, boost::test_tools::tolerance(1e-8));
  BOOST_TEST(studentTQuantile(0.975, 1.0) == 12.70620473617, boost::test_tools::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(welch_known_values) {
  // a = 1..5, b = 2, 4, .., 10: t = -3 / sqrt(0.5 + 2), df = 6.25 / 1.0625,
  // p = 0.10753119 (scipy.stats.ttest_ind(a, b, equal_var=False) gives the same).
  const WelchResult w = welchTTest({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  BOOST_TEST(w.t == -3.0 / std::sqrt(2.5), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w.df == 6.25 / 1.0625, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w.p == 0.1075311949302, boost::test_tools::tolerance(1e-8));
  BOOST_TEST(welchTTest({0.5, 0.5}, {0.5, 0.5}).p == 1.0);
  BOOST_TEST(welchTTest({1, 1}, {0, 0}).p == 0.0);
}

BOOST_AUTO_TEST_CASE(moments_and_t_interval) {
  const Moments m = moments({1, 2, 3, 4, std::nan("")});
  BOOST_TEST(m.n == 4);
  BOOST_TEST(m.mean == 2.5);
  BOOST_TEST(m.std == std::sqrt(5.0 / 3.0), boost::test_tools::tolerance(1e-12));
  // n = 2, values 0.2 and 0.6: s = 0.2 sqrt(2), half width t_{0.975,1} s / sqrt(2) = 12.7062 * 0.2.
  const Interval ci = tInterval95({0.2, 0.6});
  BOOST_TEST(ci.lo == 0.4 - 12.70620473617 * 0.2, boost::test_tools::tolerance(1e-8));
  BOOST_TEST(ci.hi == 0.4 + 12.70620473617 * 0.2, boost::test_tools::tolerance(1e-8));
}


BOOST_AUTO_TEST_CASE(welch_on_the_sleep_data) {
  const WelchResult w = welchTTest(kSleep1, kSleep2);
  BOOST_TEST(w.t == -1.8608, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(w.df == 17.776, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(w.p == 0.07939, boost::test_tools::tolerance(1e-3));
  BOOST_CHECK_THROW(welchTTest({1.0}, {1.0, 2.0}), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(paired_t_on_the_sleep_data) {
  const TestResult r = pairedTTest(kSleep1, kSleep2);
  BOOST_TEST(r.statistic == -4.062127683382037, boost::test_tools::tolerance(1e-10));
  BOOST_TEST(r.df == 9.0);
  BOOST_TEST(r.p == 0.002833, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(r.n == 10);
  // NaN pairs drop out; constant differences: p = 0 (nonzero) or 1 (zero).
  BOOST_TEST(pairedTTest({1, 2, std::nan("")}, {0, 1, 5}).p == 0.0);
  BOOST_TEST(pairedTTest({1, 2}, {1, 2}).p == 1.0);
  BOOST_CHECK_THROW(pairedTTest({1, 2}, {1}), skillseq::Error);
  BOOST_CHECK_THROW(pairedTTest({1}, {2}), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(sign_flip_exact_counts) {
  // d = 1, 2, 3: sums over the 8 sign patterns 6 4 2 0 0 -2 -4 -6; |s| >= 6 twice: p = 2/8.
  TestResult r = signFlipTest({1, 2, 3}, {0, 0, 0});
  BOOST_TEST(r.exact);
  BOOST_TEST(r.p == 0.25);
  BOOST_TEST(r.statistic == 2.0);
  // Sleep: nine negative differences and one zero; only the all-same-sign
  // patterns (times the zero's two signs) reach |sum|: 4 / 2^10.
  r = signFlipTest(kSleep1, kSleep2);
  BOOST_TEST(r.p == 4.0 / 1024.0);
  // Two seeds: the smallest possible p is 2/4 (the floor summary.md states).
  BOOST_TEST(signFlipTest({0.9, 0.8}, {0.1, 0.2}).p == 0.5);
  // Ties by rounding count as ties: 0.1 + 0.2 vs 0.3.
  BOOST_TEST(signFlipTest({0.1, 0.2, 0.3}, {0.0, 0.0, 0.6}).p == 1.0);
  BOOST_TEST(signFlipTest({0.5}, {0.5}).p == 1.0);
}

BOOST_AUTO_TEST_CASE(sign_flip_monte_carlo_is_seeded) {
  // 24 equal positive differences, forced Monte Carlo (exact_up_to 10): only the
  // two all-same-sign patterns reach |sum|, so hits ~ B 2^-23 = 0 and p = 1/(1+B).
  const std::vector<double> a(24, 1.0), b(24, 0.0);
  const TestResult r = signFlipTest(a, b, 10, 2000, 7);
  BOOST_TEST(!r.exact);
  BOOST_TEST(r.p == 1.0 / 2001.0);
  // Alternating differences: the null; Monte Carlo p near the exact one.
  std::vector<double> c;
  for (int i = 0; i < 14; ++i) c.push_back(i % 2 ? 1.0 + 0.1 * i : -1.0 - 0.1 * i);
  const std::vector<double> z(c.size(), 0.0);
  const double exact = signFlipTest(c, z).p;
  const TestResult mc = signFlipTest(c, z, 0, 20000, 11);
  BOOST_TEST(mc.p == exact, boost::test_tools::tolerance(0.03));
  BOOST_TEST(signFlipTest(c, z, 0, 20000, 11).p == mc.p);  // same seed, same p
  BOOST_TEST(signFlipTest(c, z, 0, 20000, 12).p != mc.p);
}

BOOST_AUTO_TEST_CASE(wilson_matches_newcombe_table) {
  // The table gives 4 decimals: agree to half a unit in the last place.
  const auto near = [](double x, double table) { return std::abs(x - table) <= 5e-5; };
  Interval w = wilsonInterval(81, 263);
  BOOST_TEST(near(w.lo, 0.2553));
  BOOST_TEST(near(w.hi, 0.3662));
  w = wilsonInterval(15, 148);
  BOOST_TEST(near(w.lo, 0.0624));
  BOOST_TEST(near(w.hi, 0.1605));
  w = wilsonInterval(0, 20);
  BOOST_TEST(w.lo == 0.0);
  BOOST_TEST(near(w.hi, 0.1611));
  w = wilsonInterval(1, 29);
  BOOST_TEST(near(w.lo, 0.0061));
  BOOST_TEST(near(w.hi, 0.1718));
  // The formula itself (scipy binomtest(7, 20).proportion_ci("wilson") to 1e-15).
  w = wilsonInterval(7, 20);
  BOOST_TEST(w.lo == 0.1811918241010821, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w.hi == 0.5671457233147637, boost::test_tools::tolerance(1e-12));
  w = wilsonInterval(20, 20);
  BOOST_TEST(w.hi == 1.0);
  BOOST_TEST(w.lo > 0.8);
  w = wilsonInterval(0, 0);
  BOOST_TEST((w.lo == 0.0 && w.hi == 1.0));
  BOOST_CHECK_THROW(wilsonInterval(3, 2), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(quantiles_interpolate_linearly) {
  const std::vector<double> s{1, 2, 4, 8};
  BOOST_TEST(quantileSorted(s, 0.0) == 1.0);
  BOOST_TEST(quantileSorted(s, 1.0) == 8.0);
  BOOST_TEST(quantileSorted(s, 0.5) == 3.0);                  // h = 1.5
  BOOST_TEST(quantileSorted(s, 0.9) == 6.8, boost::test_tools::tolerance(1e-12));  // h = 2.7
  BOOST_CHECK_THROW(quantileSorted({}, 0.5), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(bootstrap_percentile_interval) {
  // The definition, written out: B resamples from Rng(seed).below(n), sorted, h = (B-1) q.
  const std::vector<double> x{0.2, 0.4, 0.6, 0.8, 1.0};
  BootstrapOptions o;
  o.resamples = 999;
  o.seed = 42;
  skillseq::Rng rng(o.seed);
  std::vector<double> means;
  for (int b = 0; b < o.resamples; ++b) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += x[rng.below(x.size())];
    means.push_back(s / 5.0);
  }
  std::sort(means.begin(), means.end());
  const Interval ci = bootstrapMeanCi(x, o);
  BOOST_TEST(ci.lo == quantileSorted(means, 0.025));
  BOOST_TEST(ci.hi == quantileSorted(means, 0.975));
  // Near the plug-in normal interval 0.6 ± 1.96 · sqrt(0.064 / 5) (discreteness aside).
  BOOST_TEST(ci.lo == 0.378, boost::test_tools::tolerance(0.1));
  BOOST_TEST(ci.hi == 0.822, boost::test_tools::tolerance(0.1));
  // Deterministic for a seed; another seed moves it; B = 10 000 default.
  BOOST_TEST(bootstrapMeanCi(x, o).lo == ci.lo);
  BOOST_TEST(BootstrapOptions{}.resamples == 10000);
  // Rates stay inside [0, 1] (unlike the t-interval); edge cases.
  const Interval r = bootstrapMeanCi({0.0, 1.0});
  BOOST_TEST(r.lo == 0.0);
  BOOST_TEST(r.hi == 1.0);
  BOOST_TEST(tInterval95({0.0, 1.0}).lo < -5.0);
  BOOST_TEST(clipped(tInterval95({0.0, 1.0}), 0.0, 1.0).lo == 0.0);
  const Interval one = bootstrapMeanCi({0.3, std::nan("")});
  BOOST_TEST((one.lo == 0.3 && one.hi == 0.3));
  BOOST_TEST(std::isnan(bootstrapMeanCi({}).lo));
  const Interval same = bootstrapMeanCi({0.7, 0.7, 0.7});
  BOOST_TEST((same.lo == 0.7 && same.hi == 0.7));
  o.resamples = 0;
  BOOST_CHECK_THROW(bootstrapMeanCi(x, o), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(bootstrap_difference_of_independent_means) {
  // The definition, written out: per resample n_a draws from a, then n_b from b, one Rng(seed).
  const std::vector<double> a{0.6, 0.8, 1.0}, b{0.0, 0.2, 0.1, 0.3};
  BootstrapOptions o;
  o.resamples = 999;
  o.seed = 7;
  skillseq::Rng rng(o.seed);
  std::vector<double> diffs;
  for (int r = 0; r < o.resamples; ++r) {
    double sa = 0, sb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sa += a[rng.below(a.size())];
    for (std::size_t i = 0; i < b.size(); ++i) sb += b[rng.below(b.size())];
    diffs.push_back(sa / 3.0 - sb / 4.0);
  }
  std::sort(diffs.begin(), diffs.end());
  const Interval ci = bootstrapMeanDifferenceCi(a, b, o);
  BOOST_TEST(ci.lo == quantileSorted(diffs, 0.025));
  BOOST_TEST(ci.hi == quantileSorted(diffs, 0.975));
  BOOST_TEST((ci.lo > 0.4 && ci.hi < 0.9));  // the difference of means is 0.65
  // Constant groups give the difference alone; empty groups NaN; NaN entries are dropped.
  const Interval same = bootstrapMeanDifferenceCi({0.5, 0.5}, {0.0, std::nan(""), 0.0});
  BOOST_TEST((same.lo == 0.5 && same.hi == 0.5));
  BOOST_TEST(std::isnan(bootstrapMeanDifferenceCi({}, b).lo));
  o.resamples = 0;
  BOOST_CHECK_THROW(bootstrapMeanDifferenceCi(a, b, o), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(holm_matches_r_p_adjust) {
  // p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  const std::vector<double> adj = holmAdjust({0.01, 0.04, 0.03, 0.005});
  const std::vector<double> expected{0.03, 0.06, 0.06, 0.02};
  for (std::size_t i = 0; i < adj.size(); ++i) BOOST_TEST(adj[i] == expected[i], boost::test_tools::tolerance(1e-12));
  // Capped at 1; monotone in the sorted order; one test is unadjusted.
  const std::vector<double> capped = holmAdjust({0.5, 0.6});
  BOOST_TEST(capped[0] == 1.0);
  BOOST_TEST(capped[1] == 1.0);
  BOOST_TEST(holmAdjust({0.02})[0] == 0.02);
  BOOST_TEST(holmAdjust({}).empty());
  BOOST_CHECK_THROW(holmAdjust({std::nan("")}), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(one_sided_sign_flip_counts_every_pattern_at_or_above_the_observed_sum) {
  BOOST_TEST(signFlipPGreater({1, 2, 3}) == 1.0 / 8.0);      // only the observed signs reach 6
  BOOST_TEST(signFlipPGreater({1, -1}) == 3.0 / 4.0);        // sums 0, -2, 2, 0 against 0
  BOOST_TEST(signFlipPGreater({-1, -2, -3}) == 1.0);         // every pattern is at or above -6
  BOOST_TEST(signFlipPGreater({0, 0, 0, 0}) == 1.0);         // all ties
  BOOST_TEST(signFlipPGreater({0.1, 0.2, 0.3}) == 1.0 / 8.0);  // 0.1 + 0.2 rounding counts as a tie, not below
  std::vector<double> sixteen(16, 1.0);
  BOOST_TEST(signFlipPGreater(sixteen) == std::ldexp(1.0, -16));  // the floor at 16 seeds
  BOOST_CHECK_THROW(signFlipPGreater({}), skillseq::Error);
  BOOST_CHECK_THROW(signFlipPGreater(std::vector<double>(25, 1.0)), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(interquartile_mean_and_its_bootstrap_interval) {
  BOOST_TEST(interquartileMean({1, 2, 3, 4, 100, 5, 6, 7}) == 4.5);  // cuts 1, 2 and 7, 100
  BOOST_TEST(interquartileMean({3, 1, 2}) == 2.0);                    // n < 4 cuts nothing
  BOOST_TEST(interquartileMean({1, 2, 3, 4, 5}) == 3.0);              // cuts 1 and 5
  BOOST_CHECK_THROW(interquartileMean({}), skillseq::Error);
  const Interval constant = bootstrapIqmCi({0.7, 0.7, 0.7, 0.7});
  BOOST_TEST(constant.lo == 0.7);
  BOOST_TEST(constant.hi == 0.7);
  const std::vector<double> x = {0.2, 0.9, 0.85, 0.95, 0.8, 0.88, 0.91, 0.1, 0.87, 0.93};
  BootstrapOptions o;
  o.seed = 27;
  const Interval a = bootstrapIqmCi(x, o), b = bootstrapIqmCi(x, o);
  BOOST_TEST(a.lo == b.lo);  // seeded: the same interval twice
  BOOST_TEST(a.hi == b.hi);
  BOOST_TEST(a.lo <= interquartileMean(x));
  BOOST_TEST(a.hi >= interquartileMean(x));
  BOOST_TEST(a.lo >= 0.1);
  BOOST_TEST(a.hi <= 0.95);
  o.seed = 28;
  const Interval c = bootstrapIqmCi(x, o);
  BOOST_TEST((c.lo != a.lo || c.hi != a.hi));  // another seed, other resamples
}

BOOST_AUTO_TEST_CASE(wilson_interval_with_half_counts) {
  const Interval whole = wilsonInterval(3, 10), same = wilsonIntervalHalves(3.0, 10);
  BOOST_TEST(whole.lo == same.lo);
  BOOST_TEST(whole.hi == same.hi);
  const Interval half = wilsonIntervalHalves(2.5, 5);  // P = 0.5: symmetric around it
  BOOST_TEST(half.lo + half.hi == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(wilsonIntervalHalves(5.0, 5).hi == 1.0);
  BOOST_TEST(wilsonIntervalHalves(0.0, 5).lo == 0.0);
  BOOST_CHECK_THROW(wilsonIntervalHalves(5.5, 5), skillseq::Error);
  BOOST_CHECK_THROW(wilsonIntervalHalves(-0.5, 5), skillseq::Error);
}
