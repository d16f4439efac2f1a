// `skillseq compare`, `sweep` and `aggregate`: the experiment commands' options.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/experiment/compare.h"
#include "bench/report/family_summary.h"
#include "bench/experiment/sweep.h"
#include "bench/experiment/run_spec.h"
#include "bench/report/aggregate.h"
#include "bench/report/verdict.h"
#include "learning/run_lock.h"

namespace skillseq::bench {

void addCompareCommands(CLI::App& app) {
  struct CompareCli {
    CompareOptions o;
    bool no_aggregate = false;
    bool no_plots = false;
  };
  auto c = std::make_shared<CompareCli>();
  CLI::App* cmp = app.add_subcommand("compare", "Run an experiment (methods x seeds), resumable, then aggregate it");
  cmp->add_option("--config", c->o.config, "Experiment config (data/experiments/paper.yaml)")->required();
  cmp->add_option("-j,--jobs", c->o.jobs, "Runs at a time (default: the config's jobs, else 1)")->check(CLI::PositiveNumber);
  cmp->add_option("--out", c->o.out, "Results directory (default: results/CONFIG_STEM)");
  cmp->add_flag("--no-aggregate", c->no_aggregate, "Only run; `skillseq aggregate DIR` later");
  cmp->add_flag("--no-plots", c->no_plots, "Write figure data and .gp scripts but do not run gnuplot");
  cmp->add_flag("--rerun-stale", c->o.rerun_stale,
                "Redo runs (and plan_bench.csv) made with another git revision or other input files");
  cmp->add_flag("--wait", c->o.wait,
                "Wait for runs another process holds (their run.lock) instead of skipping them");
  cmp->callback([c] {
    CompareOptions o = c->o;
    o.aggregate = !c->no_aggregate;
    o.plots = !c->no_plots;
    runCompare(o);
  });

  auto s = std::make_shared<SweepOptions>();
  CLI::App* sw = app.add_subcommand("sweep", "Write one shell command per run of an experiment (for parallel or Slurm)");
  sw->add_option("--config", s->config, "Experiment config")->required();
  sw->add_option("--out", s->out, "Results directory (default: results/CONFIG_STEM)");
  sw->add_option("--emit-jobs", s->jobs_file, "Jobs file, one line per run ('-' = stdout)")->required();
  sw->callback([s] { runSweep(*s); });

  struct AggregateCli {
    std::string dir;
    bool no_plots = false;
    bool allow_mixed = false;
  };
  auto a = std::make_shared<AggregateCli>();
  CLI::App* ag = app.add_subcommand("aggregate", "Figures and summary from the finished runs of a results directory");
  ag->add_option("dir", a->dir, "Results directory (holds runs/, or family.txt and a directory per task)")->required();
  ag->add_flag("--no-plots", a->no_plots, "Do not run gnuplot");
  ag->add_flag("--allow-mixed", a->allow_mixed,
               "Aggregate runs of different git revisions or input files (summary.md says so)");
  ag->callback([a] {
    AggregateOptions o;
    o.plots = !a->no_plots;
    o.allow_mixed = a->allow_mixed;
    ResultsRuns aggregated;
    std::optional<learning::DirLock> lock;  // one aggregation of DIR at a time (a missing DIR: aggregate says so)
    if (std::filesystem::is_directory(a->dir)) lock.emplace(a->dir, "aggregate.lock", true, &std::cerr);
    if (isFamilyDir(a->dir)) {  // a family experiment: each task, then the family
      const int n = aggregateFamily(a->dir, o);
      std::printf("aggregate: %d runs -> %s/TASK/summary.md, %s/family.md, %s/family.csv\n", n, a->dir.c_str(),
                  a->dir.c_str(), a->dir.c_str());
      return;
    }
    const int n = aggregate(a->dir, o, &aggregated);
    std::printf("aggregate: %d runs -> %s/summary.md, %s/summary.csv, %s/figures/\n", n, a->dir.c_str(),
                a->dir.c_str(), a->dir.c_str());
    std::fputs(closingLines(a->dir, aggregated, displayExe()).c_str(), stdout);
  });
}
}  // namespace skillseq::bench
