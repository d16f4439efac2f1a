// aggregate: runs of a results directory -> curves, summary.md/.csv and the figure data.
#include "bench/report/aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bench/report/plots.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kReturnWindow = 20;  // training episodes in the moving window of the training curves
}  // namespace

// ---- run files --------------------------------------------------------------

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  return f;
}

std::vector<std::vector<std::string>> readCsv(const std::string& path, std::vector<std::string>* header_out = nullptr) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      if (header_out) *header_out = splitCsvLine(line);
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
  r.dir = dir;
  const std::string cfg = dir + "/config.yaml";
  try {
    const YAML::Node y = YAML::LoadFile(cfg);
    r.seed = y["run"]["seed"].as<std::uint64_t>();
    r.steps = y["run"]["steps"].as<std::uint64_t>();
    r.method = y["method"].as<std::string>();
    r.eval_every = y["eval"]["every"].as<std::uint64_t>();
    if (y["run"]["git_revision"]) r.git_revision = y["run"]["git_revision"].as<std::string>();
    if (y["run"]["git_dirty"]) r.git_dirty = y["run"]["git_dirty"].as<bool>();
    if (const YAML::Node in = y["run"]["inputs"]; in && in.IsMap())
      for (const auto& kv : in)
        r.inputs[kv.first.as<std::string>()] = {kv.second["fnv1a"].as<std::string>(), kv.second["path"].as<std::string>()};
    if (y["eval"]["episodes"]) r.eval_episodes = y["eval"]["episodes"].as<int>();
    if (y["eval"]["seed_base"]) r.eval_seed_base = y["eval"]["seed_base"].as<std::uint64_t>();
  } catch (const YAML::Exception& e) {
    throw Error(cfg + ": " + e.what());
  }
  const std::string eval_path = dir + "/eval.csv", ep_path = dir + "/episodes.csv", src_path = dir + "/sources.csv";
  if (fs::exists(eval_path)) {
    // env_steps, episode, success_1..K, mean_return, mean_steps: K from the header.
    std::vector<std::string> header;
    const auto rows = readCsv(eval_path, &header);
    while (2 + r.num_stages < static_cast<int>(header.size()) &&
           header[static_cast<std::size_t>(2 + r.num_stages)] == "success_" + std::to_string(r.num_stages + 1))
      ++r.num_stages;
    if (r.num_stages == 0) throw Error(eval_path + ": no success_1 column");
    const std::size_t stages = static_cast<std::size_t>(r.num_stages);
    for (const auto& f : rows) {
      if (f.size() < stages + 4) throw Error(eval_path + ": short row");
      RunData::Eval e{};
      e.env_steps = static_cast<std::uint64_t>(toD(f[0], eval_path));
      for (std::size_t k = 0; k < stages; ++k) e.success.push_back(toD(f[2 + k], eval_path));
      e.mean_return = toD(f[2 + stages], eval_path);
      r.evals.push_back(e);
    }
  }
  if (fs::exists(ep_path)) {
    // Columns by name (others may be added); the physics ones are optional (older runs).
    std::vector<std::string> header;
    const auto rows = readCsv(ep_path, &header);
    const auto column = [&](const std::string& name, bool required) -> int {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
      if (required) throw Error(ep_path + ": no column '" + name + "'");
      return -1;
    };
    const int c_steps = column("env_steps", true), c_ret = column("return", true), c_stage = column("stage", true);
    if (r.num_stages == 0)  // no eval.csv: the stages from episodes.csv's samples_K
      while (column("samples_" + std::to_string(r.num_stages + 1), false) >= 0) ++r.num_stages;
    std::vector<int> c_samples;
    for (int k = 0; k < r.num_stages; ++k) c_samples.push_back(column("samples_" + std::to_string(k + 1), true));
    const int c_msgs = column("solver_messages", false), c_div = column("diverged", false);
    r.has_physics_columns = c_msgs >= 0 && c_div >= 0;
    for (const auto& f : rows) {
      if (f.size() < header.size()) throw Error(ep_path + ": short row");
      RunData::Episode e{};
      e.env_steps = static_cast<std::uint64_t>(toD(f[static_cast<std::size_t>(c_steps)], ep_path));
      e.ret = toD(f[static_cast<std::size_t>(c_ret)], ep_path);
      for (const int c : c_samples) e.samples.push_back(toD(f[static_cast<std::size_t>(c)], ep_path));
      if (c_msgs >= 0) e.solver_messages = static_cast<int>(toD(f[static_cast<std::size_t>(c_msgs)], ep_path));
      if (c_div >= 0) e.diverged = toD(f[static_cast<std::size_t>(c_div)], ep_path) != 0.0;
      e.stage = static_cast<int>(toD(f[static_cast<std::size_t>(c_stage)], ep_path));
      e.theta_explored.assign(c_samples.size(), kNaN);
      r.episodes.push_back(e);
    }
  }
  // sources.csv (runs since it exists): one row per episode, in the same order.
  if (fs::exists(src_path)) {
    const auto rows = readCsv(src_path);
    if (rows.size() != r.episodes.size()) throw Error(src_path + ": row count differs from episodes.csv");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      // episode, env_steps, theta_explored_1..K, skill_explored_1..K
      const std::size_t stages = static_cast<std::size_t>(r.num_stages);
      if (rows[i].size() < 2 + 2 * stages) throw Error(src_path + ": short row");
      for (std::size_t k = 0; k < stages; ++k) r.episodes[i].theta_explored[k] = toD(rows[i][2 + k], src_path);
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
      held = what < run.num_stages ? run.evals[i].success[static_cast<std::size_t>(what)] : run.evals[i].mean_return;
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

// " stage 1 | stage 2 |..." for `stages` columns (each cell: prefix, number, " |").
std::string stageCells(int stages, const std::string& prefix) {
  std::string out;
  for (int k = 1; k <= stages; ++k) out += prefix + std::to_string(k) + " |";
  return out;
}

std::string repeatCell(const std::string& cell, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += cell;
  return out;
}

// "s1/s2/s3/s4".
std::string stageList(int stages) {
  std::string out;
  for (int k = 1; k <= stages; ++k) out += (k > 1 ? "/s" : "s") + std::to_string(k);
  return out;
}

}  // namespace

ResultsRuns readFinishedRuns(const std::string& results_dir) {
  const fs::path runs_dir = fs::path(results_dir) / "runs";
  if (!fs::is_directory(runs_dir)) throw Error(runs_dir.string() + ": no such directory (not a results directory)");
  ResultsRuns out;
  out.index = readExperimentIndex(results_dir);
  // Variants: the index's order, then any other directory under runs/ (sorted).
  std::vector<std::string> order;
  for (const auto& [n, m] : out.index.variants) order.push_back(n);
  std::vector<std::string> extra;
  for (const auto& d : fs::directory_iterator(runs_dir))
    if (d.is_directory() && std::find(order.begin(), order.end(), d.path().filename().string()) == order.end())
      extra.push_back(d.path().filename().string());
  std::sort(extra.begin(), extra.end());
  order.insert(order.end(), extra.begin(), extra.end());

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
        ++out.skipped;
        continue;
      }
      r.variant = name;
      const fs::path marker = sd.string() + ".done";
      r.wall_seconds = fs::exists(marker) ? readWall(marker.string()) : -1.0;
      v.method = r.method;
      v.runs.push_back(std::move(r));
    }
    std::sort(v.runs.begin(), v.runs.end(), [](const RunData& a, const RunData& b) { return a.seed < b.seed; });
    out.used += static_cast<int>(v.runs.size());
    if (!v.runs.empty()) out.variants.push_back(std::move(v));
  }
  if (out.variants.empty()) throw Error(results_dir + ": no finished runs");
  return out;
}

bool sameDesign(const VariantRuns& a, const VariantRuns& b) {
  if (a.runs.size() != b.runs.size()) return false;
  for (std::size_t i = 0; i < a.runs.size(); ++i)
    if (a.runs[i].seed != b.runs[i].seed || a.runs[i].eval_episodes != b.runs[i].eval_episodes ||
        a.runs[i].eval_seed_base != b.runs[i].eval_seed_base)
      return false;
  return true;
}

std::vector<double> finalValues(const VariantRuns& v, int what) {
  std::vector<double> x;
  for (const RunData& r : v.runs)
    x.push_back(what < r.num_stages ? r.evals.back().success[static_cast<std::size_t>(what)] : r.evals.back().mean_return);
  return x;
}

namespace {

std::string revisionOf(const RunData& r) {
  return r.git_revision.empty() ? std::string("(not recorded)") : r.git_revision + (r.git_dirty ? " (dirty tree)" : "");
}

std::string inputOf(const RunData& r, const std::string& role) {
  const auto it = r.inputs.find(role);
  return it == r.inputs.end() ? std::string("(not recorded)") : it->second.first;
}

std::string runName(const RunData& r) { return "runs/" + r.variant + "/seed" + std::to_string(r.seed); }

// The first provenance difference among the runs ("" if none): one revision,
// scene and URDF for all, one learner and task file per variant.
std::string mixedProvenance(const std::vector<VariantRuns>& variants) {
  std::string mixed;
  const RunData& first = variants.front().runs.front();
  for (const VariantRuns& v : variants)
    for (const RunData& r : v.runs) {
      if (!mixed.empty()) break;
      if (revisionOf(r) != revisionOf(first))
        mixed = "git revision: " + runName(first) + " " + revisionOf(first) + ", " + runName(r) + " " + revisionOf(r);
      for (const char* role : {"scene", "urdf"})
        if (mixed.empty() && inputOf(r, role) != inputOf(first, role))
          mixed = std::string(role) + " file: " + runName(first) + " " + inputOf(first, role) + ", " + runName(r) + " " +
                  inputOf(r, role);
      for (const char* role : {"learner", "task"})
        if (mixed.empty() && inputOf(r, role) != inputOf(v.runs.front(), role))
          mixed = std::string(role) + " file of variant " + v.name + ": " + runName(v.runs.front()) + " " +
                  inputOf(v.runs.front(), role) + ", " + runName(r) + " " + inputOf(r, role);
    }
  return mixed;
}

// Tests of `reference` against every other variant on final success of the last stage.
// Paired when both have the same training seeds and the same evaluation scenes
// (the pairs share the scene list and the seed's training-scene sequence):
// exact sign-flip permutation test on the per-seed differences. Otherwise
// Welch's t-test. Holm–Bonferroni over the family of these comparisons.
struct Comparison {
  const VariantRuns* v;
  bool paired{false};
  WelchResult welch;
  bool has_welch{false};
  TestResult flip, paired_t;
  bool has_paired_t{false};
  std::string test;  // "sign-flip", "welch" or "" (too few seeds)
  double p{kNaN};
  double holm{kNaN};
};

std::vector<Comparison> compareWithReference(const std::vector<VariantRuns>& variants, const VariantRuns& reference,
                                             int stage) {
  std::vector<Comparison> comparisons;
  for (const VariantRuns& v : variants) {
    if (&v == &reference) continue;
    Comparison c;
    c.v = &v;
    const std::vector<double> a = finalValues(reference, stage), b = finalValues(v, stage);
    if (a.size() >= 2 && b.size() >= 2) {
      c.welch = welchTTest(a, b);
      c.has_welch = true;
      c.test = "welch";
      c.p = c.welch.p;
    }
    if (sameDesign(reference, v) && !a.empty()) {
      c.paired = true;
      c.flip = signFlipTest(a, b);
      c.test = "sign-flip";
      c.p = c.flip.p;
      if (a.size() >= 2) {
        c.paired_t = pairedTTest(a, b);
        c.has_paired_t = true;
      }
    }
    comparisons.push_back(c);
  }
  std::vector<double> ps;
  for (const Comparison& c : comparisons)
    if (!c.test.empty()) ps.push_back(c.p);
  const std::vector<double> adjusted = holmAdjust(ps);
  std::size_t i = 0;
  for (Comparison& c : comparisons)
    if (!c.test.empty()) c.holm = adjusted[i++];
  return comparisons;
}

// Provenance: revisions and input hashes (FNV-1a 64 of the file bytes, from each run's config.yaml).
std::string provenanceSection(const std::vector<VariantRuns>& variants, const std::string& mixed,
                              const std::string& results_dir) {
  std::ostringstream md;
  std::map<std::string, int> revisions;
  for (const VariantRuns& v : variants)
    for (const RunData& r : v.runs) ++revisions[revisionOf(r)];
  md << "\nProvenance (each run's config.yaml): git revision";
  md << (revisions.size() > 1 ? "s " : " ");
  bool first = true;
  for (const auto& [rev, n] : revisions) {
    md << (first ? "" : ", ") << "`" << rev << "` (" << n << " run" << (n == 1 ? "" : "s") << ")";
    first = false;
  }
  md << ".";
  if (!mixed.empty()) md << " **Mixed runs (--allow-mixed): " << mixed << ".**";
  md << " Input files by FNV-1a 64 content hash (a cell lists every distinct hash among the variant's runs):\n\n"
     << "| variant | learner | task | scene | urdf |\n|---|---|---|---|---|\n";
  for (const VariantRuns& v : variants) {
    md << "| " << v.name << " |";
    for (const char* role : {"learner", "task", "scene", "urdf"}) {
      std::vector<std::string> hashes;
      for (const RunData& r : v.runs)
        if (std::find(hashes.begin(), hashes.end(), inputOf(r, role)) == hashes.end()) hashes.push_back(inputOf(r, role));
      md << " ";
      for (std::size_t i = 0; i < hashes.size(); ++i) md << (i ? ", " : "") << "`" << hashes[i] << "`";
      md << " |";
    }
    md << "\n";
  }
  const std::string sidecar = results_dir + "/plan_bench.csv.provenance";
  if (fs::exists(results_dir + "/plan_bench.csv"))
    md << "\n`plan_bench.csv` provenance: " << (fs::exists(sidecar) ? "`plan_bench.csv.provenance`" : "not recorded") << ".\n";
  return md.str();
}

// Planner ablation: compare's plan-bench of each planner variant beside what it learned ("" without one).
std::string plannerSection(const std::vector<VariantRuns>& variants, const std::string& results_dir, int S) {
  const std::string plan_bench = results_dir + "/plan_bench.csv";
  if (!fs::exists(plan_bench)) return "";
  const std::string last = std::to_string(S);
  std::ostringstream md;
  md << "\nPlanner ablation: `skillseq plan-bench` of each variant's planner on the standard query set "
        "(its own task config; `plan_bench.csv`; times are wall clock on the machine that ran `compare`) "
        "beside the variant's final greedy stage-" << last << " success and return (mean over seeds):\n\n"
     << "| variant | planner | plan success | median plan [ms] | p95 [ms] | median checks | stage " << last << " | mean return |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : readCsv(plan_bench)) {
    if (f.size() < 12) throw Error(plan_bench + ": expected 12 columns, got " + std::to_string(f.size()));
    const VariantRuns* v = findVariant(variants, f[0]);
    md << "| " << f[0] << " | " << f[1] << " | " << cell(toD(f[4], plan_bench)) << " | " << cell(toD(f[5], plan_bench), 3)
       << " | " << cell(toD(f[6], plan_bench), 3) << " | " << cell(toD(f[10], plan_bench), 6) << " | "
       << (v ? cell(moments(finalValues(*v, S - 1)).mean) : "no runs") << " | "
       << (v ? cell(moments(finalValues(*v, S)).mean, 4) : "no runs") << " |\n";
  }
  return md.str();
}

// The figures and their data (RESULTS/figures/): Fig. 4 (training and greedy
// return), Fig. 5 (per-stage greedy and training success), Fig. 6 and its
// source split (positive samples), Fig. 7 (under-sampling) and the planner
// ablation, per the experiment's figure roles. Returns their names.
std::vector<std::string> writeFigures(const std::string& results_dir, const ResultsRuns& loaded, int S,
                                      const std::vector<std::uint64_t>& eval_grid,
                                      const std::vector<std::uint64_t>& train_grid, bool plots) {
  const ExperimentIndex& index = loaded.index;
  const std::vector<VariantRuns>& variants = loaded.variants;
  const fs::path fig_dir = fs::path(results_dir) / "figures";
  fs::create_directories(fig_dir);
  const std::string fd = fig_dir.string();
  // Per-stage panels: 2 x 2 for four stages, up to 3 or 4 columns for more.
  const int cols = S <= 1 ? 1 : S <= 4 ? 2 : S <= 9 ? 3 : 4;
  const int rows = (S + cols - 1) / cols;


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
      e.add(v.name, perRun(v, [&](const RunData& r) { return evalCurve(r, eval_grid, S); }));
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
    std::vector<PlotPanel> panels(static_cast<std::size_t>(S));
    for (int k = 0; k < S; ++k) {
      panels[static_cast<std::size_t>(k)] = {"Stage " + std::to_string(k + 1) + " success", "success rate", {}, 0.0, 1.05, 0.0, 1.0};
      for (const VariantRuns* v : vs) {
        t.add(v->name + "_s" + std::to_string(k + 1), perRun(*v, [&](const RunData& r) { return curve(r, k); }));
        panels[static_cast<std::size_t>(k)].series.push_back(
            {v->name, t.meanCol(t.names.size() - 1), t.meanCol(t.names.size() - 1) + 1});
      }
    }
    t.write(fd + "/" + name + ".csv");
    writePlotScript(fd, {name, name + ".csv", title, "environment steps", rows, cols, panels});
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
      std::vector<PlotPanel> panels(static_cast<std::size_t>(S));
      for (int k = 0; k < S; ++k) {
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
                           "environment steps", rows, cols, panels});
      figures.push_back("fig6");
      // The same samples split by where their theta came from (runs with sources.csv).
      const auto has_sources = [](const VariantRuns* v) {
        for (const RunData& r : v->runs)
          if (r.episodes.empty() || std::isnan(r.episodes.front().theta_explored[0])) return false;
        return true;
      };
      if (std::all_of(vs.begin(), vs.end(), has_sources)) {
        Table ts(train_grid);
        std::vector<PlotPanel> split(static_cast<std::size_t>(S));
        for (int k = 0; k < S; ++k) {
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
                             "environment steps", rows, cols, split});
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
  if (plots)
    for (const auto& f : figures) runGnuplot(fd, f);
  return figures;
}

}  // namespace

void requireStages(const ResultsRuns& runs, int stages, const std::string& dir, const std::string& why) {
  for (const VariantRuns& v : runs.variants)
    for (const RunData& r : v.runs)
      if (r.num_stages != stages)
        throw Error(dir + ": runs/" + r.variant + "/seed" + std::to_string(r.seed) + " has " +
                    std::to_string(r.num_stages) + " stages, expected " + std::to_string(stages) + ": " + why);
}

int aggregate(const std::string& results_dir, const AggregateOptions& options, ResultsRuns* runs) {
  ResultsRuns loaded = readFinishedRuns(results_dir);
  const ExperimentIndex& index = loaded.index;
  std::vector<VariantRuns>& variants = loaded.variants;
  const int used = loaded.used, skipped = loaded.skipped;
  // One task's stage count per results directory (aggregate tasks separately).
  const int S = variants.front().runs.front().num_stages;
  for (const VariantRuns& v : variants)
    for (const RunData& r : v.runs)
      if (r.num_stages != S)
        throw Error(results_dir + ": runs/" + r.variant + "/seed" + std::to_string(r.seed) + " has " +
                    std::to_string(r.num_stages) + " stages, runs/" + variants.front().runs.front().variant + "/seed" +
                    std::to_string(variants.front().runs.front().seed) + " " + std::to_string(S) +
                    "; aggregate the runs of one task at a time");
  const std::string last = std::to_string(S);  // the last stage's number, in texts
  std::uint64_t budget = index.steps, every = 0;
  for (const VariantRuns& v : variants)
    for (const RunData& r : v.runs) {
      budget = std::max(budget, r.steps);
      if (every == 0) every = r.eval_every;
    }

  // Provenance: one revision and one scene and URDF for all runs, one learner
  // and task file per variant, unless --allow-mixed.
  const std::string mixed = mixedProvenance(variants);
  if (!mixed.empty() && !options.allow_mixed)
    throw Error(results_dir + ": the runs differ in their " + mixed +
                "; aggregate runs of one revision and one set of inputs (rerun the stale ones with "
                "`compare --rerun-stale`), or pass --allow-mixed to aggregate them anyway");
  if (skipped) std::fprintf(stderr, "aggregate: %d unfinished run(s) left out\n", skipped);

  // Grids. Evaluations: eval.every multiples and the budget. Training curves:
  // 100 intervals of the budget (rounded to 10 steps).
  const std::vector<std::uint64_t> eval_grid = multiplesGrid(every, budget, false);
  const std::uint64_t train_step = std::max<std::uint64_t>(10, (budget / 100 + 9) / 10 * 10);
  const std::vector<std::uint64_t> train_grid = multiplesGrid(train_step, budget, true);
  const std::vector<std::string> figures = writeFigures(results_dir, loaded, S, eval_grid, train_grid, options.plots);

  // ---- summary -------------------------------------------------------------
  std::vector<std::uint64_t> sample_marks{2000, 5000, 10000};
  if (std::find(sample_marks.begin(), sample_marks.end(), budget) == sample_marks.end()) sample_marks.push_back(budget);
  const VariantRuns* reference = findVariant(variants, "improved");
  if (!reference) reference = &variants.front();
  const auto final_of = finalValues;
  const BootstrapOptions boot;  // B = 10 000, 95 %, fixed seed (stated in summary.md)
  char boot_seed[32];
  std::snprintf(boot_seed, sizeof boot_seed, "0x%016llx", static_cast<unsigned long long>(boot.seed));
  const auto interval = [](const Interval& i, int prec = 3) { return "[" + cell(i.lo, prec) + ", " + cell(i.hi, prec) + "]"; };

  std::ostringstream csv, md, wall;
  csv << "variant,method,seeds";
  for (int k = 1; k <= S; ++k)
    csv << ",success_" << k << ",success_" << k << "_ci_lo,success_" << k << "_ci_hi,success_" << k << "_t_lo,success_"
        << k << "_t_hi,success_" << k << "_pooled_k,success_" << k << "_pooled_n,success_" << k << "_wilson_lo,success_"
        << k << "_wilson_hi";
  csv << ",mean_return,mean_return_ci_lo,mean_return_ci_hi,mean_return_t_lo,mean_return_t_hi,steps_to_50,steps_to_80";
  for (std::uint64_t m : sample_marks)
    for (int k = 1; k <= S; ++k) csv << ",samples_" << k << "_at_" << m;
  csv << ",welch_t_vs_" << reference->name << ",welch_df,welch_p,paired,paired_n,paired_mean_diff,signflip_p,paired_t,"
      << "paired_t_p,test,test_p,holm_p,holm_m,train_episodes,solver_message_episodes,solver_messages,diverged_episodes,"
      << "seed_list";
  for (int k = 1; k <= S; ++k) csv << ",success_" << k << "_per_seed";
  csv << "\n";

  md << "# Summary: " << results_dir << "\n\n"
     << used << " finished runs; budget " << budget << " environment steps; evaluation every " << every
     << " steps (greedy policy on fixed scenes).\n\n"
     << "Final per-stage success (last evaluation): the mean over training seeds (the unit is one seed's success "
        "rate on its evaluation scenes) with a 95 % percentile bootstrap interval over seeds (B = "
     << boot.resamples << " resamples of the seeds with replacement, quantiles by linear interpolation, "
     << "skillseq::Rng seeded " << boot_seed << "; it stays inside [0, 1] for rates; n = 1 gives the value alone). "
     << "With few seeds the percentile bootstrap is too narrow (about 85 % coverage at 5 seeds), so summary.csv also "
        "has the t-interval over seeds, mean ± t(0.975, n−1)·s/√n, clipped to [0, 1] for rates "
        "(`success_K_t_lo/hi`).\n\n"
     << "| variant | method | seeds |" << stageCells(S, " stage ") << " mean return |\n"
     << "|---|---|---|" << repeatCell("---|", S) << "---|\n";
  std::ostringstream md_pool, md2, md3, md4, md_phys;
  md_phys << "\nPhysics warnings during training (episodes.csv `solver_messages`: ODE solver messages such as "
             "Dantzig's LCP errors, counted per episode; `diverged`: NaN, runaway speed or more than "
             "physics.max_solver_messages messages, which ends the episode). Greedy evaluations are not included.\n\n"
          << "| variant | training episodes | episodes with solver messages | solver messages | diverged episodes |\n"
          << "|---|---|---|---|---|\n";
  md_pool << "\nPooled per-episode success of the final evaluation: k successes of N = seeds × scenes episodes with a "
             "95 % Wilson score interval (always inside [0, 1]). It treats every episode as independent and so ignores "
             "the spread between seeds; read it as per-episode, not as a between-seed interval.\n\n"
          << "| variant | N |" << stageCells(S, " stage ") << "\n|---|---|" << repeatCell("---|", S) << "\n";
  md2 << "\nEnvironment steps until the mean (over seeds) stage-" << last
      << " success of the evaluation curve first reaches a threshold:\n\n"
      << "| variant | 50 % | 80 % | wall time per run (mean) |\n|---|---|---|---|\n";
  md3 << "\nCumulative positive samples per stage, " << stageList(S) << ", mean over seeds (\"beyond budget\": the mark is past "
         "the runs' step budget; the last column is the budget):\n\n| variant |";
  for (std::uint64_t m : sample_marks) md3 << " at " << m << " |";
  md3 << "\n|---|";
  for (std::size_t i = 0; i < sample_marks.size(); ++i) md3 << "---|";
  md3 << "\n";

  const std::vector<Comparison> comparisons = compareWithReference(variants, *reference, S - 1);
  int holm_m = 0;
  for (const Comparison& c : comparisons) holm_m += c.test.empty() ? 0 : 1;
  md4 << "\nTests of `" << reference->name << "` against each other variant on final stage-" << last
      << " success (two-sided). "
      << "Where both variants ran the same training seeds on the same evaluation scenes the comparison is paired by seed: "
         "an exact sign-flip permutation test on the per-seed differences (all 2^n sign patterns; with n seeds the "
         "smallest possible p is 2/2^n), with the paired t-test beside it. Otherwise Welch's unequal-variance t-test. "
         "The test marked in the `test` column is the one corrected: Holm–Bonferroni over the m = "
      << holm_m << " comparison(s) of this table (reject at 5 % when the Holm p ≤ 0.05). Welch is shown for every pair.\n\n"
      << "| variant | mean " << reference->name << " | mean other | Δ (paired mean) | test | p | Holm p (m = " << holm_m
      << ") | paired t (df), p | Welch t (df), p |\n|---|---|---|---|---|---|---|---|---|\n";

  for (const VariantRuns& v : variants) {
    csv << v.name << "," << v.method << "," << v.runs.size();
    md << "| " << v.name << " | " << v.method << " | " << v.runs.size() << " |";
    md_pool << "| " << v.name << " |";
    std::uint64_t pooled_n_shown = 0;
    std::ostringstream pool_cells;
    for (int k = 0; k <= S; ++k) {  // the stages, then the mean return
      const std::vector<double> x = final_of(v, k);
      const Moments m = moments(x);
      const Interval ci = bootstrapMeanCi(x, boot);
      const Interval ti = k < S ? clipped(tInterval95(x), 0.0, 1.0) : tInterval95(x);
      csv << "," << fmt(m.mean) << "," << fmt(ci.lo) << "," << fmt(ci.hi) << "," << fmt(ti.lo) << "," << fmt(ti.hi);
      md << " " << cell(m.mean) << " " << interval(ci) << " |";
      if (k < S) {
        std::uint64_t kk = 0, nn = 0;
        for (const RunData& r : v.runs) {
          const auto scenes = static_cast<std::uint64_t>(std::max(0, r.eval_episodes));
          kk += static_cast<std::uint64_t>(std::llround(r.evals.back().success[static_cast<std::size_t>(k)] * scenes));
          nn += scenes;
        }
        const Interval w = wilsonInterval(std::min(kk, nn), nn);
        csv << "," << kk << "," << nn << "," << fmt(w.lo) << "," << fmt(w.hi);
        pool_cells << " " << kk << "/" << nn << " " << interval(w) << " |";
        pooled_n_shown = nn;
      }
    }
    md << "\n";
    md_pool << " " << pooled_n_shown << " |" << pool_cells.str() << "\n";
    std::vector<double> mean4;
    {
      Table t(eval_grid);
      t.add("s" + last, perRun(v, [&](const RunData& r) { return evalCurve(r, eval_grid, S - 1); }));
      for (const Moments& m : t.cols[0]) mean4.push_back(m.mean);
    }
    const std::uint64_t s50 = stepsToReach(eval_grid, mean4, 0.5), s80 = stepsToReach(eval_grid, mean4, 0.8);
    csv << "," << (s50 ? std::to_string(s50) : "not reached") << "," << (s80 ? std::to_string(s80) : "not reached");
    std::vector<double> walls;
    for (const RunData& r : v.runs)
      if (r.wall_seconds >= 0) walls.push_back(r.wall_seconds);
    const Moments wm = moments(walls);
    md2 << "| " << v.name << " | " << (s50 ? std::to_string(s50) : "not reached") << " | "
        << (s80 ? std::to_string(s80) : "not reached") << " | " << (wm.n ? fmt(wm.mean, 4) + " s" : "not recorded") << " |\n";
    wall << v.name << "," << wm.n << "," << fmt(wm.mean) << "," << fmt(wm.n ? wm.std : kNaN) << "\n";
    md3 << "| " << v.name << " |";
    for (std::uint64_t m : sample_marks) {
      const std::vector<std::uint64_t> g{m};
      std::string text;
      bool any = false;
      for (int k = 0; k < S; ++k) {
        std::vector<double> x;
        for (const RunData& r : v.runs) x.push_back(samplesCurve(r, g, k)[0]);
        const double mean = moments(x).mean;
        any = any || !std::isnan(mean);
        csv << "," << fmt(mean);
        text += (k ? "/" : "") + (std::isnan(mean) ? std::string("–") : fmt(mean, 4));
      }
      md3 << " " << (any ? text : "beyond budget") << " |";
    }
    md3 << "\n";
    const Comparison* c = nullptr;
    for (const Comparison& x : comparisons)
      if (x.v == &v) c = &x;
    if (c) {
      if (c->has_welch) csv << "," << fmt(c->welch.t) << "," << fmt(c->welch.df) << "," << fmt(c->welch.p);
      else csv << ",,,";
      if (c->paired)
        csv << ",yes," << c->flip.n << "," << fmt(c->flip.statistic) << "," << fmt(c->flip.p) << ","
            << (c->has_paired_t ? fmt(c->paired_t.statistic) + "," + fmt(c->paired_t.p) : std::string(","));
      else csv << ",no,,,,,";
      csv << "," << c->test << "," << fmt(c->p) << "," << fmt(c->holm) << "," << holm_m;
      md4 << "| " << v.name << " | " << cell(moments(final_of(*reference, S - 1)).mean) << " | "
          << cell(moments(final_of(v, S - 1)).mean) << " | " << (c->paired ? cell(c->flip.statistic) : std::string("unpaired"))
          << " | " << (c->test.empty() ? std::string("none (fewer than 2 seeds)") : c->test) << " | "
          << (c->test.empty() ? std::string("–") : cell(c->p, 4)) << " | "
          << (c->test.empty() ? std::string("–") : cell(c->holm, 4)) << " | "
          << (c->has_paired_t ? cell(c->paired_t.statistic) + " (" + cell(c->paired_t.df) + "), " + cell(c->paired_t.p, 4)
                              : std::string("–"))
          << " | "
          << (c->has_welch ? cell(c->welch.t) + " (" + cell(c->welch.df) + "), " + cell(c->welch.p, 4) : std::string("–"))
          << " |\n";
    } else {
      csv << ",,,,,,,,,,,,,";
    }
    {
      std::uint64_t eps = 0, with = 0, msgs = 0, div = 0;
      bool recorded = true;
      for (const RunData& r : v.runs) {
        recorded = recorded && r.has_physics_columns;
        for (const RunData::Episode& e : r.episodes) {
          ++eps;
          with += e.solver_messages > 0 ? 1 : 0;
          msgs += static_cast<std::uint64_t>(std::max(0, e.solver_messages));
          div += e.diverged ? 1 : 0;
        }
      }
      if (recorded) {
        csv << "," << eps << "," << with << "," << msgs << "," << div;
        char frac[32];
        std::snprintf(frac, sizeof frac, "%.2f %%", eps ? 100.0 * static_cast<double>(div) / static_cast<double>(eps) : 0.0);
        md_phys << "| " << v.name << " | " << eps << " | " << with << " | " << msgs << " | " << div << " (" << frac
                << ") |\n";
      } else {
        csv << "," << eps << ",,,";
        md_phys << "| " << v.name << " | " << eps << " | not recorded (older runs) | | |\n";
      }
    }
    // Every seed's value, in seed order (';'-separated), not only the summaries.
    {
      std::string list;
      for (const RunData& r : v.runs) list += (list.empty() ? "" : ";") + std::to_string(r.seed);
      csv << "," << list;
      for (int k = 0; k < S; ++k) {
        std::string values;
        for (double x : final_of(v, k)) values += (values.empty() ? "" : ";") + fmt(x);
        csv << "," << values;
      }
    }
    csv << "\n";
  }
  md << md_pool.str() << md2.str() << md3.str() << md4.str() << md_phys.str();
  md << provenanceSection(variants, mixed, results_dir);
  md << plannerSection(variants, results_dir, S);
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
  if (runs) *runs = std::move(loaded);
  return used;
}

}  // namespace skillseq::bench
