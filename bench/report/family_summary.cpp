// The family summary: per task and method, final success, steps to 50/80 %, samples, stops, claims 1 and 2.
#include "bench/report/family_summary.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bench/report/aggregate.h"
#include "bench/report/plots.h"
#include "bench/report/report_text.h"
#include "bench/report/statistics.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kIndexFile = "family.txt";

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// One variant on one task, from its finished runs.
struct Cell {
  int seeds{0};
  std::vector<std::uint64_t> seed_list;
  std::vector<double> final_success;  ///< Per seed: the last stage's greedy success.
  double mean{kNaN};
  Interval ci{kNaN, kNaN};
  std::uint64_t to50{0}, to80{0};  ///< Steps where the seed-mean curve first reaches it; 0: never.
  std::vector<double> samples;     ///< Per stage: mean final positive samples.
  std::vector<std::vector<double>> samples_per_seed;  ///< [seed][stage]
  std::vector<double> stop_share;  ///< [k]: share of final-evaluation scenes whose furthest stage is k (0..S).
};

// The furthest stage of every scene of the run's last evaluation (eval_scenes.csv).
std::vector<int> finalSceneStages(const std::string& run_dir) {
  std::ifstream in(run_dir + "/eval_scenes.csv");
  std::string line;
  std::vector<std::pair<std::uint64_t, int>> rows;
  std::getline(in, line);  // header: env_steps,episode,scene_seed,stage,return,steps
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() < 4) continue;
    rows.emplace_back(std::stoull(cells[0]), std::stoi(cells[3]));
  }
  std::vector<int> out;
  if (rows.empty()) return out;
  const std::uint64_t last = rows.back().first;
  for (const auto& [steps, stage] : rows)
    if (steps == last) out.push_back(stage);
  return out;
}

Cell cellOf(const VariantRuns& v, int stages) {
  Cell c;
  c.seeds = static_cast<int>(v.runs.size());
  if (c.seeds == 0) return c;
  for (const RunData& r : v.runs) c.seed_list.push_back(r.seed);
  c.final_success = finalValues(v, stages - 1);
  c.mean = moments(c.final_success).mean;
  c.ci = clipped(tInterval95(c.final_success), 0.0, 1.0);
  // The nominal evaluation grid of the first run (the runs share the config).
  const RunData& first = v.runs.front();
  std::vector<std::uint64_t> grid;
  for (std::uint64_t s = first.eval_every; first.eval_every > 0 && s < first.steps; s += first.eval_every) grid.push_back(s);
  grid.push_back(first.steps);
  std::vector<double> mean(grid.size(), 0.0);
  for (const RunData& r : v.runs) {
    const std::vector<double> curve = evalCurve(r, grid, stages - 1);
    for (std::size_t g = 0; g < grid.size(); ++g) mean[g] += (std::isnan(curve[g]) ? 0.0 : curve[g]) / c.seeds;
  }
  c.to50 = stepsToReach(grid, mean, 0.5);
  c.to80 = stepsToReach(grid, mean, 0.8);
  c.samples.assign(static_cast<std::size_t>(stages), 0.0);
  c.stop_share.assign(static_cast<std::size_t>(stages) + 1, 0.0);
  std::size_t scenes = 0;
  for (const RunData& r : v.runs) {
    std::vector<double> s(static_cast<std::size_t>(stages), 0.0);
    if (!r.episodes.empty()) s = r.episodes.back().samples;
    c.samples_per_seed.push_back(s);
    for (int k = 0; k < stages; ++k) c.samples[static_cast<std::size_t>(k)] += s[static_cast<std::size_t>(k)] / c.seeds;
    for (const int st : finalSceneStages(r.dir)) {
      c.stop_share[static_cast<std::size_t>(std::clamp(st, 0, stages))] += 1.0;
      ++scenes;
    }
  }
  for (double& x : c.stop_share) x = scenes > 0 ? x / static_cast<double>(scenes) : kNaN;
  return c;
}

std::string rate(double mean, Interval ci) {
  if (std::isnan(mean)) return "no runs";
  char b[64];
  std::snprintf(b, sizeof b, "%.2f [%.2f, %.2f]", mean, ci.lo, ci.hi);
  return b;
}

std::string steps(std::uint64_t s) { return s == 0 ? "-" : std::to_string(s); }

// Per-seed differences a - b over the seeds both have (paired by seed).
struct Paired {
  int n{0};
  double mean{kNaN};
  Interval ci{kNaN, kNaN};
};
Paired pairedBySeed(const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b) {
  std::vector<double> d;
  for (const auto& [seed, x] : a)
    if (b.count(seed)) d.push_back(x - b.at(seed));
  Paired p;
  p.n = static_cast<int>(d.size());
  if (p.n == 0) return p;
  p.mean = moments(d).mean;
  p.ci = tInterval95(d);
  return p;
}

std::string paired(const Paired& p, int digits) {
  if (p.n == 0) return "n/a";
  if (p.n == 1) {  // one pair has no interval
    char b[48];
    std::snprintf(b, sizeof b, "%+.*f, n 1", digits, p.mean);
    return b;
  }
  char b[96];
  std::snprintf(b, sizeof b, "%+.*f [%+.*f, %+.*f], n %d", digits, p.mean, digits, p.ci.lo, digits, p.ci.hi, p.n);
  return b;
}

}  // namespace

void writeFamilyIndex(const std::string& dir, const FamilyIndex& index) {
  fs::create_directories(dir);
  std::string t = "# skillseq family index (tasks, variants and claims roles for `skillseq aggregate`)\n";
  t += "steps_per_plan_skill " + std::to_string(index.steps_per_plan_skill) + "\n";
  for (const FamilyTask& k : index.tasks)
    t += "task " + k.name + " " + std::to_string(k.plan_length) + " " + std::to_string(k.steps) + " " +
         join(k.stages, ",") + "\n";
  t += "variants " + join(index.variants, " ") + "\n";
  if (!index.method.empty()) t += "method " + index.method + "\n";
  if (!index.traditional.empty()) t += "traditional " + index.traditional + "\n";
  if (!index.baselines.empty()) t += "baselines " + join(index.baselines, " ") + "\n";
  writeText(dir + "/" + kIndexFile, t);
}

bool isFamilyDir(const std::string& dir) { return fs::is_regular_file(fs::path(dir) / kIndexFile); }

FamilyIndex readFamilyIndex(const std::string& dir) {
  const std::string path = dir + "/" + kIndexFile;
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open (not a family results directory)");
  FamilyIndex index;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string kind;
    ss >> kind;
    std::vector<std::string> words;
    for (std::string w; ss >> w;) words.push_back(w);
    const auto bad = [&] { throw Error(path + ":" + std::to_string(n) + ": malformed line '" + line + "'"); };
    if (kind == "steps_per_plan_skill") {
      if (words.size() != 1) bad();
      index.steps_per_plan_skill = std::stoull(words[0]);
    } else if (kind == "task") {
      if (words.size() != 4) bad();
      FamilyTask t{words[0], std::stoi(words[1]), std::stoull(words[2]), {}};
      std::stringstream st(words[3]);
      for (std::string s; std::getline(st, s, ',');) t.stages.push_back(s);
      index.tasks.push_back(t);
    } else if (kind == "variants") {
      index.variants = words;
    } else if (kind == "method" && words.size() == 1) {
      index.method = words[0];
    } else if (kind == "traditional" && words.size() == 1) {
      index.traditional = words[0];
    } else if (kind == "baselines") {
      index.baselines = words;
    } else {
      bad();
    }
  }
  if (index.tasks.empty()) throw Error(path + ": lists no task");
  return index;
}

int summarizeFamily(const std::string& dir, bool plots) {
  const FamilyIndex index = readFamilyIndex(dir);
  const std::vector<std::string>& variants = index.variants;
  // cells[task][variant]
  std::vector<std::map<std::string, Cell>> cells(index.tasks.size());
  int used = 0;
  for (std::size_t t = 0; t < index.tasks.size(); ++t) {
    const FamilyTask& task = index.tasks[t];
    const std::string tdir = dir + "/" + task.name;
    if (!fs::is_directory(fs::path(tdir) / "runs")) continue;
    ResultsRuns runs;
    try {
      runs = readFinishedRuns(tdir);
    } catch (const Error&) {
      continue;  // no finished run yet
    }
    const int stages = static_cast<int>(task.stages.size());
    requireStages(runs, stages, tdir, "the family index lists " + std::to_string(stages) + " stages for " + task.name);
    used += runs.used;
    for (const VariantRuns& v : runs.variants) cells[t][v.name] = cellOf(v, stages);
  }

  std::string md = "# Family benchmark: " + std::to_string(index.tasks.size()) + " tasks\n\n";
  if (index.steps_per_plan_skill > 0)
    md += "Budget rule: " + std::to_string(index.steps_per_plan_skill) +
          " env steps per skill of the expert's sequence. ";
  md += "Final-stage greedy success at the last evaluation: the mean over training seeds, its 95 % t-interval, "
        "(the number of seeds). Read from " +
        std::to_string(used) + " finished runs (TASK/runs/ beside this file).\n\n";

  // Final success table.
  md += "| task | skills | steps |";
  for (const auto& v : variants) md += " " + v + " |";
  md += "\n|---|---|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) md += "---|";
  md += "\n";
  std::map<std::string, std::vector<double>> task_means;  // per variant, over tasks with runs
  for (std::size_t t = 0; t < index.tasks.size(); ++t) {
    const FamilyTask& task = index.tasks[t];
    md += "| " + task.name + " | " + std::to_string(task.plan_length) + " | " + std::to_string(task.steps) + " |";
    for (const auto& v : variants) {
      const auto it = cells[t].find(v);
      if (it == cells[t].end()) {
        md += " no runs |";
        continue;
      }
      // One seed has no interval.
      char one[32];
      std::snprintf(one, sizeof one, "%.2f", it->second.mean);
      md += " " + (it->second.seeds < 2 ? std::string(one) : rate(it->second.mean, it->second.ci)) + " (" +
            std::to_string(it->second.seeds) + ") |";
      task_means[v].push_back(it->second.mean);
    }
    md += "\n";
  }
  md += "| **family mean** | | |";
  for (const auto& v : variants) {
    const std::vector<double>& m = task_means[v];
    if (m.empty()) {
      md += " no runs |";
      continue;
    }
    const int good = static_cast<int>(std::count_if(m.begin(), m.end(), [](double x) { return x >= 0.8; }));
    char b[96];
    std::snprintf(b, sizeof b, " %.3f (%d/%zu tasks >= 0.80) |", moments(m).mean, good, m.size());
    md += b;
  }
  md += "\n\n";

  // Steps to 50 % / 80 %.
  md += "## Env steps to 50 % / 80 % final-stage success (seed-mean curve; - : not reached)\n\n| task |";
  for (const auto& v : variants) md += " " + v + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) md += "---|";
  md += "\n";
  for (std::size_t t = 0; t < index.tasks.size(); ++t) {
    md += "| " + index.tasks[t].name + " |";
    for (const auto& v : variants) {
      const auto it = cells[t].find(v);
      md += it == cells[t].end() ? " no runs |" : " " + steps(it->second.to50) + " / " + steps(it->second.to80) + " |";
    }
    md += "\n";
  }

  // Where each method stops.
  md += "\n## Where each method stops (final evaluation, every seed's scenes)\n\n"
        "The stage most failing scenes do not reach (the first they miss), and the share of all scenes that "
        "stop before it; `done` when every scene reaches the last stage.\n\n| task |";
  for (const auto& v : variants) md += " " + v + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) md += "---|";
  md += "\n";
  for (std::size_t t = 0; t < index.tasks.size(); ++t) {
    const FamilyTask& task = index.tasks[t];
    const int stages = static_cast<int>(task.stages.size());
    md += "| " + task.name + " |";
    for (const auto& v : variants) {
      const auto it = cells[t].find(v);
      if (it == cells[t].end() || it->second.stop_share.empty() || std::isnan(it->second.stop_share[0])) {
        md += " no runs |";
        continue;
      }
      const std::vector<double>& share = it->second.stop_share;
      int worst = -1;
      for (int k = 0; k < stages; ++k)
        if (share[static_cast<std::size_t>(k)] > 0 && (worst < 0 || share[static_cast<std::size_t>(k)] > share[static_cast<std::size_t>(worst)]))
          worst = k;
      if (worst < 0) {
        md += " done |";
        continue;
      }
      char b[160];
      std::snprintf(b, sizeof b, " %s: %.2f |", task.stages[static_cast<std::size_t>(worst)].c_str(),
                    share[static_cast<std::size_t>(worst)]);
      md += b;
    }
    md += "\n";
  }

  // Claims 1 and 2 per task, exploratory.
  int same1 = 0, n1 = 0, same2 = 0, n2 = 0;
  if (!index.method.empty()) {
    md += "\n## The paper's claims 1 and 2 per task (exploratory: effect and 95 % t-interval over paired seeds, no verdict)\n\n"
          "Claim 1: " + index.method + "'s final-stage success minus the best of " + join(index.baselines, ", ") +
          " at each seed. Claim 2: " + index.method + "'s positive samples in stages 2 to the last, minus " +
          (index.traditional.empty() ? std::string("(no traditional variant)") : index.traditional) + "'s.\n\n"
          "| task | claim 1 | claim 2 |\n|---|---|---|\n";
    for (std::size_t t = 0; t < index.tasks.size(); ++t) {
      const FamilyTask& task = index.tasks[t];
      const auto get = [&](const std::string& v) -> const Cell* {
        const auto it = cells[t].find(v);
        return it == cells[t].end() ? nullptr : &it->second;
      };
      const Cell* m = get(index.method);
      Paired c1, c2;
      if (m && !index.baselines.empty()) {
        std::map<std::uint64_t, double> a, best;
        for (int i = 0; i < m->seeds; ++i) a[m->seed_list[i]] = m->final_success[i];
        bool all = true;
        for (const auto& b : index.baselines) {
          const Cell* bc = get(b);
          if (!bc) {
            all = false;
            break;
          }
          for (int i = 0; i < bc->seeds; ++i) {
            const auto s = bc->seed_list[i];
            best[s] = best.count(s) ? std::max(best[s], bc->final_success[i]) : bc->final_success[i];
          }
        }
        if (all) c1 = pairedBySeed(a, best);
      }
      const Cell* tr = index.traditional.empty() ? nullptr : get(index.traditional);
      if (m && tr && task.stages.size() >= 2) {
        const auto positives = [](const Cell& c) {
          std::map<std::uint64_t, double> out;
          for (int i = 0; i < c.seeds; ++i) {
            double sum = 0.0;
            for (std::size_t k = 1; k < c.samples_per_seed[i].size(); ++k) sum += c.samples_per_seed[i][k];
            out[c.seed_list[i]] = sum;
          }
          return out;
        };
        c2 = pairedBySeed(positives(*m), positives(*tr));
      }
      if (c1.n > 0) {
        ++n1;
        same1 += c1.mean > 0;
      }
      if (c2.n > 0) {
        ++n2;
        same2 += c2.mean > 0;
      }
      md += "| " + task.name + " | " + paired(c1, 3) + " | " + paired(c2, 0) + " |\n";
    }
    md += "\nThe paper's direction (method ahead): claim 1 on " + std::to_string(same1) + " of " + std::to_string(n1) +
          " tasks, claim 2 on " + std::to_string(same2) + " of " + std::to_string(n2) + ".\n";
  }

  // CSV: one row per task and variant.
  std::string csv = "task,plan_length,steps,variant,seeds,seed_list,final_success,final_success_t_lo,final_success_t_hi,"
                    "final_success_per_seed,steps_to_50,steps_to_80,samples_per_stage,stop_share_per_stage\n";
  for (std::size_t t = 0; t < index.tasks.size(); ++t)
    for (const auto& v : variants) {
      const auto it = cells[t].find(v);
      if (it == cells[t].end()) continue;
      const Cell& c = it->second;
      std::vector<std::string> seeds, per_seed, samples, stops;
      for (auto s : c.seed_list) seeds.push_back(std::to_string(s));
      for (double x : c.final_success) per_seed.push_back(formatG(x, 10));
      for (double x : c.samples) samples.push_back(formatG(x, 10));
      for (double x : c.stop_share) stops.push_back(formatG(x, 10));
      csv += index.tasks[t].name + "," + std::to_string(index.tasks[t].plan_length) + "," +
             std::to_string(index.tasks[t].steps) + "," + csvCell(v) + "," + std::to_string(c.seeds) + "," +
             join(seeds, ";") + "," + formatG(c.mean, 10) + "," + formatG(c.ci.lo, 10) + "," + formatG(c.ci.hi, 10) +
             "," + join(per_seed, ";") + "," + std::to_string(c.to50) + "," + std::to_string(c.to80) + "," +
             join(samples, ";") + "," + join(stops, ";") + "\n";
    }

  // Figure: final success against the expert's sequence length, per variant:
  // the mean over the tasks of that length, band +-1 std over them.
  std::set<int> lengths;
  for (const FamilyTask& t : index.tasks) lengths.insert(t.plan_length);
  const std::string fig_dir = dir + "/figures";
  fs::create_directories(fig_dir);
  std::string dat = "plan_length";
  for (const auto& v : variants) dat += "," + v + "_mean," + v + "_std";
  dat += "\n";
  for (const int len : lengths) {
    dat += std::to_string(len);
    for (const auto& v : variants) {
      std::vector<double> m;
      for (std::size_t t = 0; t < index.tasks.size(); ++t)
        if (index.tasks[t].plan_length == len && cells[t].count(v)) m.push_back(cells[t].at(v).mean);
      const Moments mo = moments(m);
      dat += "," + (m.empty() ? std::string("nan") : formatG(mo.mean, 10)) + "," +
             (m.empty() ? std::string("nan") : formatG(mo.std, 10));
    }
    dat += "\n";
  }
  writeText(fig_dir + "/family_success.csv", dat);
  PlotFigure f;
  f.name = "family_success";
  f.data = "family_success.csv";
  f.title = "Final-stage success by skill-sequence length (mean over tasks of that length)";
  f.xlabel = "skills in the expert's sequence";
  PlotPanel p;
  p.title = "final-stage greedy success";
  p.ylabel = "success";
  p.ymin = 0.0;
  p.ymax = 1.05;
  p.band_min = 0.0;
  p.band_max = 1.0;
  for (std::size_t i = 0; i < variants.size(); ++i)
    p.series.push_back({variants[i], static_cast<int>(2 + 2 * i), static_cast<int>(3 + 2 * i)});
  f.panels.push_back(p);
  writePlotScript(fig_dir, f);
  if (plots) runGnuplot(fig_dir, f.name);
  md += "\nFigure: `figures/family_success.png` (data `figures/family_success.csv`); each task's learning curves: "
        "`TASK/figures/`.\n";

  writeText(dir + "/family.md", md);
  writeText(dir + "/family.csv", csv);
  return used;
}

int aggregateFamily(const std::string& dir, const AggregateOptions& options) {
  const FamilyIndex index = readFamilyIndex(dir);
  for (const FamilyTask& t : index.tasks) {
    const fs::path runs = fs::path(dir) / t.name / "runs";
    bool any = false;
    if (fs::is_directory(runs))
      for (const auto& v : fs::directory_iterator(runs))
        for (const auto& f : fs::directory_iterator(v.path()))
          any = any || f.path().extension() == ".done";
    if (any) aggregate((fs::path(dir) / t.name).string(), options);
  }
  return summarizeFamily(dir, options.plots);
}

}  // namespace skillseq::bench
