// Bootstrap, Wilson, Welch, paired t, sign-flip and Holm, on small samples of seeds.
#include "bench/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/error.h"

namespace skillseq::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of I_x(a, b) (modified Lentz; Numerical Recipes' betacf).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (!std::isnan(x)) out.push_back(x);
  return out;
}

// The pairwise differences a_i - b_i of the pairs where neither is NaN.
std::vector<double> differences(const std::vector<double>& a, const std::vector<double>& b, const char* who) {
  if (a.size() != b.size()) throw Error(std::string(who) + ": the paired samples differ in length");
  std::vector<double> d;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!std::isnan(a[i]) && !std::isnan(b[i])) d.push_back(a[i] - b[i]);
  return d;
}

}  // namespace

double incompleteBeta(double a, double b, double x) {
  if (!(a > 0 && b > 0)) throw Error("incompleteBeta: a and b must be > 0");
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(ln_front);
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); else use the symmetry.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, double df) {
  if (!(df > 0)) throw Error("studentTCdf: df must be > 0");
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * incompleteBeta(df / 2.0, 0.5, df / (df + t * t));  // P(T > |t|)
  return t > 0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double df) {
  if (!(p > 0 && p < 1)) throw Error("studentTQuantile: p must be in (0, 1)");
  double lo = -1.0, hi = 1.0;
  while (studentTCdf(lo, df) > p) lo *= 2.0;
  while (studentTCdf(hi, df) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::fabs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Moments moments(const std::vector<double>& v) {
  Moments m;
  double sum = 0.0;
  for (double x : v)
    if (!std::isnan(x)) {
      sum += x;
      ++m.n;
    }
  if (m.n == 0) {
    m.mean = kNaN;
    return m;
  }
  m.mean = sum / m.n;
  if (m.n >= 2) {
    double ss = 0.0;
    for (double x : v)
      if (!std::isnan(x)) ss += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(ss / (m.n - 1));
  }
  return m;
}

Interval tInterval95(const std::vector<double>& v) {
  const Moments m = moments(v);
  if (m.n < 2) return {m.mean, m.mean};
  const double half = studentTQuantile(0.975, m.n - 1) * m.std / std::sqrt(static_cast<double>(m.n));
  return {m.mean - half, m.mean + half};
}

Interval clipped(Interval i, double lo, double hi) {
  if (!std::isnan(i.lo)) i.lo = std::min(std::max(i.lo, lo), hi);
  if (!std::isnan(i.hi)) i.hi = std::min(std::max(i.hi, lo), hi);
  return i;
}

double quantileSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw Error("quantileSorted: empty sample");
  if (!(q >= 0.0 && q <= 1.0)) throw Error("quantileSorted: q must be in [0, 1]");
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

Interval bootstrapMeanCi(const std::vector<double>& x, const BootstrapOptions& o) {
  if (o.resamples < 1) throw Error("bootstrapMeanCi: resamples must be >= 1");
  if (!(o.level > 0.0 && o.level < 1.0)) throw Error("bootstrapMeanCi: level must be in (0, 1)");
  const std::vector<double> v = finite(x);
  if (v.empty()) return {kNaN, kNaN};
  if (v.size() == 1) return {v[0], v[0]};
  Rng rng(o.seed);
  std::vector<double> means(static_cast<std::size_t>(o.resamples));
  const std::uint64_t n = v.size();
  for (double& m : means) {
    double sum = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) sum += v[rng.below(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - o.level) / 2.0;
  Interval ci{quantileSorted(means, tail), quantileSorted(means, 1.0 - tail)};
  // Rounding in the sums can step a hair outside the sample's range; the bootstrap cannot.
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return clipped(ci, *lo, *hi);
}

Interval bootstrapMeanDifferenceCi(const std::vector<double>& a, const std::vector<double>& b,
                                   const BootstrapOptions& o) {
  if (o.resamples < 1) throw Error("bootstrapMeanDifferenceCi: resamples must be >= 1");
  if (!(o.level > 0.0 && o.level < 1.0)) throw Error("bootstrapMeanDifferenceCi: level must be in (0, 1)");
  const std::vector<double> x = finite(a), y = finite(b);
  if (x.empty() || y.empty()) return {kNaN, kNaN};
  Rng rng(o.seed);
  const auto resampledMean = [&rng](const std::vector<double>& v) {
    const std::uint64_t n = v.size();
    double sum = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) sum += v[rng.below(n)];
    return sum / static_cast<double>(n);
  };
  std::vector<double> diffs(static_cast<std::size_t>(o.resamples));
  for (double& d : diffs) {
    const double mx = resampledMean(x);
    d = mx - resampledMean(y);
  }
  std::sort(diffs.begin(), diffs.end());
  const double tail = (1.0 - o.level) / 2.0;
  const auto [xlo, xhi] = std::minmax_element(x.begin(), x.end());
  const auto [ylo, yhi] = std::minmax_element(y.begin(), y.end());
  return clipped({quantileSorted(diffs, tail), quantileSorted(diffs, 1.0 - tail)}, *xlo - *yhi, *xhi - *ylo);
}

Interval wilsonInterval(std::uint64_t k, std::uint64_t n, double z) {
  if (k > n) throw Error("wilsonInterval: k > n");
  return wilsonIntervalHalves(static_cast<double>(k), n, z);
}

Interval wilsonIntervalHalves(double k, std::uint64_t n, double z) {
  if (!(k >= 0.0 && k <= static_cast<double>(n))) throw Error("wilsonInterval: k outside [0, n]");
  if (n == 0) return {0.0, 1.0};
  const double N = static_cast<double>(n), K = k, z2 = z * z;
  const double centre = (K + z2 / 2.0) / (N + z2);
  const double half = z * std::sqrt(K * (N - K) / N + z2 / 4.0) / (N + z2);
  Interval i{centre - half, centre + half};
  if (K == 0.0) i.lo = 0.0;
  if (K == N) i.hi = 1.0;
  return clipped(i, 0.0, 1.0);
}

WelchResult welchTTest(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = moments(a), mb = moments(b);
  if (ma.n < 2 || mb.n < 2) throw Error("welchTTest: each sample needs at least 2 values");
  const double va = ma.std * ma.std / ma.n, vb = mb.std * mb.std / mb.n;
  WelchResult r;
  const double diff = ma.mean - mb.mean;
  if (va + vb == 0.0) {
    r.df = ma.n + mb.n - 2;
    if (diff == 0.0) return {0.0, r.df, 1.0};
    return {diff > 0 ? INFINITY : -INFINITY, r.df, 0.0};
  }
  r.t = diff / std::sqrt(va + vb);
  r.df = (va + vb) * (va + vb) / (va * va / (ma.n - 1) + vb * vb / (mb.n - 1));
  r.p = incompleteBeta(r.df / 2.0, 0.5, r.df / (r.df + r.t * r.t));  // = 2 P(T > |t|)
  return r;
}

TestResult pairedTTest(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> d = differences(a, b, "pairedTTest");
  if (d.size() < 2) throw Error("pairedTTest: needs at least 2 pairs");
  const Moments m = moments(d);
  TestResult r;
  r.n = m.n;
  r.df = m.n - 1;
  if (m.std == 0.0) {
    if (m.mean == 0.0) return r;  // t = 0, p = 1
    r.statistic = m.mean > 0 ? INFINITY : -INFINITY;
    r.p = 0.0;
    return r;
  }
  r.statistic = m.mean / (m.std / std::sqrt(static_cast<double>(m.n)));
  r.p = incompleteBeta(r.df / 2.0, 0.5, r.df / (r.df + r.statistic * r.statistic));
  return r;
}

TestResult signFlipTest(const std::vector<double>& a, const std::vector<double>& b, int exact_up_to, int resamples,
                        std::uint64_t seed) {
  const std::vector<double> d = differences(a, b, "signFlipTest");
  if (d.empty()) throw Error("signFlipTest: needs at least 1 pair");
  if (exact_up_to > 30) throw Error("signFlipTest: exact_up_to must be <= 30");
  TestResult r;
  r.n = static_cast<int>(d.size());
  double observed = 0.0, scale = 0.0;
  for (double x : d) {
    observed += x;
    scale += std::fabs(x);
  }
  r.statistic = observed / static_cast<double>(d.size());
  // Sums that equal the observed one up to rounding count as ties (>=).
  const double threshold = std::fabs(observed) - 1e-12 * std::max(1.0, scale);
  if (r.n <= exact_up_to) {
    const std::uint64_t patterns = 1ULL << r.n;
    std::uint64_t hits = 0;
    for (std::uint64_t mask = 0; mask < patterns; ++mask) {
      double s = 0.0;
      for (int i = 0; i < r.n; ++i) s += ((mask >> i) & 1ULL) ? -d[static_cast<std::size_t>(i)] : d[static_cast<std::size_t>(i)];
      if (std::fabs(s) >= threshold) ++hits;
    }
    r.p = static_cast<double>(hits) / static_cast<double>(patterns);
    r.exact = true;
    return r;
  }
  if (resamples < 1) throw Error("signFlipTest: resamples must be >= 1");
  Rng rng(seed);
  std::uint64_t hits = 0;
  for (int b2 = 0; b2 < resamples; ++b2) {
    double s = 0.0;
    for (double x : d) s += (rng.nextU64() >> 63) ? -x : x;
    if (std::fabs(s) >= threshold) ++hits;
  }
  r.p = (1.0 + static_cast<double>(hits)) / (1.0 + resamples);
  return r;
}

double signFlipPGreater(const std::vector<double>& d) {
  if (d.empty()) throw Error("signFlipPGreater: needs at least 1 difference");
  if (d.size() > 24) throw Error("signFlipPGreater: at most 24 differences (all 2^n sign patterns)");
  const int n = static_cast<int>(d.size());
  double observed = 0.0, scale = 0.0;
  for (double x : d) {
    observed += x;
    scale += std::fabs(x);
  }
  // Sums that equal the observed one up to rounding count as ties (>=).
  const double threshold = observed - 1e-12 * std::max(1.0, scale);
  const std::uint64_t patterns = 1ULL << n;
  std::uint64_t hits = 0;
  for (std::uint64_t mask = 0; mask < patterns; ++mask) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += ((mask >> i) & 1ULL) ? -d[static_cast<std::size_t>(i)] : d[static_cast<std::size_t>(i)];
    if (sum >= threshold) ++hits;
  }
  return static_cast<double>(hits) / static_cast<double>(patterns);
}

double interquartileMean(std::vector<double> x) {
  if (x.empty()) throw Error("interquartileMean: empty sample");
  std::sort(x.begin(), x.end());
  const std::size_t cut = x.size() / 4;
  double sum = 0.0;
  for (std::size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

Interval bootstrapIqmCi(const std::vector<double>& x, const BootstrapOptions& o) {
  if (x.empty()) return Interval{std::nan(""), std::nan("")};
  Rng rng(o.seed);
  std::vector<double> stats, draw(x.size());
  stats.reserve(static_cast<std::size_t>(o.resamples));
  for (int b = 0; b < o.resamples; ++b) {
    for (double& v : draw) v = x[static_cast<std::size_t>(rng.below(x.size()))];
    stats.push_back(interquartileMean(draw));
  }
  std::sort(stats.begin(), stats.end());
  const double tail = (1.0 - o.level) / 2.0;
  return Interval{quantileSorted(stats, tail), quantileSorted(stats, 1.0 - tail)};
}

std::vector<double> holmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  for (std::size_t i = 0; i < m; ++i) {
    order[i] = i;
    if (!(p[i] >= 0.0 && p[i] <= 1.0)) throw Error("holmAdjust: p-values must be in [0, 1]");
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> out(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    out[order[k]] = running;
  }
  return out;
}

}  // namespace skillseq::bench
