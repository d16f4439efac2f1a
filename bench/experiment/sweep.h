// `skillseq sweep`: an experiment's runs as one shell command each, for GNU
// parallel or a cluster scheduler; same directories and markers as compare.
#pragma once

#include <string>

namespace skillseq::bench {

struct SweepOptions {
  std::string config;     ///< Experiment config.
  std::string out;        ///< Results directory; empty: results/CONFIG_STEM.
  std::string jobs_file;  ///< One line per run; "-" or empty: stdout.
};

/// Each line skips a done run, resumes a started one, times it and writes the
/// .done marker last; `skillseq aggregate OUT` afterwards.
void runSweep(const SweepOptions& options);

}  // namespace skillseq::bench
