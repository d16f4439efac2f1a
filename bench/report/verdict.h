// The lines a results directory ends with: where its figures are, one line on
// what learned and how far, and the command that shows an episode in 3D.
#pragma once

#include <string>

#include "bench/report/aggregate.h"

namespace skillseq::bench {

/// "verdict: ...": the variant with the highest final stage-4 success (mean
/// over its seeds; ties: the furthest stage, then experiment order) and how
/// far it got, beside the others' stage 4, with seeds, budget and scenes.
/// When no variant closed the drawer over the block, says which got furthest.
std::string verdictLine(const ResultsRuns& runs);

/// Three lines ("figures: ...", the verdict, "watch: ..."), the watch command
/// recording the best variant's first seed on its first evaluation scene.
/// `exe` is how the user calls the program (e.g. build/bin/skillseq).
std::string closingLines(const std::string& results_dir, const ResultsRuns& runs, const std::string& exe);

}  // namespace skillseq::bench
