// compare's process pool: fork/exec one `skillseq train` per run, markers, progress and ETA.
#include "bench/experiment/compare.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench/experiment/experiment_config.h"
#include "bench/experiment/run_spec.h"
#include "bench/experiment/task_family.h"
#include "bench/report/family_summary.h"
#include "bench/report/aggregate.h"
#include "bench/report/verdict.h"
#include "learning/agent.h"
#include "learning/run_lock.h"
#include "learning/trainer.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

void runCompare(const CompareOptions& c) {
  learning::AgentRegistry agents;
  learning::addDefaultAgents(agents);
  const Experiment x = loadExperiment(c.config, agents);  // every config error stops here
  const std::string out = c.out.empty() ? "results/" + fs::path(c.config).stem().string() : c.out;
  std::vector<std::string> results;  // OUT, or OUT/TASK for each task of a family
  const std::vector<RunSpec> runs = prepareExperimentRuns(x, out, agents, c.rerun_stale, &results);
  checkStaleRuns(runs, c.rerun_stale, agents);
  const int jobs = c.jobs > 0 ? c.jobs : x.jobs;
  const std::string exe = selfExe();

  std::vector<const RunSpec*> queue;
  std::size_t done = 0;
  for (const RunSpec& r : runs) {
    if (fs::exists(r.marker)) ++done;
    else queue.push_back(&r);
  }
  std::uint64_t total_steps = 0;
  for (const RunSpec& r : runs) total_steps += r.steps;
  if (x.tasks.empty())
    std::fprintf(stderr, "compare: %zu runs (%zu variants, up to %zu seeds each, %llu steps per run), %zu already done, %d at a time -> %s\n",
                 runs.size(), x.variants.size(), x.allSeeds().size(), static_cast<unsigned long long>(x.steps), done,
                 jobs, out.c_str());
  else
    std::fprintf(stderr, "compare: %zu runs (%zu tasks x %zu variants, up to %zu seeds each, %llu steps in all), %zu already done, %d at a time -> %s/TASK\n",
                 runs.size(), x.tasks.size(), x.variants.size(), x.allSeeds().size(),
                 static_cast<unsigned long long>(total_steps), done, jobs, out.c_str());
  struct Child {
    const RunSpec* run;
    std::chrono::steady_clock::time_point t0;
  };
  std::map<pid_t, Child> running;
  std::vector<std::string> failed;
  std::size_t skipped = 0;  // runs another process held (their train exited kRunTakenExitCode)
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t base_steps = 0;  // steps already in the files at start
  for (const RunSpec& r : runs) base_steps += fs::exists(r.marker) ? r.steps : runSteps(r.dir);
  const bool tty = isatty(STDERR_FILENO);
  auto last_line = t0 - std::chrono::hours(1);
  std::size_t next = 0;

  const auto progress = [&](bool final) {
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_line < std::chrono::seconds(tty ? 1 : 30)) return;
    last_line = now;
    std::uint64_t steps = 0;
    for (const RunSpec& r : runs) steps += fs::exists(r.marker) ? r.steps : std::min(r.steps, runSteps(r.dir));
    const double el = std::chrono::duration<double>(now - t0).count();
    const double rate = el > 0 ? (steps - std::min(steps, base_steps)) / el : 0.0;
    std::fprintf(stderr, "%scompare: %zu/%zu runs done, %zu running, %llu/%llu steps, %.1f steps/s, %s %s%s",
                 tty ? "\r\033[K" : "", done, runs.size(), running.size(), static_cast<unsigned long long>(steps),
                 static_cast<unsigned long long>(total_steps), rate, final ? "elapsed" : "ETA",
                 learning::formatDuration(final ? el : (rate > 0 ? (total_steps - steps) / rate : -1)).c_str(),
                 tty && !final ? "" : "\n");
    std::fflush(stderr);
  };

  while (next < queue.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < queue.size()) {
      const RunSpec* r = queue[next++];
      const std::vector<std::string> args = trainArgs(exe, *r, r->steps, c.wait);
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
        // The marker is written last: a run is done only once it exists. Its
        // temporary name is this process's own, and a marker another process
        // wrote first (it trained the run; ours found it finished) is kept.
        const std::string tmp = ch.run->marker + ".tmp." + std::to_string(::getpid());
        {
          std::ofstream m(tmp, std::ios::trunc);
          m << "wall_seconds " << wall << "\nsteps " << ch.run->steps << "\n";
        }
        if (fs::exists(ch.run->marker)) fs::remove(tmp);
        else fs::rename(tmp, ch.run->marker);
        ++done;
      } else if (WIFEXITED(status) && WEXITSTATUS(status) == learning::kRunTakenExitCode) {
        ++skipped;
        std::fprintf(stderr, "%scompare: run %s seed %llu skipped: another process holds it (see %s)\n",
                     tty ? "\r\033[K" : "", ch.run->variant.c_str(), static_cast<unsigned long long>(ch.run->seed),
                     ch.run->log.c_str());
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
  if (skipped > 0)
    std::fprintf(stderr, "compare: %zu run(s) were held by another process and are left to it; the summary has "
                 "the runs finished by now (`skillseq aggregate %s` once they end, or compare --wait)\n", skipped,
                 out.c_str());
  if (c.aggregate && done > 0) {
    // One aggregation of OUT at a time (another compare may end now too).
    const learning::DirLock lock(out, "aggregate.lock", true, &std::cerr);
    AggregateOptions o;
    o.plots = c.plots;
    if (x.tasks.empty()) {
      ResultsRuns aggregated;
      const int n = aggregate(out, o, &aggregated);
      std::printf("compare: aggregated %d runs -> %s/summary.md, %s/summary.csv, %s/figures/\n", n, out.c_str(),
                  out.c_str(), out.c_str());
      std::fputs(closingLines(out, aggregated, displayExe()).c_str(), stdout);
    } else {
      const int n = aggregateFamily(out, o);
      std::printf("compare: aggregated %d runs of %zu tasks -> %s/TASK/summary.md, %s/family.md, %s/family.csv, "
                  "%s/figures/family_success.png\n",
                  n, x.tasks.size(), out.c_str(), out.c_str(), out.c_str(), out.c_str());
    }
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += "\n  " + f;
    throw Error(std::to_string(failed.size()) + " run(s) failed (rerun compare to retry them):" + list);
  }
}

}  // namespace skillseq::bench
