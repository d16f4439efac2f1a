// bench: aggregation of experiment runs (curves on common grids, means, std
// bands, intervals, tests, steps to thresholds; the statistics themselves are
// in statistics_test), and `skillseq compare` end to end on
// data/experiments/smoke.yaml (-j 1 vs -j 2, kill and resume, config errors).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#define BOOST_TEST_MODULE bench_test
#include <boost/test/unit_test.hpp>

#include "bench/report/aggregate.h"
#include "bench/report/plots.h"
#include "world/error.h"

namespace fs = std::filesystem;
using namespace skillseq::bench;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFile(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("skillseq_bench_test_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A synthetic run: budget 100, eval every 50 (evals at 52 and 100), three episodes.
void synthRun(const fs::path& dir, int seed, const std::string& method, double s4_mid, double s4_end,
              double samples1_at_60) {
  writeFile(dir / "config.yaml", "run:\n  seed: " + std::to_string(seed) + "\n  steps: 100\nmethod: " + method +
                                     "\neval:\n  every: 50\n");
  std::ostringstream e;
  e << "env_steps,episode,success_1,success_2,success_3,success_4,mean_return,mean_steps\n";
  e << "52,6,1,0.5,0.5," << s4_mid << ",100,10\n";
  e << "100,10,1,1,1," << s4_end << ",200,10\n";
  writeFile(dir / "eval.csv", e.str());
  std::ostringstream p;
  p << "episode,env_steps,return,stage,explored,steps,invalid,collisions,end_reason,samples_1,samples_2,samples_3,"
       "samples_4\n";
  p << "1,30,10,1,high,30,0,0,step_limit,1,0,0,0\n";
  p << "2,60,20,1,high,30,0,0,step_limit," << samples1_at_60 << ",0,0,0\n";
  p << "3,100,30,1,high,40,0,0,budget,9,1,0,0\n";
  writeFile(dir / "episodes.csv", p.str());
}

std::vector<std::string> csvLine(const std::string& text, int index) {
  std::stringstream ss(text);
  std::string line;
  for (int i = 0; i <= index; ++i) std::getline(ss, line);
  std::vector<std::string> f;
  std::stringstream ls(line);
  std::string c;
  while (std::getline(ls, c, ',')) f.push_back(c);
  return f;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kCli = SKILLSEQ_CLI;
const std::string kSmoke = std::string(SKILLSEQ_SOURCE_DIR) + "/data/experiments/smoke.yaml";

// The deterministic outputs of an aggregation: every CSV except walltime.csv.
std::vector<std::pair<std::string, std::string>> aggregatedCsvs(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("summary.csv", readFile(dir / "summary.csv"));
  std::vector<fs::path> figs;
  for (const auto& f : fs::directory_iterator(dir / "figures"))
    if (f.path().extension() == ".csv") figs.push_back(f.path());
  std::sort(figs.begin(), figs.end());
  for (const auto& f : figs) out.emplace_back(f.filename().string(), readFile(f));
  return out;
}

void requireSameCsvs(const fs::path& a, const fs::path& b) {
  const auto x = aggregatedCsvs(a), y = aggregatedCsvs(b);
  BOOST_REQUIRE_EQUAL(x.size(), y.size());
  BOOST_REQUIRE_GE(x.size(), 4u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    BOOST_TEST_CONTEXT(x[i].first) {
      BOOST_TEST(x[i].first == y[i].first);
      BOOST_TEST(x[i].second == y[i].second);
    }
  }
}

}  // namespace


BOOST_AUTO_TEST_CASE(curves_on_common_grids) {
  const fs::path d = tempDir("curves");
  synthRun(d / "r", 1, "improved", 0.25, 0.5, 4);
  const RunData r = readRun((d / "r").string());
  BOOST_TEST(r.finished);
  BOOST_TEST(nominalEvalStep(52, 50, 100) == 50u);
  BOOST_TEST(nominalEvalStep(100, 50, 100) == 100u);
  const std::vector<std::uint64_t> g{0, 50, 99, 100};
  const auto s4 = evalCurve(r, g, 3);
  BOOST_TEST(std::isnan(s4[0]));
  BOOST_TEST(s4[1] == 0.25);  // the eval at 52 was triggered by crossing 50
  BOOST_TEST(s4[2] == 0.25);  // held
  BOOST_TEST(s4[3] == 0.5);
  const auto s1 = samplesCurve(r, {0, 30, 59, 60, 100}, 0);
  BOOST_TEST(s1 == (std::vector<double>{0, 1, 1, 4, 9}), boost::test_tools::per_element());
  const auto ret = returnCurve(r, {20, 30, 60, 100}, 2);
  BOOST_TEST(std::isnan(ret[0]));
  BOOST_TEST(ret[1] == 10.0);
  BOOST_TEST(ret[2] == 15.0);
  BOOST_TEST(ret[3] == 25.0);  // the last 2 episodes
  BOOST_TEST(stepsToReach({50, 100}, {0.25, 0.5}, 0.5) == 100u);
  BOOST_TEST(stepsToReach({50, 100}, {0.25, 0.5}, 0.8) == 0u);
}

BOOST_AUTO_TEST_CASE(training_success_and_sample_source_curves) {
  // Three training episodes: stages 1, 2, 0; stage-1 samples 1, 3, 3 of which
  // 1 had an explored theta.
  RunData r;
  r.steps = 100;
  r.episodes = {{30, 10, 1, {1, 0, 0, 0}, {1, 0, 0, 0}},
                {60, 20, 2, {3, 1, 0, 0}, {1, 1, 0, 0}},
                {100, 30, 0, {3, 1, 0, 0}, {1, 1, 0, 0}}};
  const std::vector<std::uint64_t> grid{20, 30, 60, 100, 120};
  const auto s1 = trainSuccessCurve(r, grid, 0, 2), s2 = trainSuccessCurve(r, grid, 1, 2);
  BOOST_TEST(std::isnan(s1[0]));
  BOOST_TEST(s1[1] == 1.0);
  BOOST_TEST(s1[2] == 1.0);
  BOOST_TEST(s1[3] == 0.5);  // the last two: stage 2 and stage 0
  BOOST_TEST(std::isnan(s1[4]));  // past the budget
  BOOST_TEST(s2[1] == 0.0);
  BOOST_TEST(s2[2] == 0.5);
  BOOST_TEST(s2[3] == 0.5);
  const auto net = sourceCurve(r, grid, 0, true), explored = sourceCurve(r, grid, 0, false);
  BOOST_TEST(net[0] == 0.0);
  BOOST_TEST(net[1] == 0.0);
  BOOST_TEST(net[2] == 2.0);
  BOOST_TEST(explored[2] == 1.0);
  BOOST_TEST(std::isnan(net[4]));
  // A run without sources.csv has no split.
  for (auto& e : r.episodes) e.theta_explored.assign(4, std::numeric_limits<double>::quiet_NaN());
  BOOST_TEST(std::isnan(sourceCurve(r, grid, 0, true)[2]));
  BOOST_TEST(std::isnan(sourceCurve(r, grid, 0, true)[0]));
}

BOOST_AUTO_TEST_CASE(aggregate_synthetic_runs) {
  const fs::path d = tempDir("aggregate");
  // improved: final stage-4 success 0.5 and 0.7 (mid 0.25, 0.75); traditional: 0.1 and 0.3.
  synthRun(d / "runs/improved/seed1", 1, "improved", 0.25, 0.5, 4);
  synthRun(d / "runs/improved/seed2", 2, "improved", 0.75, 0.7, 6);
  synthRun(d / "runs/traditional/seed1", 1, "traditional", 0.0, 0.1, 2);
  synthRun(d / "runs/traditional/seed2", 2, "traditional", 0.0, 0.3, 2);
  // An unfinished run is left out.
  writeFile(d / "runs/traditional/seed3/config.yaml", "run:\n  seed: 3\n  steps: 100\nmethod: traditional\neval:\n  every: 50\n");
  writeExperimentIndex(d.string(), {{{"improved", "improved"}, {"traditional", "traditional"}}, {}, 100});
  AggregateOptions o;
  o.plots = false;
  BOOST_TEST(aggregate(d.string(), o) == 4);

  // Fig. 5 data: columns step, improved_s1 (mean, std), traditional_s1, improved_s2, ...; rows 50 and 100.
  const std::string fig5 = readFile(d / "figures/fig5.csv");
  const auto row50 = csvLine(fig5, 1), row100 = csvLine(fig5, 2);
  BOOST_TEST(row50[0] == "50");
  // stage 4 of improved: columns 1 + 2*(3*2) -> index 13, 14 (0-based)
  BOOST_TEST(std::stod(row50[13]) == 0.5, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::stod(row50[14]) == std::sqrt(0.125), boost::test_tools::tolerance(1e-5));
  BOOST_TEST(std::stod(row100[13]) == 0.6, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::stod(row100[14]) == std::sqrt(0.02), boost::test_tools::tolerance(1e-5));

  // summary.csv: success_4 mean and the t-interval 0.6 ± 12.7062 · 0.1414 / sqrt(2).
  const std::string summary = readFile(d / "summary.csv");
  const auto header = csvLine(summary, 0), imp = csvLine(summary, 1), trad = csvLine(summary, 2);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    BOOST_FAIL("no column " + name);
    return std::size_t{0};
  };
  BOOST_TEST(imp[0] == "improved");
  BOOST_TEST(imp[col("seeds")] == "2");
  BOOST_TEST(std::stod(imp[col("success_4")]) == 0.6, boost::test_tools::tolerance(1e-9));
  // The bootstrap over two seeds {0.5, 0.7}: resampled means 0.5, 0.6, 0.7, so the
  // 2.5 % and 97.5 % quantiles are the extremes; the t-interval
  // 0.6 ± 12.7062 · 0.1 is clipped to [0, 1].
  BOOST_TEST(std::stod(imp[col("success_4_ci_lo")]) == 0.5, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::stod(imp[col("success_4_ci_hi")]) == 0.7, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::stod(imp[col("success_4_t_lo")]) == 0.0);
  BOOST_TEST(std::stod(imp[col("success_4_t_hi")]) == 1.0);
  BOOST_TEST(std::stod(imp[col("mean_return_t_lo")]) == 200.0);  // returns are not clipped (both 200)
  // Pooled: 5 + 7 of 2 x 10 scenes (eval.episodes defaults to 10), Wilson(12, 20).
  BOOST_TEST(imp[col("success_4_pooled_k")] == "12");
  BOOST_TEST(imp[col("success_4_pooled_n")] == "20");
  BOOST_TEST(std::stod(imp[col("success_4_wilson_lo")]) == wilsonInterval(12, 20).lo, boost::test_tools::tolerance(1e-5));
  // Same seeds and scenes: paired sign-flip, differences 0.4 and 0.4, p = 2/4; Holm over m = 1.
  BOOST_TEST(trad[col("paired")] == "yes");
  BOOST_TEST(trad[col("test")] == "sign-flip");
  BOOST_TEST(std::stod(trad[col("signflip_p")]) == 0.5);
  BOOST_TEST(std::stod(trad[col("holm_p")]) == 0.5);
  BOOST_TEST(trad[col("holm_m")] == "1");
  for (const auto& v : imp) BOOST_TEST(v != "n/a");
  // Every seed's final value is published, in seed order.
  BOOST_TEST(imp[col("seed_list")] == "1;2");
  BOOST_TEST(imp[col("success_4_per_seed")] == "0.5;0.7");
  BOOST_TEST(trad[col("success_4_per_seed")] == "0.1;0.3");
  BOOST_TEST(imp[col("steps_to_50")] == "50");  // mean at 50 is 0.5
  BOOST_TEST(imp[col("steps_to_80")] == "not reached");
  BOOST_TEST(trad[col("steps_to_50")] == "not reached");
  // positive samples of stage 1 at 2000 steps: beyond the 100-step budget -> nan
  BOOST_TEST(imp[col("samples_1_at_2000")] == "nan");
  // Welch on final stage 4: 0.5, 0.7 vs 0.1, 0.3: t = 0.4 / sqrt(0.01 + 0.01) = 2.828, df = 2.
  BOOST_TEST(std::stod(trad[col("welch_t_vs_improved")]) == 0.4 / std::sqrt(0.02), boost::test_tools::tolerance(1e-5));
  BOOST_TEST(std::stod(trad[col("welch_df")]) == 2.0, boost::test_tools::tolerance(1e-5));
  BOOST_TEST(std::stod(trad[col("welch_p")]) == 2.0 * (1.0 - studentTCdf(0.4 / std::sqrt(0.02), 2.0)),
             boost::test_tools::tolerance(1e-4));
  // Fig. 6 (samples) data at x = 60: improved mean (4 + 6) / 2.
  const std::string fig6 = readFile(d / "figures/fig6.csv");
  BOOST_TEST(fig6.find("\n60,5,1.41421") != std::string::npos);
  // The training-episode success beside Fig. 5; no source split without sources.csv.
  BOOST_TEST(fs::exists(d / "figures/fig5_train.csv"));
  BOOST_TEST(!fs::exists(d / "figures/fig6_sources.csv"));
  BOOST_TEST(fs::exists(d / "figures/fig4.gp"));
  BOOST_TEST(fs::exists(d / "summary.md"));
  {
    const std::string md = readFile(d / "summary.md");
    BOOST_TEST(md.find("n/a/n/a") == std::string::npos, md);
    BOOST_TEST(md.find("beyond budget") != std::string::npos);  // samples at 2000 of a 100-step budget
    BOOST_TEST(md.find("percentile bootstrap") != std::string::npos);
    BOOST_TEST(md.find("Wilson") != std::string::npos);
    BOOST_TEST(md.find("Holm") != std::string::npos);
    BOOST_TEST(md.find("| 0.6 [0.5, 0.7] |") != std::string::npos, md);
  }
  // Bands stay within the quantity's range: success rates in [0, 1], counts >= 0, returns open.
  const std::string fig5_gp = readFile(d / "figures/fig5.gp"), fig6_gp = readFile(d / "figures/fig6.gp");
  BOOST_TEST(fig5_gp.find("(($14-$15) < 0 ? 0 : ($14-$15)) > 1 ? 1 :") != std::string::npos, fig5_gp);
  BOOST_TEST(fig6_gp.find("(($2-$3) < 0 ? 0 : ($2-$3))") != std::string::npos);
  BOOST_TEST(fig6_gp.find("> 1 ? 1") == std::string::npos);
  BOOST_TEST(readFile(d / "figures/fig4.gp").find("? ") == std::string::npos);
  // Legends below the panels; Fig. 5 (2 x 2 panels, 2 series: one legend row) grows by 15 px a panel row.
  BOOST_TEST(fig5_gp.find("set key below") != std::string::npos);
  BOOST_TEST(fig5_gp.find("pngcairo size 1160,890 ") != std::string::npos);
  BOOST_TEST(readFile(d / "summary.md").find("Planner ablation") == std::string::npos);

  // With compare's plan_bench.csv, the summary puts each planner next to what its variant learned
  // (improved: final stage 4 mean 0.6, return 200; a variant without runs says so).
  writeFile(d / "plan_bench.csv",
            "variant,planner,queries,solved,success_rate,median_ms,p95_ms,median_cpu_ms,median_planned_ms,"
            "median_path_length,median_checks,path_hash\n"
            "improved,RRTConnect,100,100,1.0000,0.9500,23.0900,0.9500,17.0200,3.4580,282.0,00000000000000aa\n"
            "improved-prm,PRM,100,96,0.9600,0.9600,52.0500,0.9600,39.5200,3.4640,282.0,00000000000000bb\n");
  BOOST_TEST(aggregate(d.string(), o) == 4);
  const std::string md = readFile(d / "summary.md");
  BOOST_TEST(md.find("| improved | RRTConnect | 1 | 0.95 | 23.1 | 282 | 0.6 | 200 |") != std::string::npos, md);
  BOOST_TEST(md.find("| improved-prm | PRM | 0.96 | 0.96 | 52 | 282 | no runs | no runs |") != std::string::npos);
  writeFile(d / "plan_bench.csv", "variant,planner\nimproved,RRTConnect\n");
  BOOST_CHECK_THROW(aggregate(d.string(), o), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(config_errors_stop_before_any_run) {
  const fs::path d = tempDir("errors");
  const std::string learner = std::string(SKILLSEQ_SOURCE_DIR) + "/data/experiments/learner.yaml";
  const struct {
    const char* name;
    std::string text;
    const char* expect;
  } cases[] = {
      {"method", "learner: " + learner + "\nseeds: [1]\nmethods:\n  - improved\n  - nosuchmethod\n", "bad.yaml:5:5: unknown method 'nosuchmethod'"},
      {"key", "learner: " + learner + "\nseeds: [1]\nstepz: 10\nmethods: [improved]\n", "bad.yaml:3:1: unknown key 'stepz'"},
      {"override", "learner: " + learner + "\nseeds: [1]\nmethods:\n  - {name: x, method: improved, learner: {low_level: {undersampel: false}}}\n",
       "bad.yaml:4:55: methods[] 'x': learner overrides: unknown key 'low_level.undersampel'"},
      {"family_task", "learner: " + learner + "\ntasks: [open_drawer, no_such_task]\nseeds: [1]\nmethods: [random]\n",
       "bad.yaml:2:22: tasks: unknown task 'no_such_task'; shipped: "},
      {"family_steps", "learner: " + learner + "\ntasks: all\nsteps: 10\nbudget: {steps_per_plan_skill: 5}\nseeds: [1]\nmethods: [random]\n",
       "bad.yaml:3:8: steps: a family experiment with budget: sizes each task's runs"},
      {"family_own_task", "learner: " + learner + "\ntasks: all\nseeds: [1]\nmethods:\n  - {name: x, method: random, learner: {environment: {task: two_blocks}}}\n",
       "methods[] 'x': environment.task: a family experiment sets every variant's task"},
      {"family_claims", "learner: " + learner + "\ntasks: all\nseeds: [1]\nmethods: [random]\nclaims: {method: improved}\n",
       "bad.yaml:5:18: claims.method: unknown variant 'improved'"},
      {"budget_alone", "learner: " + learner + "\nbudget: {steps_per_plan_skill: 5}\nseeds: [1]\nmethods: [random]\n",
       "bad.yaml:2:9: budget: only with tasks: (a family experiment)"},
      {"eval_override", "learner: " + learner + "\nseeds: [1]\neval:\n  episodes: 0\nmethods: [improved]\n",
       "bad.yaml:4:13: eval overrides: eval.episodes: expected an integer in [1, 100000] (got 0)"},
      {"planner", "learner: " + learner + "\nseeds: [1]\nmethods:\n  - {name: x, method: improved, planner: RRTConect}\n",
       "unknown planner 'RRTConect'"},
      {"variant_seeds", "learner: " + learner + "\nseeds: [1]\nmethods:\n  - {name: x, method: random, seeds: [2, 2]}\n",
       "bad.yaml:4:42: methods[].seeds: duplicate 2"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.name) {
      const fs::path dir = d / c.name;
      writeFile(dir / "bad.yaml", c.text);
      const int rc = run(kCli + " compare --config " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string() +
                         " > " + (dir / "log").string() + " 2>&1");
      BOOST_TEST(rc == 2);
      const std::string log = readFile(dir / "log");
      BOOST_TEST(log.find(c.expect) != std::string::npos, log);
      BOOST_TEST(!fs::exists(dir / "out/runs"));
    }
  }
}

// `skillseq perf` reports each physics mode on the oracle's skills and a
// training step's split whose parts add up to the whole run.
BOOST_AUTO_TEST_CASE(perf_reports_the_physics_modes_and_the_training_split) {
  const fs::path d = tempDir("perf");
  BOOST_REQUIRE_EQUAL(run(kCli + " perf --repeats 1 --train-steps 20 --json --out '' > " + (d / "perf.json").string() +
                          " 2> " + (d / "perf.log").string()),
                      0);
  const std::string json = readFile(d / "perf.json");
  const std::regex row(R"re(\{"item": "([a-z_0-9A-Z]+)", "median_ms": ([^,]+), "repeats": (\d+), "note": "([^"]*)"\})re");
  std::map<std::string, std::pair<double, std::string>> rows;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), row); it != std::sregex_iterator(); ++it)
    rows[(*it)[1]] = {std::stod((*it)[2]), (*it)[4]};
  for (const char* mode : {"dynamic_hash", "dynamic_simple", "hybrid_simple", "hybrid_simple_autodisable",
                           "hybrid_wrist_simple_autodisable", "free_step", "free_skip", "free_skip_strokes",
                           "rigid_carry"}) {
    BOOST_TEST_CONTEXT(mode) {
      const auto r = rows.find(std::string("physics_") + mode);
      BOOST_TEST_REQUIRE((r != rows.end()));
      BOOST_TEST(r->second.first > 0.0);
      BOOST_TEST(r->second.second.find("stage 4 in 1/1") != std::string::npos, r->second.second);
    }
  }
  // Only skip leaves out contact passes, and the modes before free motion take no free steps.
  const auto share = [&](const char* mode, const char* what) {
    std::smatch m;
    const std::string& note = rows.at(std::string("physics_") + mode).second;
    BOOST_REQUIRE(std::regex_search(note, m, std::regex(std::string("([0-9]+)% ") + what)));
    return std::stoi(m[1]);
  };
  BOOST_TEST(share("hybrid_wrist_simple_autodisable", "free") == 0);
  BOOST_TEST(share("free_step", "free") > 50);
  BOOST_TEST(share("free_step", "without a contact pass") == 0);
  BOOST_TEST(share("free_skip", "without a contact pass") > 30);
  // Only the rigid carry rides the block in the hand: the carry from the lift to over the drawer.
  BOOST_TEST(share("free_skip_strokes", "carried") == 0);
  BOOST_TEST(share("rigid_carry", "carried") > 5);
  BOOST_TEST_REQUIRE(rows.count("train_env_step") == 1u);
  double total = 0.0;
  int parts = 0;
  const std::regex pct(R"(([0-9.]+)% of the run)");
  for (const auto& [item, value] : rows) {
    std::smatch m;
    if (item.rfind("train_", 0) == 0 && std::regex_search(value.second, m, pct)) {
      total += std::stod(m[1]);
      ++parts;
    }
  }
  BOOST_TEST(parts == 8);
  BOOST_TEST(total == 100.0, boost::test_tools::tolerance(0.01));  // 8 parts rounded to 0.1 %
}

// Past the 8-colour palette a series keeps a colour but is dashed: no two
// series of a panel look alike.
BOOST_AUTO_TEST_CASE(series_past_the_palette_are_dashed) {
  const fs::path d = tempDir("plot_styles");
  PlotFigure f;
  f.name = "many";
  f.data = "many.csv";
  PlotPanel panel;
  for (int i = 0; i < 10; ++i) panel.series.push_back({"s" + std::to_string(i), 2 + 2 * i, 3 + 2 * i});
  f.panels.push_back(panel);
  writePlotScript(d.string(), f);
  const std::string gp = readFile(d / "many.gp");
  const std::regex line(R"re(with lines lw 2 dt (\d+) lc rgb '(#[0-9A-Fa-f]{6})' title '(s\d+)')re");
  std::set<std::string> styles;
  int n = 0;
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), line); it != std::sregex_iterator(); ++it, ++n)
    styles.insert((*it)[1].str() + (*it)[2].str());
  BOOST_TEST(n == 10);
  BOOST_TEST(styles.size() == 10u);
}

// A variant's own seeds: it runs those, the others the study's, seed-major.
BOOST_AUTO_TEST_CASE(a_variant_runs_its_own_seeds) {
  const fs::path d = tempDir("variant_seeds");
  const std::string learner = std::string(SKILLSEQ_SOURCE_DIR) + "/data/experiments/learner.yaml";
  writeFile(d / "x.yaml", "learner: " + learner + "\nsteps: 10\nseeds: [1, 2, 3]\nmethods:\n  - improved\n"
                          "  - {name: few, method: random, seeds: [2, 7]}\n");
  const fs::path jobs = d / "jobs.txt";
  BOOST_REQUIRE_EQUAL(run(kCli + " sweep --config " + (d / "x.yaml").string() + " --out " + (d / "out").string() +
                          " --emit-jobs " + jobs.string() + " 2> " + (d / "sweep.log").string()),
                      0);
  std::vector<std::string> order;
  std::istringstream lines(readFile(jobs));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find("/runs/");
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, line);
    order.push_back(line.substr(at + 6, line.find(".done", at) - at - 6));
  }
  const std::vector<std::string> expect = {"improved/seed1", "improved/seed2", "few/seed2", "improved/seed3", "few/seed7"};
  BOOST_TEST(order == expect, boost::test_tools::per_element());
}

// A family experiment: each task in a results directory of its own, run
// lengths by the budget rule, runs interleaved seed-major across tasks, and
// the family summary, which `aggregate DIR` rewrites byte for byte.
BOOST_AUTO_TEST_CASE(a_family_experiment_runs_every_task_and_summarizes_them) {
  const fs::path d = tempDir("family");
  const std::string learner = std::string(SKILLSEQ_SOURCE_DIR) + "/data/experiments/learner.yaml";
  writeFile(d / "fam.yaml", "learner: " + learner + "\ntasks: [open_drawer, stack_blocks]\n"
                            "budget: {steps_per_plan_skill: 60, evaluations: 2}\nseeds: [1, 2]\n"
                            "eval: {episodes: 2, seed_base: 3000000000}\n"
                            "methods:\n  - {name: target, method: improved, learner: {low_level: {input: target}}}\n"
                            "  - random\nclaims: {method: target, baselines: [random]}\n");
  const fs::path jobs = d / "jobs.txt";
  BOOST_REQUIRE_EQUAL(run(kCli + " sweep --config " + (d / "fam.yaml").string() + " --out " + (d / "swept").string() +
                          " --emit-jobs " + jobs.string() + " 2> " + (d / "sweep.log").string()),
                      0);
  std::vector<std::string> order;
  std::istringstream lines(readFile(jobs));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find("/swept/");
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, line);
    order.push_back(line.substr(at + 7, line.find(".done", at) - at - 7));
    // 60 steps per skill of the expert's sequence: open_drawer 1 skill, stack_blocks 2.
    BOOST_TEST(line.find(order.back().rfind("open_drawer", 0) == 0 ? "'--steps' '60'" : "'--steps' '120'") !=
               std::string::npos, line);
  }
  const std::vector<std::string> expect = {
      "open_drawer/runs/target/seed1", "open_drawer/runs/random/seed1", "stack_blocks/runs/target/seed1",
      "stack_blocks/runs/random/seed1", "open_drawer/runs/target/seed2", "open_drawer/runs/random/seed2",
      "stack_blocks/runs/target/seed2", "stack_blocks/runs/random/seed2"};
  BOOST_TEST(order == expect, boost::test_tools::per_element());

  const fs::path out = d / "out";
  BOOST_REQUIRE_EQUAL(run(kCli + " compare --config " + (d / "fam.yaml").string() + " --no-plots -j 2 --out " +
                          out.string() + " > " + (d / "compare.log").string() + " 2>&1"),
                      0);
  for (const char* task : {"open_drawer", "stack_blocks"}) {
    BOOST_TEST_CONTEXT(task) {
      BOOST_TEST(fs::exists(out / task / "summary.md"));
      // Evaluations every budget / 2 steps on the task's own stages.
      const std::string eval = readFile(out / task / "runs/target/seed1/eval.csv");
      BOOST_TEST(eval.find(std::string(task) == "open_drawer" ? "\n60," : "\n120,") != std::string::npos, eval);
    }
  }
  const std::string md = readFile(out / "family.md");
  BOOST_TEST(md.find("| open_drawer | 1 | 60 |") != std::string::npos, md);
  BOOST_TEST(md.find("| stack_blocks | 2 | 120 |") != std::string::npos, md);
  BOOST_TEST(md.find("| **family mean** |") != std::string::npos);
  BOOST_TEST(md.find("claim 1 on ") != std::string::npos);
  const std::string csv = readFile(out / "family.csv");
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == 5);  // header + 2 tasks x 2 variants
  BOOST_TEST(csv.find("\nstack_blocks,2,120,random,2,1;2,") != std::string::npos, csv);
  BOOST_REQUIRE_EQUAL(run(kCli + " aggregate " + out.string() + " --no-plots > " + (d / "aggregate.log").string() + " 2>&1"), 0);
  BOOST_TEST(readFile(out / "family.md") == md);
  BOOST_TEST(readFile(out / "family.csv") == csv);
}

BOOST_AUTO_TEST_CASE(compare_is_independent_of_jobs_and_resumes_after_a_kill) {
  const fs::path d = tempDir("compare");
  const std::string base = kCli + " compare --config " + kSmoke + " --no-plots";
  BOOST_REQUIRE_EQUAL(run(base + " -j 1 --out " + (d / "j1").string() + " > " + (d / "j1.log").string() + " 2>&1"), 0);
  BOOST_REQUIRE_EQUAL(run(base + " -j 2 --out " + (d / "j2").string() + " > " + (d / "j2.log").string() + " 2>&1"), 0);
  requireSameCsvs(d / "j1", d / "j2");
  BOOST_TEST(readFile(d / "j1/summary.csv").find("improved,improved,2,") != std::string::npos);
  // compare ends with the three lines `make run` shows: figures, verdict, watch.
  const std::string log = readFile(d / "j1.log");
  const std::size_t figures = log.rfind("\nfigures: " + (d / "j1").string() + "/figures/");
  BOOST_TEST_INFO(log);
  BOOST_REQUIRE(figures != std::string::npos);
  const std::size_t verdict = log.find("\nverdict: ", figures), watch = log.find("\nwatch:   ", figures);
  BOOST_TEST((verdict != std::string::npos && watch != std::string::npos && verdict < watch));
  BOOST_TEST(log.find(" record --policy " + (d / "j1").string() + "/runs/", watch) != std::string::npos);
  const std::size_t end = log.find('\n', watch + 1);
  BOOST_TEST((end != std::string::npos && end + 1 == log.size()));  // the watch line is the last

  // The same study as a jobs file run by GNU parallel (Debian `parallel`, from
  // make deps), then aggregated: the same CSVs as compare's.
  const fs::path p = d / "parallel";
  const fs::path jobs = d / "jobs.txt";
  BOOST_REQUIRE_EQUAL(run(kCli + " sweep --config " + kSmoke + " --out " + p.string() + " --emit-jobs " +
                          jobs.string() + " 2> " + (d / "sweep.log").string()),
                      0);
  BOOST_REQUIRE_MESSAGE(run("command -v parallel > /dev/null") == 0, "GNU parallel is missing: make deps installs it");
  BOOST_REQUIRE_EQUAL(run("parallel --will-cite -j 2 < " + jobs.string() + " > " + (d / "parallel.log").string() + " 2>&1"), 0);
  BOOST_REQUIRE_EQUAL(run(kCli + " aggregate " + p.string() + " --no-plots > " + (d / "aggregate.log").string() + " 2>&1"), 0);
  requireSameCsvs(d / "j1", p);

  // Kill the whole process group once the first run is done, then restart.
  const fs::path k = d / "killed";
  const pid_t pid = fork();
  BOOST_REQUIRE(pid >= 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string cmd = base + " -j 2 --out " + k.string() + " > " + (d / "k1.log").string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  const fs::path first = k / "runs/improved/seed1.done";
  const fs::path second = k / "runs/improved/seed2.done";
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(first) && !fs::exists(second) && std::chrono::steady_clock::now() - t0 < std::chrono::minutes(3))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_TEST((fs::exists(first) || fs::exists(second)));
  BOOST_TEST(!fs::exists(k / "summary.csv"));  // killed before the end
  BOOST_REQUIRE_EQUAL(run(base + " -j 2 --out " + k.string() + " > " + (d / "k2.log").string() + " 2>&1"), 0);
  BOOST_TEST(readFile(d / "k2.log").find("already done") != std::string::npos);
  requireSameCsvs(d / "j1", k);
  // The runs' own files too.
  for (const char* f : {"runs/traditional/seed2/episodes.csv", "runs/traditional/seed2/eval.csv",
                        "runs/traditional/seed1/episodes.csv", "runs/improved/seed2/eval.csv"})
    BOOST_TEST(readFile(d / "j1" / f) == readFile(k / f), f);

  // A trained run records for the viewer: `record --policy RUN --seed S` is the
  // episode `eval RUN --seed-base S` scores first (same greedy policy, same ties).
  const fs::path trained = d / "j1/runs/traditional/seed2";
  const fs::path episode = d / "trained_episode.json";
  BOOST_REQUIRE_EQUAL(run(kCli + " record --policy " + trained.string() + " --seed 1000000003 --out " +
                          episode.string() + " > " + (d / "record.log").string() + " 2>&1"),
                      0);
  BOOST_REQUIRE_EQUAL(run(kCli + " eval " + trained.string() + " --episodes 1 --seed-base 1000000003 --json > " +
                          (d / "eval.json").string()),
                      0);
  const auto numberAfter = [](const std::string& text, const std::string& key) {
    const auto at = text.find("\"" + key + "\":");
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, key << " not in " << text.substr(0, 200));
    std::size_t from = at + key.size() + 3;
    while (from < text.size() && text[from] == ' ') ++from;
    return std::stod(text.substr(from));
  };
  const std::string ep = readFile(episode);
  BOOST_TEST(ep.find("\"policy\":\"" + trained.string() + "\"") != std::string::npos);
  BOOST_TEST(numberAfter(ep, "return") == numberAfter(readFile(d / "eval.json"), "mean_return"));
  BOOST_TEST(ep.find("\"t_start\":") != std::string::npos);  // at least one skill segment
  BOOST_TEST(run(kCli + " record --policy " + (d / "no_such_run").string() + " --out " + episode.string() +
                 " > /dev/null 2>&1") == 2);
}
