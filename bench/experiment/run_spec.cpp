// An experiment's run directories and resolved configs, and the stale-run check behind resume.
#include "bench/experiment/run_spec.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "bench/experiment/planner_ablation.h"
#include "learning/learner_config.h"
#include "learning/provenance.h"
#include "learning/run_lock.h"
#include "learning/trainer.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

std::string selfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the skillseq binary (/proc/self/exe)");
  return p.string();
}

std::string displayExe() {
  const std::string exe = selfExe();
  std::error_code ec;
  const fs::path rel = fs::relative(exe, fs::current_path(ec), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return exe;
  return rel.string();
}

namespace {

/// Writes OUT/configs/VARIANT.yaml (and VARIANT.task.yaml for a planner
/// variant), checks it loads, and returns its path.
std::string writeVariantConfig(const Experiment& x, const Variant& v, const std::string& out,
                               const learning::AgentRegistry& agents) {
  const fs::path cdir = fs::path(out) / "configs";
  fs::create_directories(cdir);
  const learning::LearnerConfig base = learning::LearnerConfig::load(x.learner, agents.names());
  std::string own_task;
  YAML::Node y = mergedVariantLearner(x, &v, &own_task);
  // environment.task: absolute, or a rewritten copy for a planner variant.
  std::string task = own_task.empty() ? base.taskPath() : own_task;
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

}  // namespace

std::vector<RunSpec> prepareRuns(const Experiment& x, const std::string& out, const learning::AgentRegistry& agents,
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
      r.steps = x.steps;
      r.dir = abs_out + "/runs/" + r.variant + "/seed" + std::to_string(seed);
      r.marker = r.dir + ".done";
      r.log = abs_out + "/logs/" + r.variant + "_seed" + std::to_string(seed) + ".log";
      runs.push_back(r);
    }
  fs::create_directories(abs_out + "/logs");
  return runs;
}

std::vector<std::string> trainArgs(const std::string& exe, const RunSpec& r, std::uint64_t steps, bool wait) {
  std::vector<std::string> args = {exe,          "train",   "--resume", "--config",
                                   r.config,     "--method", r.method,  "--seed",
                                   std::to_string(r.seed), "--steps", std::to_string(steps), "--out",
                                   r.dir,        "--quiet"};
  if (wait) args.push_back("--wait");
  return args;
}

bool startedRun(const RunSpec& r) { return fs::exists(r.dir + "/config.yaml"); }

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
      try {
        const learning::DirLock lock(r.dir, learning::kRunLockName, false, &std::cerr);
        std::fprintf(stderr, "compare: %s seed %llu is stale (%s); running it again\n", r.variant.c_str(),
                     static_cast<unsigned long long>(r.seed), why.c_str());
        for (const auto& entry : fs::directory_iterator(r.dir))
          if (entry.path().filename() != learning::kRunLockName) fs::remove_all(entry.path());
        fs::remove(r.marker);
      } catch (const learning::RunTakenError& e) {
        std::fprintf(stderr, "compare: %s seed %llu is stale but %s; left alone\n", r.variant.c_str(),
                     static_cast<unsigned long long>(r.seed), e.what());
      }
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

}  // namespace skillseq::bench
