// sweep's jobs file: one self-contained, resumable shell command per run.
#include "bench/experiment/sweep.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench/experiment/experiment_config.h"
#include "bench/experiment/run_spec.h"
#include "bench/experiment/task_family.h"
#include "learning/run_lock.h"
#include "learning/agent.h"

namespace fs = std::filesystem;

namespace skillseq::bench {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void runSweep(const SweepOptions& c) {
  learning::AgentRegistry agents;
  learning::addDefaultAgents(agents);
  const Experiment x = loadExperiment(c.config, agents);
  const std::string out = c.out.empty() ? "results/" + fs::path(c.config).stem().string() : c.out;
  std::vector<std::string> results;
  const std::vector<RunSpec> runs = prepareExperimentRuns(x, out, agents, false, &results);
  const std::string exe = selfExe();
  std::ostringstream jobs;
  for (const RunSpec& r : runs) {
    // Skip if done; train (the run's lock decides: start, resume, or skip it
    // when another process holds it, exit 75); time it; write the marker last,
    // under a temporary name of this shell's own, keeping a marker already there.
    const auto join = [](const std::vector<std::string>& a) {
      std::string s;
      for (const auto& w : a) s += (s.empty() ? "" : " ") + shellQuote(w);
      return s;
    };
    const std::string marker = shellQuote(r.marker), tmp = shellQuote(r.marker + ".tmp.") + "$$";
    jobs << "test -e " << marker << " || { mkdir -p " << shellQuote(fs::path(r.dir).parent_path().string())
         << " && t0=$(date +%s%N) && " << join(trainArgs(exe, r, r.steps, false)) << " >> " << shellQuote(r.log)
         << " 2>&1; rc=$?; if test $rc -eq 0; then echo \"wall_seconds $(( ($(date +%s%N) - t0) / 1000000 ))e-3\" > "
         << tmp << " && { test -e " << marker << " && rm -f " << tmp << " || mv " << tmp << " " << marker
         << "; }; elif test $rc -eq " << learning::kRunTakenExitCode << "; then echo "
         << shellQuote("skipped: " + r.dir + " is held by another process (see " + r.log + ")")
         << " >&2; else (exit $rc); fi; }\n";
  }
  if (c.jobs_file.empty() || c.jobs_file == "-") {
    std::fputs(jobs.str().c_str(), stdout);
  } else {
    writeText(c.jobs_file, jobs.str());
    std::fprintf(stderr, "sweep: %zu jobs -> %s (e.g. `parallel -j 32 < %s`), then `%s aggregate %s`\n", runs.size(),
                 c.jobs_file.c_str(), c.jobs_file.c_str(), exe.c_str(), fs::absolute(out).string().c_str());
  }
}

}  // namespace skillseq::bench
