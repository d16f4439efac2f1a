#include "learning/run_request.h"

#include <filesystem>
#include <fstream>

#include "learning/checkpoint.h"
#include "learning/provenance.h"
#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::learning {
namespace fs = std::filesystem;
namespace {

std::string samePath(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal().string() : c.string();
}

/// The checkpoint's step count is at its budget (checkpoint.txt's first lines:
/// format, method, seed, budget, episode, env_steps).
bool checkpointAtBudget(const std::string& dir) {
  const std::string path = checkpointPath(dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string format;
  std::getline(in, format);
  CheckpointReader r(in, path);
  r.token("method");
  r.u64("seed");
  const std::uint64_t budget = r.u64("budget");
  r.u64("episode");
  return r.u64("env_steps") >= budget;
}

/// A learner config file, or a run's config.yaml: its run: section records that
/// run (seed, steps, provenance) and sets nothing for this one.
LearnerConfig loadTrainConfig(const std::string& path, const std::vector<std::string>& methods) {
  if (!ConfigMap::loadFile(path).has("run")) return LearnerConfig::load(path, methods);
  LearnerConfig c = readRunConfig(path, methods).config;
  c.source = path;
  return c;
}

}  // namespace

ResolvedRun resolveRun(const RunRequest& q, const AgentRegistry& agents, std::ostream* notes) {
  ResolvedRun out;
  TrainOptions& o = out.options;
  o.out_dir = q.out;
  o.resume = q.resume;
  o.overwrite = q.overwrite;
  const bool has_run = fs::exists(fs::path(q.out) / "config.yaml");
  if (q.resume && has_run) {
    // The run's own config.yaml decides everything; flags may only repeat it.
    const RunInfo info = readRunInfo(q.out, agents.names());
    out.config = info.config;
    o.seed = info.seed;
    o.steps = info.steps;
    const std::string where = "--resume: the run in " + q.out;
    if (!q.method.empty() && q.method != out.config.method)
      throw Error(where + " is of method " + out.config.method + ", not " + q.method);
    if (q.seed_given && q.seed != o.seed) throw Error(where + " has seed " + std::to_string(o.seed));
    if (q.steps_given && q.steps != o.steps)
      throw Error(where + " has a budget of " + std::to_string(o.steps) + " steps");
    if (q.config_given && samePath(q.config) != samePath(info.config.source))
      throw Error(where + " was started from " + info.config.source + ", not " + q.config);
    // A run continues only with the revision and inputs it started with.
    const std::string stale = provenanceDifference(info.provenance, currentProvenance(out.config));
    if (!stale.empty()) {
      if (!q.rerun_stale)
        throw Error(where + " is stale: " + stale +
                    "; rerun it from the start with --rerun-stale (or --overwrite with its config)");
      if (notes) *notes << "train: " << q.out << " is stale (" << stale << "); starting it over" << std::endl;
      o.resume = false;
      o.overwrite = true;
      return out;
    }
    out.already_finished = checkpointAtBudget(q.out);
    return out;
  }
  if (q.resume && !(q.config_given || !q.method.empty() || q.seed_given || q.steps_given))
    throw ConfigError((fs::path(q.out) / "config.yaml").string() +
                      ": no such file (not a training run directory?); to start the run there instead, "
                      "give --config, --method, --seed or --steps with --resume");
  out.config = loadTrainConfig(q.config, agents.names());
  if (!q.method.empty()) {
    agents.require(q.method);
    out.config.method = q.method;
  }
  o.seed = q.seed;
  o.steps = q.steps;
  return out;
}

}  // namespace skillseq::learning
