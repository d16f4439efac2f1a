// Training runs: the episode loop over an Environment and an Agent, the result
// files (config.yaml, episodes.csv, eval.csv), checkpoints and resuming.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "learning/agent.h"
#include "learning/environment.h"
#include "learning/evaluation.h"
#include "learning/learner_config.h"
#include "learning/provenance.h"

namespace skillseq::learning {

struct TrainOptions {
  std::string out_dir;          ///< Created if missing.
  std::uint64_t seed{1};        ///< The run seed: every stream and training scene derives from it.
  std::uint64_t steps{10000};   ///< Budget of environment steps (skill executions); > 0.
  bool resume{false};           ///< Continue from out_dir's checkpoint (or restart if it has none).
  bool overwrite{false};        ///< Start over even if out_dir holds a run.
  /// Stop after this many episodes of this call, as if killed: no checkpoint,
  /// files left as they are (exposed for testing; 0 = run to the budget).
  std::uint64_t stop_after_episodes{0};
  std::ostream* progress{nullptr};  ///< Progress lines (the CLI passes stderr); null = quiet.
};

struct TrainResult {
  std::uint64_t episodes{0};  ///< Training episodes so far (the whole run).
  std::uint64_t steps{0};     ///< Environment steps so far.
  bool finished{false};       ///< The budget was reached.
  std::optional<EvalResult> last_eval;  ///< The last evaluation of this call.
  double wall_seconds{0.0};   ///< Measured, never decisive.
};

/// The scene seed of training episode `episode` (1-based): FNV/splitmix-hashed
/// from the run seed, with bit 63 set so it never equals an evaluation seed.
std::uint64_t trainingSceneSeed(std::uint64_t run_seed, std::uint64_t episode);

/// The agent's root stream for a run seed: Rng(seed).fork("agent").
Rng agentStream(std::uint64_t run_seed);

/// An environment for config.environment (TaskEnv adapter or ToyEnv).
std::unique_ptr<Environment> makeEnvironment(const LearnerConfig& config);

/// Runs or resumes a training run. Writes, line by line and flushed:
/// out_dir/config.yaml, episodes.csv, eval.csv, sources.csv (positive samples by
/// the source of their theta and skill), and checkpoint.txt every
/// config.checkpoint_every episodes and at the end. A resumed run truncates the
/// CSVs to the checkpoint's sizes and continues: its files equal an
/// uninterrupted run's byte for byte.
/// @throws Error if out_dir holds a run and neither resume nor overwrite is set.
TrainResult train(const LearnerConfig& config, const TrainOptions& options, Environment& env,
                  const AgentRegistry& agents);

/// A run directory's config.yaml: the learner config and the `run:` section.
struct RunInfo {
  LearnerConfig config;
  std::uint64_t seed{0};
  std::uint64_t steps{0};
  std::string git_revision;
  Provenance provenance;  ///< Revision, dirty flag and input hashes (empty for older runs).
};
/// @throws ConfigError for a missing or bad config.yaml.
RunInfo readRunInfo(const std::string& dir, const std::vector<std::string>& methods = {});
/// A run's config.yaml by its path (wherever it was copied). @throws ConfigError.
RunInfo readRunConfig(const std::string& path, const std::vector<std::string>& methods = {});

/// An agent restored from a run's latest checkpoint.
struct LoadedRun {
  RunInfo info;
  std::unique_ptr<Agent> agent;
  std::uint64_t episodes{0};
  std::uint64_t steps{0};
};
/// @throws Error if the run has no checkpoint yet.
LoadedRun loadRun(const std::string& dir, const EnvSpec& spec, const AgentRegistry& agents);

std::string checkpointPath(const std::string& dir);  ///< dir/checkpoint.txt

/// A wall time for progress lines: "42s", "3m07s", "2h05m"; "?" when negative, NaN or
/// past 1e8 s (an ETA with no rate yet).
std::string formatDuration(double seconds);

}  // namespace skillseq::learning
