// What a caller asks of a run directory (start, resume, start over), resolved
// into a learner config and train options by one rule for `skillseq train` and
// Python's skillseq.train. Call it holding the run's DirLock: the directory's
// state is read after the lock is taken, never before.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "learning/agent.h"
#include "learning/learner_config.h"
#include "learning/trainer.h"

namespace skillseq::learning {

struct RunRequest {
  std::string out;             ///< The run directory.
  std::string config;          ///< Learner config used to start a run.
  bool config_given{false};    ///< With resume: must name the config the run started from.
  std::string method;          ///< "" = the config's method.
  std::uint64_t seed{1};
  bool seed_given{false};      ///< With resume: must equal the run's seed.
  std::uint64_t steps{10000};
  bool steps_given{false};     ///< With resume: must equal the run's budget.
  /// Continue the run in `out`; if `out` holds no run yet (no config.yaml),
  /// start it from config/method/seed/steps. Compare and sweep job lines always
  /// ask this, so whichever process gets the lock first starts the run.
  bool resume{false};
  bool overwrite{false};       ///< Start over even if `out` holds a run.
  bool rerun_stale{false};     ///< With resume: start a stale run over instead of refusing it.
};

struct ResolvedRun {
  LearnerConfig config;
  TrainOptions options;
  /// A resumed run whose checkpoint is already at its budget: train() would do nothing.
  bool already_finished{false};
};

/// @throws Error/ConfigError naming the flag that contradicts the run's
///   config.yaml, a stale run (without rerun_stale), or a bad config.
ResolvedRun resolveRun(const RunRequest& request, const AgentRegistry& agents, std::ostream* notes);

}  // namespace skillseq::learning
