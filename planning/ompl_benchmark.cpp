#include "planning/ompl_benchmark.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "planning/ompl_access.h"
#include "planning/planner_registry.h"
#include "world/error.h"

namespace skillseq::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void writeOmplBenchmarkLog(const MotionPlanner& planner, const std::vector<BenchmarkQuery>& queries,
                           const OmplBenchmarkRequest& request, const std::function<void(std::size_t)>& on_query,
                           const std::string& file) {
  if (queries.empty() || request.planners.empty())
    throw Error("OMPL benchmark: needs at least one query and one planner");
  if (!(request.time_limit > 0.0)) throw ConfigError("OMPL benchmark: the time limit must be > 0");
  const std::size_t n = queries.size();
  if (on_query) on_query(0);
  og::SimpleSetupPtr ss = makeSetup(planner, queries.front().start, queries.front().goal, request.setup_seed);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  const ob::ProblemDefinitionPtr pdef = ss->getProblemDefinition();

  ompl::tools::Benchmark benchmark(*ss, request.experiment);
  for (const auto& [name, value] : request.parameters) benchmark.addExperimentParameter(name, "INTEGER", value);
  for (const auto& [config, seed] : request.planners) benchmark.addPlanner(planner.registry().make(si, config, seed));

  // Run j of every planner is query j. The goal object itself stays (the path
  // simplifier holds it); only its state changes.
  const ob::Planner* last = nullptr;
  std::size_t run = 0;
  benchmark.setPreRunEvent([&](const ob::PlannerPtr& p) {
    if (p.get() != last) {
      last = p.get();
      run = 0;
    }
    const std::size_t j = run++ % n;
    if (on_query) on_query(j);
    ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
    for (unsigned i = 0; i < 7; ++i) {
      s[i] = queries[j].start[static_cast<int>(i)];
      g[i] = queries[j].goal[static_cast<int>(i)];
    }
    pdef->clearStartStates();
    pdef->addStartState(s);
    pdef->getGoal()->as<ob::GoalState>()->setState(g);
  });

  ompl::tools::Benchmark::Request r(request.time_limit, 4096.0, static_cast<unsigned>(n),
                                    /*timeBetweenUpdates=*/0.05, /*displayProgress=*/false,
                                    /*saveConsoleOutput=*/false, /*simplify=*/true);
  benchmark.benchmark(r);
  if (!benchmark.saveResultsToFile(file.c_str())) throw Error("OMPL benchmark: cannot write the log '" + file + "'");
}

}  // namespace skillseq::planning
