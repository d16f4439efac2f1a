#include "bench/aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bench/plots.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

// ---- statistics -------------------------------------------------------------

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

// ---- run files --------------------------------------------------------------

namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    rows.push_back(std::move(f));
  }
  return rows;
}

double toD(const std::string& s, const std::string& where) {
  try {
    return std::stod(s);
  } catch (...) {
    throw Error(where + ": not a number: '" + s + "'");
  }
}

std::string fmt(double v, int prec = 6) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

}  // namespace

RunData readRun(const std::string& dir) {
  RunData r;
  const std::string cfg = dir + "/config.yaml";
  try {
    const YAML::Node y = YAML::LoadFile(cfg);
    r.seed = y["run"]["seed"].as<std::uint64_t>();
    r.steps = y["run"]["steps"].as<std::uint64_t>();
    r.method = y["method"].as<std::string>();
    r.eval_every = y["eval"]["every"].as<std::uint64_t>();
  } catch (const YAML::Exception& e) {
    throw Error(cfg + ": " + e.what());
  }
  const std::string eval_path = dir + "/eval.csv", ep_path = dir + "/episodes.csv", src_path = dir + "/sources.csv";
  if (fs::exists(eval_path))
    for (const auto& f : readCsv(eval_path)) {
      if (f.size() < 8) throw Error(eval_path + ": short row");
      RunData::Eval e{};
      e.env_steps = static_cast<std::uint64_t>(toD(f[0], eval_path));
      for (int k = 0; k < 4; ++k) e.success[static_cast<std::size_t>(k)] = toD(f[2 + k], eval_path);
      e.mean_return = toD(f[6], eval_path);
      r.evals.push_back(e);
    }
  if (fs::exists(ep_path))
    for (const auto& f : readCsv(ep_path)) {
      if (f.size() < 13) throw Error(ep_path + ": short row");
      RunData::Episode e{};
      e.env_steps = static_cast<std::uint64_t>(toD(f[1], ep_path));
      e.ret = toD(f[2], ep_path);
      e.stage = static_cast<int>(toD(f[3], ep_path));
      for (int k = 0; k < 4; ++k) e.samples[static_cast<std::size_t>(k)] = toD(f[9 + k], ep_path);
      e.theta_explored.fill(kNaN);
      r.episodes.push_back(e);
    }
  // sources.csv (runs since it exists): one row per episode, in the same order.
  if (fs::exists(src_path)) {
    const auto rows = readCsv(src_path);
    if (rows.size() != r.episodes.size()) throw Error(src_path + ": row count differs from episodes.csv");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() < 10) throw Error(src_path + ": short row");
      for (int k = 0; k < 4; ++k) r.episodes[i].theta_explored[static_cast<std::size_t>(k)] = toD(rows[i][2 + k], src_path);
    }
  }
  r.finished = !r.evals.empty() && r.evals.back().env_steps >= r.steps;
  return r;
}

std::uint64_t nominalEvalStep(std::uint64_t e, std::uint64_t every, std::uint64_t budget) {
  if (e >= budget || every == 0) return budget;
  return e / every * every;
}

std::vector<double> evalCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int what) {
  std::vector<double> out(grid.size(), kNaN);
  std::size_t i = 0;
  double held = kNaN;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    while (i < run.evals.size() && nominalEvalStep(run.evals[i].env_steps, run.eval_every, run.steps) <= grid[g]) {
      held = what < 4 ? run.evals[i].success[static_cast<std::size_t>(what)] : run.evals[i].mean_return;
      ++i;
    }
    out[g] = held;
  }
  return out;
}

namespace {

/// The value of the last episode ended at or before each x (`initial` before the first; NaN past the budget).
template <typename Value>
std::vector<double> heldCurve(const RunData& run, const std::vector<std::uint64_t>& grid, double initial,
                              Value value) {
  std::vector<double> out(grid.size(), 0.0);
  std::size_t i = 0;
  double held = initial;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    while (i < run.episodes.size() && run.episodes[i].env_steps <= grid[g]) held = value(run.episodes[i++]);
    out[g] = grid[g] > run.steps ? kNaN : held;
  }
  return out;
}

/// Mean of value(episode) over the last `window` episodes ended at or before each x.
template <typename Value>
std::vector<double> windowCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int window, Value value) {
  std::vector<double> out(grid.size(), kNaN);
  std::size_t i = 0;  // episodes [0, i) ended at or before grid[g]
  for (std::size_t g = 0; g < grid.size(); ++g) {
    while (i < run.episodes.size() && run.episodes[i].env_steps <= grid[g]) ++i;
    if (i == 0 || grid[g] > run.steps) continue;
    const std::size_t from = i > static_cast<std::size_t>(window) ? i - static_cast<std::size_t>(window) : 0;
    double sum = 0.0;
    for (std::size_t j = from; j < i; ++j) sum += value(run.episodes[j]);
    out[g] = sum / static_cast<double>(i - from);
  }
  return out;
}

}  // namespace

std::vector<double> samplesCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage) {
  const auto k = static_cast<std::size_t>(stage);
  return heldCurve(run, grid, 0.0, [k](const RunData::Episode& e) { return e.samples[k]; });
}

std::vector<double> sourceCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage,
                                bool from_network) {
  const auto k = static_cast<std::size_t>(stage);
  const double initial = !run.episodes.empty() && std::isnan(run.episodes.front().theta_explored[k]) ? kNaN : 0.0;
  return heldCurve(run, grid, initial, [k, from_network](const RunData::Episode& e) {
    return from_network ? e.samples[k] - e.theta_explored[k] : e.theta_explored[k];
  });
}

std::vector<double> returnCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int window) {
  return windowCurve(run, grid, window, [](const RunData::Episode& e) { return e.ret; });
}

std::vector<double> trainSuccessCurve(const RunData& run, const std::vector<std::uint64_t>& grid, int stage,
                                      int window) {
  return windowCurve(run, grid, window, [stage](const RunData::Episode& e) { return e.stage > stage ? 1.0 : 0.0; });
}

std::uint64_t stepsToReach(const std::vector<std::uint64_t>& grid, const std::vector<double>& mean, double threshold) {
  for (std::size_t g = 0; g < grid.size() && g < mean.size(); ++g)
    if (!std::isnan(mean[g]) && mean[g] >= threshold) return grid[g];
  return 0;
}

// ---- experiment index -------------------------------------------------------

void writeExperimentIndex(const std::string& dir, const ExperimentIndex& index) {
  fs::create_directories(dir);
  const std::string path = dir + "/experiment.txt";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "# skillseq experiment index (variant order and figure roles for `skillseq aggregate`)\n";
  out << "steps " << index.steps << "\n";
  for (const auto& [name, method] : index.variants) out << "variant " << name << " " << method << "\n";
  for (const auto& [role, names] : index.figures) {
    out << "figure " << role;
    for (const auto& n : names) out << " " << n;
    out << "\n";
  }
  if (!out.flush()) throw Error(path + ": write failed");
}

ExperimentIndex readExperimentIndex(const std::string& dir) {
  ExperimentIndex index;
  std::ifstream in(dir + "/experiment.txt");
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string kind;
    ss >> kind;
    if (kind == "steps") ss >> index.steps;
    else if (kind == "variant") {
      std::string n, m;
      ss >> n >> m;
      index.variants.emplace_back(n, m);
    } else if (kind == "figure") {
      std::string role, n;
      ss >> role;
      std::vector<std::string> names;
      while (ss >> n) names.push_back(n);
      index.figures.emplace_back(role, names);
    }
  }
  return index;
}

// ---- aggregation ------------------------------------------------------------

namespace {

struct VariantRuns {
  std::string name, method;
  std::vector<RunData> runs;  // finished, by seed
};

std::vector<std::uint64_t> multiplesGrid(std::uint64_t step, std::uint64_t budget, bool include_zero) {
  std::vector<std::uint64_t> g;
  if (step == 0) step = budget;
  for (std::uint64_t x = include_zero ? 0 : step; x < budget; x += step) g.push_back(x);
  g.push_back(budget);
  return g;
}

// Writes a CSV: step, then (mean, std) per column set; returns nothing.
struct Table {
  explicit Table(std::vector<std::uint64_t> g) : grid(std::move(g)) {}
  std::vector<std::uint64_t> grid;
  std::vector<std::string> names;
  std::vector<std::vector<Moments>> cols;  // per name, per grid point
  void add(const std::string& name, const std::vector<std::vector<double>>& per_run) {
    names.push_back(name);
    std::vector<Moments> c(grid.size());
    for (std::size_t g = 0; g < grid.size(); ++g) {
      std::vector<double> v;
      for (const auto& r : per_run) v.push_back(r[g]);
      c[g] = moments(v);
    }
    cols.push_back(std::move(c));
  }
  int meanCol(std::size_t i) const { return static_cast<int>(2 + 2 * i); }
  void write(const std::string& path) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "step";
    for (const auto& n : names) out << "," << n << "_mean," << n << "_std";
    out << "\n";
    for (std::size_t g = 0; g < grid.size(); ++g) {
      out << grid[g];
      for (const auto& c : cols) out << "," << fmt(c[g].mean) << "," << fmt(c[g].n ? c[g].std : kNaN);
      out << "\n";
    }
    if (!out.flush()) throw Error(path + ": write failed");
  }
};

template <typename F>
std::vector<std::vector<double>> perRun(const VariantRuns& v, F curve) {
  std::vector<std::vector<double>> out;
  for (const RunData& r : v.runs) out.push_back(curve(r));
  return out;
}

const VariantRuns* findVariant(const std::vector<VariantRuns>& vs, const std::string& name) {
  for (const auto& v : vs)
    if (v.name == name) return &v;
  return nullptr;
}

double readWall(const std::string& marker) {
  std::ifstream in(marker);
  std::string key;
  double v = -1;
  while (in >> key)
    if (key == "wall_seconds") in >> v;
  return v;
}

std::string cell(double v, int prec = 3) { return std::isnan(v) ? "n/a" : fmt(v, prec); }

}  // namespace

int aggregate(const std::string& results_dir, const AggregateOptions& options) {
  const fs::path runs_dir = fs::path(results_dir) / "runs";
  if (!fs::is_directory(runs_dir)) throw Error(runs_dir.string() + ": no such directory (nothing to aggregate)");
  ExperimentIndex index = readExperimentIndex(results_dir);
  // Variants: the index's order, then any other directory under runs/ (sorted).
  std::vector<std::string> order;
  for (const auto& [n, m] : index.variants) order.push_back(n);
  std::vector<std::string> extra;
  for (const auto& d : fs::directory_iterator(runs_dir))
    if (d.is_directory() && std::find(order.begin(), order.end(), d.path().filename().string()) == order.end())
      extra.push_back(d.path().filename().string());
  std::sort(extra.begin(), extra.end());
  order.insert(order.end(), extra.begin(), extra.end());

  std::vector<VariantRuns> variants;
  int used = 0, skipped = 0;
  std::uint64_t budget = index.steps, every = 0;
  for (const std::string& name : order) {
    VariantRuns v;
    v.name = name;
    const fs::path vd = runs_dir / name;
    if (!fs::is_directory(vd)) continue;
    std::vector<fs::path> seeds;
    for (const auto& d : fs::directory_iterator(vd))
      if (d.is_directory() && fs::exists(d.path() / "config.yaml")) seeds.push_back(d.path());
    for (const fs::path& sd : seeds) {
      RunData r = readRun(sd.string());
      if (!r.finished) {
        ++skipped;
        continue;
      }
      r.variant = name;
      const fs::path marker = sd.string() + ".done";
      r.wall_seconds = fs::exists(marker) ? readWall(marker.string()) : -1.0;
      v.method = r.method;
      budget = std::max(budget, r.steps);
      if (every == 0) every = r.eval_every;
      v.runs.push_back(std::move(r));
    }
    std::sort(v.runs.begin(), v.runs.end(), [](const RunData& a, const RunData& b) { return a.seed < b.seed; });
    used += static_cast<int>(v.runs.size());
    if (!v.runs.empty()) variants.push_back(std::move(v));
  }
  if (variants.empty()) throw Error(results_dir + ": no finished runs to aggregate");
  if (skipped) std::fprintf(stderr, "aggregate: %d unfinished run(s) left out\n", skipped);

  const fs::path fig_dir = fs::path(results_dir) / "figures";
  fs::create_directories(fig_dir);
  const std::string fd = fig_dir.string();

  // Grids. Evaluations: eval.every multiples and the budget. Training curves:
  // 100 intervals of the budget (rounded to 10 steps).
  const std::vector<std::uint64_t> eval_grid = multiplesGrid(every, budget, false);
  const std::uint64_t train_step = std::max<std::uint64_t>(10, (budget / 100 + 9) / 10 * 10);
  const std::vector<std::uint64_t> train_grid = multiplesGrid(train_step, budget, true);
  constexpr int kReturnWindow = 20;

  // Fig. 4: training return (moving mean of the last 20 episodes), all variants.
  {
    Table t(train_grid);
    PlotPanel p{"Training return (mean of the last 20 episodes)", "return", {}};
    for (const auto& v : variants) {
      t.add(v.name, perRun(v, [&](const RunData& r) { return returnCurve(r, train_grid, kReturnWindow); }));
      p.series.push_back({v.name, t.meanCol(t.names.size() - 1), t.meanCol(t.names.size() - 1) + 1});
    }
    t.write(fd + "/fig4_reward.csv");
    Table e(eval_grid);
    PlotPanel pe{"Greedy evaluation return", "mean return", {}};
    for (const auto& v : variants) {
      e.add(v.name, perRun(v, [&](const RunData& r) { return evalCurve(r, eval_grid, 4); }));
      pe.series.push_back({v.name, e.meanCol(e.names.size() - 1), e.meanCol(e.names.size() - 1) + 1});
    }
    e.write(fd + "/fig4_eval_return.csv");
    writePlotScript(fd, {"fig4", "fig4_reward.csv", "Fig. 4: reward curves (mean over seeds, band +- 1 std)",
                         "environment steps", 1, 1, {p}});
    writePlotScript(fd, {"fig4_eval", "fig4_eval_return.csv", "Greedy evaluation return (mean over seeds, band +- 1 std)",
                         "environment steps", 1, 1, {pe}});
  }
  // Per-stage success panels for a set of variants (Fig. 5, 7, planner: the
  // greedy evaluations; fig5_train: the training episodes themselves).
  const auto stage_figure = [&](const std::string& name, const std::string& title,
                                const std::vector<const VariantRuns*>& vs, const std::vector<std::uint64_t>& grid,
                                const auto& curve) {
    Table t(grid);
    std::vector<PlotPanel> panels(4);
    for (int k = 0; k < 4; ++k) {
      panels[static_cast<std::size_t>(k)] = {"Stage " + std::to_string(k + 1) + " success", "success rate", {}, 0.0, 1.05, 0.0, 1.0};
      for (const VariantRuns* v : vs) {
        t.add(v->name + "_s" + std::to_string(k + 1), perRun(*v, [&](const RunData& r) { return curve(r, k); }));
        panels[static_cast<std::size_t>(k)].series.push_back(
            {v->name, t.meanCol(t.names.size() - 1), t.meanCol(t.names.size() - 1) + 1});
      }
    }
    t.write(fd + "/" + name + ".csv");
    writePlotScript(fd, {name, name + ".csv", title, "environment steps", 2, 2, panels});
  };
  const auto success_figure = [&](const std::string& name, const std::string& title,
                                  const std::vector<const VariantRuns*>& vs) {
    stage_figure(name, title, vs, eval_grid, [&](const RunData& r, int k) { return evalCurve(r, eval_grid, k); });
  };
  std::vector<const VariantRuns*> all;
  for (const auto& v : variants) all.push_back(&v);
  success_figure("fig5", "Fig. 5: per-stage success of the greedy policy (mean over seeds, band +- 1 std)", all);
  stage_figure("fig5_train",
               "Per-stage success of the training episodes (last " + std::to_string(kReturnWindow) +
                   " episodes; mean over seeds, band +- 1 std)",
               all, train_grid, [&](const RunData& r, int k) { return trainSuccessCurve(r, train_grid, k, kReturnWindow); });

  const auto role = [&](const std::string& r, std::vector<std::string> fallback) {
    for (const auto& [k, names] : index.figures)
      if (k == r) return names;
    return fallback;
  };
  const auto pick = [&](const std::vector<std::string>& names) {
    std::vector<const VariantRuns*> out;
    for (const auto& n : names)
      if (const VariantRuns* v = findVariant(variants, n)) out.push_back(v);
    return out;
  };
  std::vector<std::string> figures{"fig4", "fig4_eval", "fig5", "fig5_train"};
  {
    const auto vs = pick(role("samples", {"improved", "traditional"}));
    if (!vs.empty()) {
      Table t(train_grid);
      std::vector<PlotPanel> panels(4);
      for (int k = 0; k < 4; ++k) {
        panels[static_cast<std::size_t>(k)] = {"Stage " + std::to_string(k + 1) + " positive samples", "cumulative samples", {}};
        panels[static_cast<std::size_t>(k)].band_min = 0.0;
        for (const VariantRuns* v : vs) {
          t.add(v->name + "_s" + std::to_string(k + 1),
                perRun(*v, [&](const RunData& r) { return samplesCurve(r, train_grid, k); }));
          panels[static_cast<std::size_t>(k)].series.push_back(
              {v->name, t.meanCol(t.names.size() - 1), t.meanCol(t.names.size() - 1) + 1});
        }
      }
      t.write(fd + "/fig6.csv");
      writePlotScript(fd, {"fig6", "fig6.csv", "Fig. 6: cumulative positive samples per stage (mean over seeds, band +- 1 std)",
                           "environment steps", 2, 2, panels});
      figures.push_back("fig6");
      // The same samples split by where their theta came from (runs with sources.csv).
      const auto has_sources = [](const VariantRuns* v) {
        for (const RunData& r : v->runs)
          if (r.episodes.empty() || std::isnan(r.episodes.front().theta_explored[0])) return false;
        return true;
      };
      if (std::all_of(vs.begin(), vs.end(), has_sources)) {
        Table ts(train_grid);
        std::vector<PlotPanel> split(4);
        for (int k = 0; k < 4; ++k) {
          split[static_cast<std::size_t>(k)] = {"Stage " + std::to_string(k + 1) + " positive samples by theta source",
                                                "cumulative samples", {}};
          split[static_cast<std::size_t>(k)].band_min = 0.0;
          for (const VariantRuns* v : vs)
            for (const bool net : {true, false}) {
              ts.add(v->name + (net ? "_net_s" : "_explored_s") + std::to_string(k + 1),
                     perRun(*v, [&](const RunData& r) { return sourceCurve(r, train_grid, k, net); }));
              split[static_cast<std::size_t>(k)].series.push_back({v->name + (net ? " network" : " explored"),
                                                                   ts.meanCol(ts.names.size() - 1),
                                                                   ts.meanCol(ts.names.size() - 1) + 1});
            }
        }
        ts.write(fd + "/fig6_sources.csv");
        writePlotScript(fd, {"fig6_sources", "fig6_sources.csv",
                             "Fig. 6 by source: positive samples whose theta came from the network or an exploratory draw",
                             "environment steps", 2, 2, split});
        figures.push_back("fig6_sources");
      }
    }
  }
  {
    const auto vs = pick(role("undersampling", {}));
    if (vs.size() >= 2) {
      success_figure("fig7", "Fig. 7: with vs without under-sampling (mean over seeds, band +- 1 std)", vs);
      figures.push_back("fig7");
    }
  }
  {
    const auto vs = pick(role("planner", {}));
    if (vs.size() >= 2) {
      success_figure("fig_planner", "Planner ablation: per-stage success (mean over seeds, band +- 1 std)", vs);
      figures.push_back("fig_planner");
    }
  }
  if (options.plots)
    for (const auto& f : figures) runGnuplot(fd, f);

  // ---- summary -------------------------------------------------------------
  std::vector<std::uint64_t> sample_marks{2000, 5000, 10000};
  if (std::find(sample_marks.begin(), sample_marks.end(), budget) == sample_marks.end()) sample_marks.push_back(budget);
  const VariantRuns* reference = findVariant(variants, "improved");
  if (!reference) reference = &variants.front();
  const auto final_of = [](const VariantRuns& v, int what) {
    std::vector<double> x;
    for (const RunData& r : v.runs) x.push_back(what < 4 ? r.evals.back().success[static_cast<std::size_t>(what)] : r.evals.back().mean_return);
    return x;
  };
  std::ostringstream csv, md, wall;
  csv << "variant,method,seeds";
  for (int k = 1; k <= 4; ++k) csv << ",success_" << k << ",success_" << k << "_ci_lo,success_" << k << "_ci_hi";
  csv << ",mean_return,mean_return_ci_lo,mean_return_ci_hi,steps_to_50,steps_to_80";
  for (std::uint64_t m : sample_marks)
    for (int k = 1; k <= 4; ++k) csv << ",samples_" << k << "_at_" << m;
  csv << ",welch_t_vs_" << reference->name << ",welch_df,welch_p\n";

  md << "# Summary: " << results_dir << "\n\n"
     << used << " finished runs; budget " << budget << " environment steps; evaluation every " << every
     << " steps (greedy policy on fixed scenes).\n\n"
     << "Final per-stage success (last evaluation) as mean over seeds with a 95 % t-interval over seeds "
        "(mean ± t(0.975, n−1) · s/√n, s the sample standard deviation, n the seeds; not clipped to [0, 1]; n = 1 gives the mean alone).\n\n"
     << "| variant | method | seeds | stage 1 | stage 2 | stage 3 | stage 4 | mean return |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  std::ostringstream md2, md3, md4;
  md2 << "\nEnvironment steps until the mean (over seeds) stage-4 success of the evaluation curve first reaches a threshold:\n\n"
      << "| variant | 50 % | 80 % | wall time per run (mean) |\n|---|---|---|---|\n";
  md3 << "\nCumulative positive samples per stage (mean over seeds; n/a beyond the budget; the last column is the budget):\n\n| variant |";
  for (std::uint64_t m : sample_marks) md3 << " at " << m << " (s1/s2/s3/s4) |";
  md3 << "\n|---|";
  for (std::size_t i = 0; i < sample_marks.size(); ++i) md3 << "---|";
  md3 << "\n";
  md4 << "\nWelch's t-test (two-sided, unequal variances) of `" << reference->name
      << "` against each other variant on final stage-4 success:\n\n"
      << "| variant | mean " << reference->name << " | mean other | t | df | p |\n|---|---|---|---|---|---|\n";

  for (const VariantRuns& v : variants) {
    csv << v.name << "," << v.method << "," << v.runs.size();
    md << "| " << v.name << " | " << v.method << " | " << v.runs.size() << " |";
    for (int k = 0; k < 5; ++k) {
      const std::vector<double> x = final_of(v, k);
      const Moments m = moments(x);
      const Interval ci = tInterval95(x);
      csv << "," << fmt(m.mean) << "," << fmt(ci.lo) << "," << fmt(ci.hi);
      md << " " << cell(m.mean) << " [" << cell(ci.lo) << ", " << cell(ci.hi) << "] |";
    }
    md << "\n";
    std::vector<double> mean4;
    {
      Table t(eval_grid);
      t.add("s4", perRun(v, [&](const RunData& r) { return evalCurve(r, eval_grid, 3); }));
      for (const Moments& m : t.cols[0]) mean4.push_back(m.mean);
    }
    const std::uint64_t s50 = stepsToReach(eval_grid, mean4, 0.5), s80 = stepsToReach(eval_grid, mean4, 0.8);
    csv << "," << (s50 ? std::to_string(s50) : "not reached") << "," << (s80 ? std::to_string(s80) : "not reached");
    std::vector<double> walls;
    for (const RunData& r : v.runs)
      if (r.wall_seconds >= 0) walls.push_back(r.wall_seconds);
    const Moments wm = moments(walls);
    md2 << "| " << v.name << " | " << (s50 ? std::to_string(s50) : "not reached") << " | "
        << (s80 ? std::to_string(s80) : "not reached") << " | " << (wm.n ? fmt(wm.mean, 4) + " s" : "n/a") << " |\n";
    wall << v.name << "," << wm.n << "," << fmt(wm.mean) << "," << fmt(wm.n ? wm.std : kNaN) << "\n";
    md3 << "| " << v.name << " |";
    for (std::uint64_t m : sample_marks) {
      const std::vector<std::uint64_t> g{m};
      md3 << " ";
      for (int k = 0; k < 4; ++k) {
        std::vector<double> x;
        for (const RunData& r : v.runs) x.push_back(samplesCurve(r, g, k)[0]);
        const double mean = moments(x).mean;
        csv << "," << fmt(mean);
        md3 << (k ? "/" : "") << cell(mean, 4);
      }
      md3 << " |";
    }
    md3 << "\n";
    if (&v != reference && v.runs.size() >= 2 && reference->runs.size() >= 2) {
      const WelchResult w = welchTTest(final_of(*reference, 3), final_of(v, 3));
      csv << "," << fmt(w.t) << "," << fmt(w.df) << "," << fmt(w.p);
      md4 << "| " << v.name << " | " << cell(moments(final_of(*reference, 3)).mean) << " | "
          << cell(moments(final_of(v, 3)).mean) << " | " << cell(w.t) << " | " << cell(w.df) << " | " << cell(w.p, 4) << " |\n";
    } else {
      csv << ",,,";
      if (&v != reference) md4 << "| " << v.name << " | (fewer than 2 seeds) | | | | |\n";
    }
    csv << "\n";
  }
  md << md2.str() << md3.str() << md4.str();
  // Planner ablation: compare's plan-bench of each planner variant beside what it learned.
  const std::string plan_bench = results_dir + "/plan_bench.csv";
  if (fs::exists(plan_bench)) {
    md << "\nPlanner ablation: `skillseq plan-bench` of each variant's planner on the standard query set "
          "(its own task config; `plan_bench.csv`; times are wall clock on the machine that ran `compare`) "
          "beside the variant's final greedy stage-4 success and return (mean over seeds):\n\n"
       << "| variant | planner | plan success | median plan [ms] | p95 [ms] | median checks | stage 4 | mean return |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& f : readCsv(plan_bench)) {
      if (f.size() < 12) throw Error(plan_bench + ": expected 12 columns, got " + std::to_string(f.size()));
      const VariantRuns* v = findVariant(variants, f[0]);
      md << "| " << f[0] << " | " << f[1] << " | " << cell(toD(f[4], plan_bench)) << " | " << cell(toD(f[5], plan_bench), 3)
         << " | " << cell(toD(f[6], plan_bench), 3) << " | " << cell(toD(f[10], plan_bench), 6) << " | "
         << (v ? cell(moments(final_of(*v, 3)).mean) : "no runs") << " | "
         << (v ? cell(moments(final_of(*v, 4)).mean, 4) : "no runs") << " |\n";
    }
  }
  md << "\nCurves: each run is put on a common grid by sample-and-hold (the last value at or before x). "
        "Evaluations are labelled with the eval.every multiple whose crossing triggered them (they run at the end "
        "of that episode, at most one episode later) and the final one with the budget. Training curves use a grid "
        "of " << train_step << " steps. Figures and their data and gnuplot scripts: `figures/` (";
  for (std::size_t i = 0; i < figures.size(); ++i) md << (i ? ", " : "") << figures[i] << ".png";
  md << "). Wall times: `walltime.csv` (they vary between runs of the same experiment; nothing else here does).\n";

  const auto write = [](const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Error(path + ": write failed");
  };
  write(results_dir + "/summary.csv", csv.str());
  write(results_dir + "/summary.md", md.str());
  write(results_dir + "/walltime.csv", "variant,runs,wall_seconds_mean,wall_seconds_std\n" + wall.str());
  return used;
}

}  // namespace skillseq::bench
