#include "learning/trainer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/provenance.h"
#include "learning/revision.h"
#include "learning/task_environment.h"
#include "learning/toy_env.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace skillseq::learning {
namespace fs = std::filesystem;
namespace {

// The CSV headers, with one column per stage of the task (K of them):
// episodes.csv's samples_1..K, sources.csv's theta_explored_k and skill_explored_k
// (positive samples per stage whose theta (skill) came from exploration,
// cumulative, one row per episode beside episodes.csv, whose samples_k are the
// totals), eval.csv's success_1..K.
std::string perStage(const std::string& prefix, int stages) {
  std::string out;
  for (int k = 1; k <= stages; ++k) out += (k > 1 ? "," : "") + prefix + std::to_string(k);
  return out;
}
std::string episodesHeader(int stages) {
  return "episode,env_steps,return,stage,explored,steps,invalid,collisions,end_reason," + perStage("samples_", stages) +
         ",solver_messages,diverged\n";
}
std::string sourcesHeader(int stages) {
  return "episode,env_steps," + perStage("theta_explored_", stages) + "," + perStage("skill_explored_", stages) + "\n";
}
std::string evalHeader(int stages) { return "env_steps,episode," + perStage("success_", stages) + ",mean_return,mean_steps\n"; }
/// One row per scene of every evaluation (eval.csv's rows are their means):
/// seed-by-scene analyses and scene-level pairing read this.
constexpr const char* kEvalScenesHeader = "env_steps,episode,scene_seed,stage,return,steps\n";
/// 2: the checkpoint also records eval_scenes.csv's size (format 1 predates that file).
constexpr const char* kCheckpointFormat = "skillseq-checkpoint-2";

/// An append-only CSV file, flushed after every line, that knows its size.
class CsvFile {
 public:
  CsvFile(const std::string& path, std::uint64_t keep_bytes, const std::string& header) : path_(path) {
    if (keep_bytes == 0) {
      file_ = std::fopen(path.c_str(), "wb");
      if (!file_) throw Error(path + ": cannot write");
      write(header);
      return;
    }
    std::error_code ec;
    const std::uint64_t size = fs::file_size(path, ec);
    if (ec || size < keep_bytes) throw Error(path + ": shorter than the checkpoint says; cannot resume");
    fs::resize_file(path, keep_bytes);
    file_ = std::fopen(path.c_str(), "ab");
    if (!file_) throw Error(path + ": cannot append");
    size_ = keep_bytes;
  }
  ~CsvFile() {
    if (file_) std::fclose(file_);
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  void write(const std::string& line) {
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
      throw Error(path_ + ": write failed");
    size_ += line.size();
  }
  std::uint64_t size() const { return size_; }

 private:
  std::string path_;
  std::FILE* file_{nullptr};
  std::uint64_t size_{0};
};

std::string num(double v) { return formatNumber(v); }

/// Everything the loop carries between episodes besides the agent.
struct RunState {
  std::uint64_t episode{0};
  std::uint64_t env_steps{0};
  std::uint64_t next_eval{0};
  bool has_eval{false};
  std::uint64_t last_eval_steps{0};
  std::uint64_t episodes_bytes{0};
  std::uint64_t eval_bytes{0};
  std::uint64_t sources_bytes{0};
  std::uint64_t eval_scenes_bytes{0};
};

void writeCheckpoint(const std::string& dir, const LearnerConfig& config, const TrainOptions& o, const RunState& s,
                     const Agent& agent) {
  const std::string path = checkpointPath(dir);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(tmp + ": cannot write");
    CheckpointWriter w(out);
    out << kCheckpointFormat << '\n';
    w.token("method", config.method);
    w.u64("seed", o.seed);
    w.u64("budget", o.steps);
    w.u64("episode", s.episode);
    w.u64("env_steps", s.env_steps);
    w.u64("next_eval", s.next_eval);
    w.u64("has_eval", s.has_eval ? 1 : 0);
    w.u64("last_eval_steps", s.last_eval_steps);
    w.u64("episodes_csv_bytes", s.episodes_bytes);
    w.u64("eval_csv_bytes", s.eval_bytes);
    w.u64("sources_csv_bytes", s.sources_bytes);
    w.u64("eval_scenes_csv_bytes", s.eval_scenes_bytes);
    agent.save(w);
    out << "end\n";
    out.flush();
    if (!out) throw Error(tmp + ": write failed");
  }
  fs::rename(tmp, path);
}

std::string configYaml(const LearnerConfig& config, const TrainOptions& o) {
  // Provenance: the binary's revision and the hashes of the input files (learning/provenance.h).
  const Provenance provenance = currentProvenance(config);
  std::ostringstream y;
  y << "# skillseq train: the resolved configuration of this run; `train --config` takes it as a learner config\n"
       "# (the run: section, this run's record, is ignored there: give --seed and --steps).\n";
  y << "run:\n";
  y << "  seed: " << o.seed << "\n";
  y << "  steps: " << o.steps << "\n";
  y << "  git_revision: " << provenance.git_revision << "\n";
  y << provenanceYaml(provenance);
  y << "  config: \"" << config.source << "\"\n";
  y << config.toYaml();
  return y.str();
}

}  // namespace

std::string formatDuration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

std::string checkpointPath(const std::string& dir) { return (fs::path(dir) / "checkpoint.txt").string(); }

std::uint64_t trainingSceneSeed(std::uint64_t run_seed, std::uint64_t episode) {
  return Rng(run_seed).fork("train-scenes").fork(episode).nextU64() | (1ULL << 63);
}

Rng agentStream(std::uint64_t run_seed) { return Rng(run_seed).fork("agent"); }

std::unique_ptr<Environment> makeEnvironment(const LearnerConfig& config) {
  if (config.environment.kind == "toy") return std::make_unique<ToyEnv>(config.environment.toy);
  return std::make_unique<TaskEnvironment>(skills::TaskConfig::load(config.taskPath()));
}

TrainResult train(const LearnerConfig& config, const TrainOptions& o, Environment& env, const AgentRegistry& agents) {
  config.validate();
  if (o.steps == 0) throw Error("the step budget must be > 0");
  if (o.out_dir.empty()) throw Error("no output directory");
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  const std::string config_path = (dir / "config.yaml").string();
  const std::string episodes_path = (dir / "episodes.csv").string();
  const std::string eval_path = (dir / "eval.csv").string();
  const std::string sources_path = (dir / "sources.csv").string();
  const std::string eval_scenes_path = (dir / "eval_scenes.csv").string();
  const std::string ckpt_path = checkpointPath(o.out_dir);

  std::unique_ptr<Agent> agent = agents.make(config, env.spec(), agentStream(o.seed));
  RunState s;
  const bool has_run = fs::exists(config_path) || fs::exists(episodes_path) || fs::exists(ckpt_path);
  bool restored = false;
  if (o.resume && fs::exists(ckpt_path)) {
    std::ifstream in(ckpt_path, std::ios::binary);
    std::string format;
    std::getline(in, format);
    if (format == "skillseq-checkpoint-1")
      throw Error(ckpt_path + ": written by an older skillseq (checkpoint format 1, before eval_scenes.csv); "
                              "start the run over (--overwrite, or --rerun-stale with --resume)");
    if (format != kCheckpointFormat) throw Error(ckpt_path + ": not a skillseq checkpoint");
    CheckpointReader r(in, ckpt_path);
    const std::string method = r.token("method");
    if (method != config.method) r.fail("the run is of method '" + method + "', not '" + config.method + "'");
    if (r.u64("seed") != o.seed) r.fail("the run has another seed");
    if (r.u64("budget") != o.steps) r.fail("the run has another step budget");
    s.episode = r.u64("episode");
    s.env_steps = r.u64("env_steps");
    s.next_eval = r.u64("next_eval");
    s.has_eval = r.u64("has_eval") != 0;
    s.last_eval_steps = r.u64("last_eval_steps");
    s.episodes_bytes = r.u64("episodes_csv_bytes");
    s.eval_bytes = r.u64("eval_csv_bytes");
    s.sources_bytes = r.u64("sources_csv_bytes");
    s.eval_scenes_bytes = r.u64("eval_scenes_csv_bytes");
    agent->load(r);
    r.line("end");
    restored = true;
  } else if (!o.resume && has_run && !o.overwrite) {
    throw Error(o.out_dir + " already holds a run; use --resume to continue it or --overwrite to start over");
  }
  if (!restored) {
    s = RunState{};
    s.next_eval = config.eval.every;
    fs::remove(ckpt_path);
  }
  if (!(o.resume && fs::exists(config_path))) {
    // Written whole or not at all (tmp + rename): a kill never leaves half a config.yaml.
    const std::string tmp = config_path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << configYaml(config, o);
      if (!out.flush()) throw Error(config_path + ": write failed");
    }
    fs::rename(tmp, config_path);
  }
  const int stages = env.spec().num_stages;
  CsvFile episodes(episodes_path, s.episodes_bytes, episodesHeader(stages));
  CsvFile evals(eval_path, s.eval_bytes, evalHeader(stages));
  CsvFile sources(sources_path, s.sources_bytes, sourcesHeader(stages));
  CsvFile eval_scenes(eval_scenes_path, s.eval_scenes_bytes, kEvalScenesHeader);

  const std::vector<std::uint64_t> eval_seeds = evalSeeds(config.eval.seed_base, config.eval.episodes);
  TrainResult result;
  const std::uint64_t start_steps = s.env_steps;
  std::uint64_t session_episodes = 0;
  // Progress-batch statistics (wall time and training episodes since the last line).
  auto batch_t0 = std::chrono::steady_clock::now();
  std::uint64_t batch_episodes = 0, batch_steps = 0;
  std::vector<int> batch_reached(static_cast<std::size_t>(stages), 0);
  std::optional<EvalResult> last_eval;

  const auto progress_line = [&](bool final) {
    if (!o.progress) return;
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - batch_t0).count();
    const double session = std::chrono::duration<double>(now - t0).count();
    const double sps = session > 0 ? (s.env_steps - start_steps) / session : 0.0;
    char buf[512];
    std::snprintf(buf, sizeof buf, "train %s: episode %llu, steps %llu/%llu, %.2f episodes/s, %.1f steps/s",
                          config.method.c_str(), static_cast<unsigned long long>(s.episode),
                          static_cast<unsigned long long>(s.env_steps), static_cast<unsigned long long>(o.steps),
                          dt > 0 ? batch_episodes / dt : 0.0, dt > 0 ? batch_steps / dt : 0.0);
    std::string line = buf;
    const auto fraction = [&line](double v) {
      char f[32];
      std::snprintf(f, sizeof f, " %.2f", v);
      line += f;
    };
    if (batch_episodes > 0) {
      line += ", stage success (last " + std::to_string(batch_episodes) + ")";
      for (int r : batch_reached) fraction(static_cast<double>(r) / batch_episodes);
    }
    if (last_eval) {
      line += ", eval";
      for (double v : last_eval->stage_success) fraction(v);
    }
    if (final) line += ", done in " + formatDuration(session);
    else line += ", ETA " + formatDuration(sps > 0 ? (o.steps - s.env_steps) / sps : -1);
    *o.progress << line << std::endl;
    batch_t0 = now;
    batch_episodes = batch_steps = 0;
    batch_reached.assign(batch_reached.size(), 0);
  };

  const auto run_eval = [&] {
    const std::unique_ptr<Policy> policy = agent->greedyPolicy();
    EvalResult e = evaluate(*policy, env, eval_seeds);
    std::string row = std::to_string(s.env_steps);
    const auto field = [&row](const std::string& f) {
      row += ',';
      row += f;
    };
    field(std::to_string(s.episode));
    for (double v : e.stage_success) field(num(v));
    field(num(e.mean_return));
    field(num(e.mean_steps));
    row += '\n';
    std::string scenes;
    for (const EpisodeOutcome& r : e.outcomes)
      scenes += std::to_string(s.env_steps) + ',' + std::to_string(s.episode) + ',' + std::to_string(r.seed) + ',' +
                std::to_string(r.stage) + ',' + num(r.ret) + ',' + std::to_string(r.steps) + '\n';
    eval_scenes.write(scenes);
    evals.write(row);
    s.has_eval = true;
    s.last_eval_steps = s.env_steps;
    last_eval = e;
  };

  while (s.env_steps < o.steps) {
    if (o.stop_after_episodes > 0 && session_episodes >= o.stop_after_episodes) break;
    ++s.episode;
    ++session_episodes;
    Observation obs = env.reset(trainingSceneSeed(o.seed, s.episode));
    const std::string explored = agent->beginEpisode();
    double ret = 0.0;
    int steps = 0, invalid = 0, collisions = 0, stage = 0;
    int solver_messages = 0;  // physics warnings of the episode (EnvStep counts since reset)
    bool diverged = false;
    bool truncated = false;
    std::string end_reason;
    for (;;) {
      const Decision d = agent->act(obs);
      const EnvStep st = env.step(d.action.skill, d.action.x, d.action.y);
      agent->observe(obs, d, st);
      obs = st.observation;
      ++s.env_steps;
      ++steps;
      ret += st.reward;
      invalid += st.invalid ? 1 : 0;
      collisions += st.collision ? 1 : 0;
      stage = st.stage;
      solver_messages = std::max(solver_messages, st.solver_messages);
      diverged = diverged || st.diverged;
      if (st.done) {
        end_reason = st.end_reason;
        break;
      }
      if (s.env_steps >= o.steps) {
        truncated = true;
        end_reason = "budget";
        break;
      }
    }
    agent->endEpisode(truncated);
    const auto samples = agent->positiveSamples();
    std::string row = std::to_string(s.episode);
    for (const std::string& f : {std::to_string(s.env_steps), num(ret), std::to_string(stage), explored,
                                 std::to_string(steps), std::to_string(invalid), std::to_string(collisions),
                                 end_reason}) {
      row += ',';
      row += f;
    }
    for (std::uint64_t c : samples) {
      row += ',';
      row += std::to_string(c);
    }
    row += ',' + std::to_string(solver_messages) + ',' + (diverged ? "1" : "0");
    row += '\n';
    episodes.write(row);
    const SampleCounts by_source = agent->positiveSampleSources();
    std::string src = std::to_string(s.episode) + ',' + std::to_string(s.env_steps);
    for (const auto* counts : {&by_source.theta_explored, &by_source.skill_explored})
      for (std::uint64_t c : *counts) src += ',' + std::to_string(c);
    sources.write(src + '\n');

    ++batch_episodes;
    batch_steps += static_cast<std::uint64_t>(steps);
    for (int k = 0; k < stage; ++k) ++batch_reached[static_cast<std::size_t>(k)];

    const bool at_end = s.env_steps >= o.steps;
    if (config.eval.every > 0 && s.env_steps >= s.next_eval) {
      run_eval();
      s.next_eval = (s.env_steps / config.eval.every + 1) * config.eval.every;
    }
    if (at_end && !(s.has_eval && s.last_eval_steps == s.env_steps)) run_eval();
    s.episodes_bytes = episodes.size();
    s.eval_bytes = evals.size();
    s.sources_bytes = sources.size();
    s.eval_scenes_bytes = eval_scenes.size();
    if (at_end || s.episode % static_cast<std::uint64_t>(config.checkpoint_every) == 0)
      writeCheckpoint(o.out_dir, config, o, s, *agent);
    if (at_end || s.episode % static_cast<std::uint64_t>(config.progress_every) == 0) progress_line(at_end);
  }
  result.episodes = s.episode;
  result.steps = s.env_steps;
  result.finished = s.env_steps >= o.steps;
  result.last_eval = last_eval;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

RunInfo readRunInfo(const std::string& dir, const std::vector<std::string>& methods) {
  const std::string path = (fs::path(dir) / "config.yaml").string();
  if (!fs::exists(path)) throw ConfigError(path + ": no such file (not a training run directory?)");
  return readRunConfig(path, methods);
}

RunInfo readRunConfig(const std::string& path, const std::vector<std::string>& methods) {
  ConfigMap map = ConfigMap::loadFile(path);
  RunInfo info;
  ConfigMap run = map.section("run");
  run.read("seed", info.seed);
  run.read("steps", info.steps);
  info.provenance = readProvenance(run);
  info.git_revision = info.provenance.git_revision;
  std::string source;
  run.read("config", source);
  info.config = LearnerConfig::read(map, fs::path(path).parent_path().string(), methods);
  map.finish();
  info.config.source = source;
  return info;
}

LoadedRun loadRun(const std::string& dir, const EnvSpec& spec, const AgentRegistry& agents) {
  LoadedRun run;
  run.info = readRunInfo(dir, agents.names());
  const std::string path = checkpointPath(dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": no checkpoint yet (the run has not reached checkpoint.every episodes)");
  std::string format;
  std::getline(in, format);
  // Format 1 (no eval_scenes.csv) still loads: a policy is a policy.
  const bool format1 = format == "skillseq-checkpoint-1";
  if (format != kCheckpointFormat && !format1) throw Error(path + ": not a skillseq checkpoint");
  CheckpointReader r(in, path);
  r.token("method");
  const std::uint64_t seed = r.u64("seed");
  r.u64("budget");
  run.episodes = r.u64("episode");
  run.steps = r.u64("env_steps");
  for (const char* key :
       {"next_eval", "has_eval", "last_eval_steps", "episodes_csv_bytes", "eval_csv_bytes", "sources_csv_bytes"})
    r.u64(key);
  if (!format1) r.u64("eval_scenes_csv_bytes");
  run.agent = agents.make(run.info.config, spec, agentStream(seed));
  run.agent->load(r);
  r.line("end");
  return run;
}

}  // namespace skillseq::learning
