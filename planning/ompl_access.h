// The OMPL objects behind MotionPlanner, for code that drives OMPL itself
// (planning's own sources, the OMPL benchmark, tests); everything else uses
// planning/motion_planner.h, which names no OMPL type.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "planning/motion_planner.h"

namespace skillseq::planning {

/// OMPL validity checker over a 7-D joint state: bounds plus a user function;
/// counts every call (the planners' budget is a number of these checks).
class JointValidityChecker : public ompl::base::StateValidityChecker {
 public:
  JointValidityChecker(const ompl::base::SpaceInformationPtr& si, std::function<bool(const Vector7d&)> is_valid);
  bool isValid(const ompl::base::State* state) const override;
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

 private:
  std::function<bool(const Vector7d&)> is_valid_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

/// A fresh, fully seeded and set-up SimpleSetup for one query of `planner`
/// (space, counting validity checker, start/goal, path-length objective,
/// planner, seeded PathSimplifier), as MotionPlanner::plan() uses, e.g. for
/// ompl::tools::Benchmark. Note Benchmark re-creates the simplifier when it
/// swaps planners, and its runs are time-bounded.
ompl::geometric::SimpleSetupPtr makeSetup(const MotionPlanner& planner, const Vector7d& start, const Vector7d& goal,
                                          std::uint64_t seed);

/// The termination condition plan() uses on a setup from makeSetup(): the
/// check budget counted from now, max_iterations, time_limit, and (with
/// stop_on_first_solution) an exact solution in the problem definition.
/// @throws skillseq::Error if the setup was not made by makeSetup().
ompl::base::PlannerTerminationCondition makeTermination(const MotionPlanner& planner,
                                                        const ompl::geometric::SimpleSetup& setup);

/// Collects OMPL's messages at `level` and above into a string while it lives
/// (tests; callers that want to attach OMPL's complaints to an error), then
/// restores the previous handler and level. Not nestable across threads.
class OmplLogCapture {
 public:
  explicit OmplLogCapture(ompl::msg::LogLevel level = ompl::msg::LOG_WARN);
  ~OmplLogCapture();
  OmplLogCapture(const OmplLogCapture&) = delete;
  OmplLogCapture& operator=(const OmplLogCapture&) = delete;

  std::string text() const;  ///< One line per message: "warning: ..." / "error: ...".
  int warnings() const;
  int errors() const;

 private:
  class Handler;
  std::unique_ptr<Handler> handler_;
  ompl::msg::OutputHandler* previous_{nullptr};
  ompl::msg::LogLevel previous_level_{ompl::msg::LOG_WARN};
};

}  // namespace skillseq::planning
