// `skillseq compare`, `skillseq sweep` and `skillseq aggregate`: experiments of
// methods x seeds, one `skillseq train` child process per run.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include "bench/aggregate.h"
#include "bench/commands.h"
#include "bench/experiment_config.h"
#include "bench/planner_ablation.h"
#include "learning/agent.h"
#include "learning/learner_config.h"
#include "learning/provenance.h"
#include "learning/trainer.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {
namespace {

void writeText(const std::string& path, const std::string& text) {
  // Unchanged files are left alone (a resumed compare rewrites the same bytes).
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      if (ss.str() == text) return;
    }
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw Error(path + ": write failed");
}

/// Writes OUT/configs/VARIANT.yaml (and VARIANT.task.yaml for a planner
/// variant), checks it loads, and returns its path.
std::string writeVariantConfig(const Experiment& x, const Variant& v, const std::string& out,
                               const learning::AgentRegistry& agents) {
  const fs::path cdir = fs::path(out) / "configs";
  fs::create_directories(cdir);
  const learning::LearnerConfig base = learning::LearnerConfig::load(x.learner, agents.names());
  YAML::Node y = YAML::LoadFile(x.learner);
  if (!y || y.IsNull()) y = YAML::Node(YAML::NodeType::Map);
  if (x.eval) {
    if (!y["eval"]) y["eval"] = YAML::Node(YAML::NodeType::Map);
    mergeYaml(y["eval"], x.eval);
  }
  if (v.learner) mergeYaml(y, v.learner);
  y["method"] = v.method;
  // environment.task: absolute, or a rewritten copy for a planner variant.
  std::string task = base.taskPath();
  if (v.learner && v.learner["environment"] && v.learner["environment"].IsMap() && v.learner["environment"]["task"])
    task = (fs::path(x.path).parent_path() / v.learner["environment"]["task"].as<std::string>()).lexically_normal().string();
  if (!v.planner.empty()) {
    YAML::Node t = YAML::LoadFile(task);
    const std::string scene = t["scene"] ? t["scene"].as<std::string>() : "scenes/drawer.yaml";
    t["scene"] = (fs::path(task).parent_path() / scene).lexically_normal().string();
    if (!t["planner"]) t["planner"] = YAML::Node(YAML::NodeType::Map);
    t["planner"]["planner"] = v.planner;
    YAML::Emitter e;
    e << t;
    const std::string tpath = (cdir / (v.name + ".task.yaml")).string();
    writeText(tpath, "# skillseq: " + task + " with planner.planner = " + v.planner + "\n" + e.c_str() + "\n");
    skills::TaskConfig::load(tpath);
    task = tpath;
  }
  if (!y["environment"]) y["environment"] = YAML::Node(YAML::NodeType::Map);
  y["environment"]["task"] = task;
  YAML::Emitter e;
  e << y;
  const std::string path = (cdir / (v.name + ".yaml")).string();
  writeText(path, "# skillseq: variant '" + v.name + "' of " + x.path + " (base " + x.learner + ")\n" + e.c_str() + "\n");
  try {
    learning::LearnerConfig::load(path, agents.names());
  } catch (const ConfigError& err) {
    throw ConfigError(std::string(err.what()) + " (in the overrides of method '" + v.name + "' of " + x.path + ")");
  }
  return fs::absolute(path).string();
}

// ---- runs ---------------------------------------------------------------------

struct RunSpec {
  std::string variant, method, config;
  std::uint64_t seed{0};
  std::string dir, marker, log;
};

std::string selfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the skillseq binary (/proc/self/exe)");
  return p.string();
}

/// plan-bench of the planner figure's variants, once per results directory
/// (again only if that list of variants changes): RESULTS/plan_bench.csv.
void writePlannerVariantsBench(const Experiment& x, const std::vector<std::string>& configs, const std::string& out,
                               const learning::AgentRegistry& agents, bool rerun_stale) {
  std::vector<std::pair<std::string, std::string>> tasks;
  // Its provenance: the revision and each variant's task, scene and URDF hashes.
  std::string provenance;
  for (const auto& [role, names] : x.index.figures) {
    if (role != "planner") continue;
    for (const std::string& n : names)
      for (std::size_t i = 0; i < x.variants.size(); ++i)
        if (x.variants[i].name == n) {
          const learning::LearnerConfig lc = learning::LearnerConfig::load(configs[i], agents.names());
          tasks.emplace_back(n, lc.taskPath());
          const learning::Provenance p = learning::currentProvenance(lc);
          if (provenance.empty())
            provenance = "git_revision " + p.git_revision + (p.git_dirty ? " dirty" : " clean") + "\n";
          for (const learning::InputFile& f : p.inputs)
            if (f.role != "learner") provenance += n + " " + f.role + " " + learning::hashHex(f.fnv1a) + " " + f.path + "\n";
        }
  }
  if (tasks.size() < 2) return;
  const fs::path csv = fs::path(out) / kPlanBenchFile;
  const fs::path sidecar = fs::path(out) / (std::string(kPlanBenchFile) + ".provenance");
  if (fs::exists(csv)) {
    std::ifstream in(csv);
    std::string line, listed;
    std::getline(in, line);
    while (std::getline(in, line)) listed += line.substr(0, line.find(',')) + ",";
    std::string wanted;
    for (const auto& t : tasks) wanted += t.first + ",";
    if (listed == wanted) {
      std::ifstream p(sidecar, std::ios::binary);
      std::stringstream recorded;
      recorded << p.rdbuf();
      if (recorded.str() == provenance) return;
      if (!rerun_stale)
        throw Error(csv.string() + " was made with another revision or other task/scene/URDF files (" +
                    (p ? "see " + sidecar.string() : std::string("no provenance recorded")) +
                    "); rerun with --rerun-stale to redo it");
      std::fprintf(stderr, "compare: %s is stale; running plan-bench again\n", csv.string().c_str());
    }
  }
  std::fprintf(stderr, "plan-bench of the planner variants -> %s\n", csv.string().c_str());
  writePlanBench(out, tasks);
  writeText(sidecar.string(), provenance);
}

std::vector<RunSpec> prepare(const Experiment& x, const std::string& out, const learning::AgentRegistry& agents,
                             bool rerun_stale) {
  fs::create_directories(out);
  const std::string abs_out = fs::absolute(out).lexically_normal().string();
  std::vector<std::string> configs;
  for (const Variant& v : x.variants) configs.push_back(writeVariantConfig(x, v, abs_out, agents));
  writeExperimentIndex(abs_out, x.index);
  writePlannerVariantsBench(x, configs, abs_out, agents, rerun_stale);
  // Seed-major, so a study stopped early has every variant at the same seeds.
  std::vector<RunSpec> runs;
  for (std::uint64_t seed : x.allSeeds())
    for (std::size_t i = 0; i < x.variants.size(); ++i) {
      const auto& own = x.seedsOf(x.variants[i]);
      if (std::find(own.begin(), own.end(), seed) == own.end()) continue;
      RunSpec r;
      r.variant = x.variants[i].name;
      r.method = x.variants[i].method;
      r.config = configs[i];
      r.seed = seed;
      r.dir = abs_out + "/runs/" + r.variant + "/seed" + std::to_string(seed);
      r.marker = r.dir + ".done";
      r.log = abs_out + "/logs/" + r.variant + "_seed" + std::to_string(seed) + ".log";
      runs.push_back(r);
    }
  fs::create_directories(abs_out + "/logs");
  return runs;
}

std::vector<std::string> trainArgs(const std::string& exe, const RunSpec& r, std::uint64_t steps, bool resume) {
  if (resume) return {exe, "train", "--resume", "--out", r.dir, "--quiet"};
  return {exe, "train", "--config", r.config, "--method", r.method, "--seed", std::to_string(r.seed), "--steps",
          std::to_string(steps), "--out", r.dir, "--quiet"};
}

bool startedRun(const RunSpec& r) { return fs::exists(r.dir + "/config.yaml"); }

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string duration(double s) {
  if (!(s >= 0) || std::isinf(s)) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

/// env_steps of the last line of RUN/episodes.csv (0 if none).
std::uint64_t runSteps(const std::string& dir) {
  std::ifstream in(dir + "/episodes.csv", std::ios::binary);
  if (!in) return 0;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 400);
  in.seekg(from);
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const std::size_t nl = tail.rfind('\n');
  const std::string line = nl == std::string::npos ? tail : tail.substr(nl + 1);
  const std::size_t c1 = line.find(',');
  if (c1 == std::string::npos) return 0;
  try {
    return std::stoull(line.substr(c1 + 1));
  } catch (...) {
    return 0;
  }
}

struct CompareCli {
  std::string config;
  std::string out;
  int jobs = 0;
  bool no_aggregate = false;
  bool no_plots = false;
  bool rerun_stale = false;
};

/// Runs (done or started) whose recorded revision or input hashes differ from
/// what they would run now: removed with `rerun_stale`, else an Error listing them.
void checkStaleRuns(const std::vector<RunSpec>& runs, bool rerun_stale, const learning::AgentRegistry& agents) {
  std::map<std::string, learning::Provenance> now;  // per variant config
  std::vector<std::string> stale;
  for (const RunSpec& r : runs) {
    if (!startedRun(r)) continue;
    if (!now.count(r.config))
      now[r.config] = learning::currentProvenance(learning::LearnerConfig::load(r.config, agents.names()));
    std::string why;
    try {
      why = learning::provenanceDifference(learning::readRunInfo(r.dir, agents.names()).provenance, now[r.config]);
    } catch (const Error& e) {
      why = std::string("unreadable config.yaml: ") + e.what();
    }
    if (why.empty()) continue;
    if (rerun_stale) {
      std::fprintf(stderr, "compare: %s seed %llu is stale (%s); running it again\n", r.variant.c_str(),
                   static_cast<unsigned long long>(r.seed), why.c_str());
      fs::remove_all(r.dir);
      fs::remove(r.marker);
      continue;
    }
    stale.push_back(r.variant + " seed " + std::to_string(r.seed) + " (" + r.dir + "): " + why);
  }
  if (stale.empty()) return;
  std::string list;
  for (const auto& s : stale) list += "\n  " + s;
  throw Error(std::to_string(stale.size()) + " run(s) were made with another revision or other inputs and cannot be "
              "resumed or counted; rerun them with --rerun-stale (or use another --out):" + list);
}

void runCompare(const CompareCli& c) {
  learning::AgentRegistry agents;
  learning::addDefaultAgents(agents);
  const Experiment x = loadExperiment(c.config, agents);  // every config error stops here
  const std::string out = c.out.empty() ? "results/" + fs::path(c.config).stem().string() : c.out;
  const std::vector<RunSpec> runs = prepare(x, out, agents, c.rerun_stale);
  checkStaleRuns(runs, c.rerun_stale, agents);
  const int jobs = c.jobs > 0 ? c.jobs : x.jobs;
  const std::string exe = selfExe();

  std::vector<const RunSpec*> queue;
  std::size_t done = 0;
  for (const RunSpec& r : runs) {
    if (fs::exists(r.marker)) ++done;
    else queue.push_back(&r);
  }
  std::fprintf(stderr, "compare: %zu runs (%zu variants, up to %zu seeds each, %llu steps per run), %zu already done, %d at a time -> %s\n",
               runs.size(), x.variants.size(), x.allSeeds().size(), static_cast<unsigned long long>(x.steps), done, jobs,
               out.c_str());
  struct Child {
    const RunSpec* run;
    std::chrono::steady_clock::time_point t0;
  };
  std::map<pid_t, Child> running;
  std::vector<std::string> failed;
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t total_steps = x.steps * runs.size();
  std::uint64_t base_steps = 0;  // steps already in the files at start
  for (const RunSpec& r : runs) base_steps += fs::exists(r.marker) ? x.steps : runSteps(r.dir);
  const bool tty = isatty(STDERR_FILENO);
  auto last_line = t0 - std::chrono::hours(1);
  std::size_t next = 0;

  const auto progress = [&](bool final) {
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_line < std::chrono::seconds(tty ? 1 : 30)) return;
    last_line = now;
    std::uint64_t steps = 0;
    for (const RunSpec& r : runs) steps += fs::exists(r.marker) ? x.steps : std::min(x.steps, runSteps(r.dir));
    const double el = std::chrono::duration<double>(now - t0).count();
    const double rate = el > 0 ? (steps - std::min(steps, base_steps)) / el : 0.0;
    std::fprintf(stderr, "%scompare: %zu/%zu runs done, %zu running, %llu/%llu steps, %.1f steps/s, %s %s%s",
                 tty ? "\r\033[K" : "", done, runs.size(), running.size(), static_cast<unsigned long long>(steps),
                 static_cast<unsigned long long>(total_steps), rate, final ? "elapsed" : "ETA",
                 duration(final ? el : (rate > 0 ? (total_steps - steps) / rate : -1)).c_str(),
                 tty && !final ? "" : "\n");
    std::fflush(stderr);
  };

  while (next < queue.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < queue.size()) {
      const RunSpec* r = queue[next++];
      const std::vector<std::string> args = trainArgs(exe, *r, x.steps, startedRun(*r));
      fs::create_directories(fs::path(r->dir).parent_path());
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw Error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        const int fd = ::open(r->log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
          dup2(fd, STDOUT_FILENO);
          dup2(fd, STDERR_FILENO);
          ::close(fd);
        }
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        std::fprintf(stderr, "exec %s failed: %s\n", exe.c_str(), std::strerror(errno));
        _exit(127);
      }
      running[pid] = {r, std::chrono::steady_clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const Child ch = it->second;
      running.erase(it);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - ch.t0).count();
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        // The marker is written last: a run is done only once it exists.
        const std::string tmp = ch.run->marker + ".tmp";
        {
          std::ofstream m(tmp, std::ios::trunc);
          m << "wall_seconds " << wall << "\nsteps " << x.steps << "\n";
        }
        fs::rename(tmp, ch.run->marker);
        ++done;
      } else {
        failed.push_back(ch.run->variant + " seed " + std::to_string(ch.run->seed) + " (see " + ch.run->log + ")");
        std::fprintf(stderr, "%scompare: run %s seed %llu failed (%s %d); log %s\n", tty ? "\r\033[K" : "",
                     ch.run->variant.c_str(), static_cast<unsigned long long>(ch.run->seed),
                     WIFEXITED(status) ? "exit" : "signal", WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status),
                     ch.run->log.c_str());
      }
      continue;
    }
    progress(false);
    usleep(200 * 1000);
  }
  progress(true);
  if (!c.no_aggregate && done > 0) {
    AggregateOptions o;
    o.plots = !c.no_plots;
    const int n = aggregate(out, o);
    std::printf("compare: aggregated %d runs -> %s/summary.md, %s/summary.csv, %s/figures/\n", n, out.c_str(),
                out.c_str(), out.c_str());
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += "\n  " + f;
    throw Error(std::to_string(failed.size()) + " run(s) failed (rerun compare to retry them):" + list);
  }
}

struct SweepCli {
  std::string config;
  std::string out;
  std::string jobs_file;
};

void runSweep(const SweepCli& c) {
  learning::AgentRegistry agents;
  learning::addDefaultAgents(agents);
  const Experiment x = loadExperiment(c.config, agents);
  const std::string out = c.out.empty() ? "results/" + fs::path(c.config).stem().string() : c.out;
  const std::vector<RunSpec> runs = prepare(x, out, agents, false);
  const std::string exe = selfExe();
  std::ostringstream jobs;
  for (const RunSpec& r : runs) {
    // Skip if done; resume if started; time it; write the marker last.
    const auto join = [](const std::vector<std::string>& a) {
      std::string s;
      for (const auto& w : a) s += (s.empty() ? "" : " ") + shellQuote(w);
      return s;
    };
    const std::string d = shellQuote(r.dir);
    jobs << "test -e " << shellQuote(r.marker) << " || { mkdir -p " << shellQuote(fs::path(r.dir).parent_path().string())
         << " && t0=$(date +%s%N) && if test -e " << shellQuote(r.dir + "/config.yaml") << "; then "
         << join(trainArgs(exe, r, x.steps, true)) << "; else " << join(trainArgs(exe, r, x.steps, false))
         << "; fi >> " << shellQuote(r.log) << " 2>&1 && echo \"wall_seconds $(( ($(date +%s%N) - t0) / 1000000 ))e-3\" > "
         << shellQuote(r.marker + ".tmp") << " && mv " << shellQuote(r.marker + ".tmp") << " " << shellQuote(r.marker)
         << "; }\n";
    (void)d;
  }
  if (c.jobs_file.empty() || c.jobs_file == "-") {
    std::fputs(jobs.str().c_str(), stdout);
  } else {
    writeText(c.jobs_file, jobs.str());
    std::fprintf(stderr, "sweep: %zu jobs -> %s (e.g. `parallel -j 32 < %s`), then `%s aggregate %s`\n", runs.size(),
                 c.jobs_file.c_str(), c.jobs_file.c_str(), exe.c_str(), fs::absolute(out).string().c_str());
  }
}

}  // namespace

void addCompareCommands(CLI::App& app) {
  auto c = std::make_shared<CompareCli>();
  CLI::App* cmp = app.add_subcommand("compare", "Run an experiment (methods x seeds), resumable, then aggregate it");
  cmp->add_option("--config", c->config, "Experiment config (data/experiments/paper.yaml)")->required();
  cmp->add_option("-j,--jobs", c->jobs, "Runs at a time (default: the config's jobs, else 1)")->check(CLI::PositiveNumber);
  cmp->add_option("--out", c->out, "Results directory (default: results/CONFIG_STEM)");
  cmp->add_flag("--no-aggregate", c->no_aggregate, "Only run; `skillseq aggregate DIR` later");
  cmp->add_flag("--no-plots", c->no_plots, "Write figure data and .gp scripts but do not run gnuplot");
  cmp->add_flag("--rerun-stale", c->rerun_stale,
                "Redo runs (and plan_bench.csv) made with another git revision or other input files");
  cmp->callback([c] { runCompare(*c); });

  auto s = std::make_shared<SweepCli>();
  CLI::App* sw = app.add_subcommand("sweep", "Write one shell command per run of an experiment (for parallel or Slurm)");
  sw->add_option("--config", s->config, "Experiment config")->required();
  sw->add_option("--out", s->out, "Results directory (default: results/CONFIG_STEM)");
  sw->add_option("--emit-jobs", s->jobs_file, "Jobs file, one line per run ('-' = stdout)")->required();
  sw->callback([s] { runSweep(*s); });

  struct AggregateCli {
    std::string dir;
    bool no_plots = false;
    bool allow_mixed = false;
  };
  auto a = std::make_shared<AggregateCli>();
  CLI::App* ag = app.add_subcommand("aggregate", "Figures and summary from the finished runs of a results directory");
  ag->add_option("dir", a->dir, "Results directory (holds runs/)")->required();
  ag->add_flag("--no-plots", a->no_plots, "Do not run gnuplot");
  ag->add_flag("--allow-mixed", a->allow_mixed,
               "Aggregate runs of different git revisions or input files (summary.md says so)");
  ag->callback([a] {
    AggregateOptions o;
    o.plots = !a->no_plots;
    o.allow_mixed = a->allow_mixed;
    const int n = aggregate(a->dir, o);
    std::printf("aggregate: %d runs -> %s/summary.md, %s/summary.csv, %s/figures/\n", n, a->dir.c_str(),
                a->dir.c_str(), a->dir.c_str());
  });
}

}  // namespace skillseq::bench
