// `skillseq compare`: every run of an experiment as a child process, at most
// `jobs` at a time, resumable, with progress on stderr, then the aggregation.
#pragma once

#include <string>

namespace skillseq::bench {

struct CompareOptions {
  std::string config;    ///< Experiment config.
  std::string out;       ///< Results directory; empty: results/CONFIG_STEM.
  int jobs = 0;          ///< Runs at a time; 0: the config's `jobs`.
  bool aggregate = true;
  bool plots = true;
  bool rerun_stale = false;
  bool wait = false;     ///< Wait for runs another process holds (default: skip them).
};

/// Runs what is not done (resuming started runs), then aggregates.
/// @throws skillseq::ConfigError before any run for a bad config; skillseq::Error
///   listing the failed runs at the end (the others are kept).
void runCompare(const CompareOptions& options);

}  // namespace skillseq::bench
