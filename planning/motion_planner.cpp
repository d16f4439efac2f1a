#include "planning/motion_planner.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Exception.h>
#include <ompl/util/ProlateHyperspheroid.h>
#include <ompl/util/RandomNumbers.h>

#include "planning/ompl_access.h"
#include "planning/planner_registry.h"
#include "world/error.h"
#include "world/rng.h"

namespace skillseq::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

const double* valuesOf(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
double* valuesOf(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
Vector7d toVector(const ob::State* s) { return Eigen::Map<const Vector7d>(valuesOf(s)); }

/// Seeds handed out in allocation order: the n-th sampler of a query gets
/// stream n of the query's root, whatever the process did before.
class SeedSequence {
 public:
  explicit SeedSequence(std::uint64_t seed) : root_(seed) {}
  std::uint32_t next() { return root_.fork(count_.fetch_add(1, std::memory_order_relaxed)).nextU32(); }

 private:
  const Rng root_;
  std::atomic<std::uint64_t> count_{0};
};

/// The 7-D joint space, with a fixed orthogonal default projection instead of
/// OMPL's RealVectorRandomLinearProjectionEvaluator (whose matrix is drawn
/// from an unseeded RNG whenever the space is set up).
class JointSpace : public ob::RealVectorStateSpace {
 public:
  JointSpace(const Vector7d& lower, const Vector7d& upper) : ob::RealVectorStateSpace(7) {
    ob::RealVectorBounds bounds(7);
    for (int i = 0; i < 7; ++i) {
      bounds.setLow(i, lower[i]);
      bounds.setHigh(i, upper[i]);
    }
    setBounds(bounds);
  }

  void registerProjections() override {
    std::vector<unsigned int> joints(MotionPlanner::kProjectionJoints.begin(), MotionPlanner::kProjectionJoints.end());
    std::vector<double> cells;
    for (unsigned j : joints) cells.push_back((bounds_.high[j] - bounds_.low[j]) / 20.0);
    registerDefaultProjection(std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(this, cells, joints));
  }
};

class SeededStateSampler : public ob::RealVectorStateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Direct informed sampler for path length (Gammell et al. 2014) with a seeded
/// RNG and a base sampler from the space's (seeded) allocator; OMPL's
/// PathLengthDirectInfSampler keeps an unseeded private RNG and base sampler.
/// One start and one goal state give a prolate hyperspheroid sampled directly
/// (rejection in the box when the spheroid is larger than it); other problem
/// definitions fall back to rejection on the heuristic cost.
class SeededInformedSampler : public ob::InformedSampler {
 public:
  SeededInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls, std::uint32_t seed)
      : ob::InformedSampler(pdef, max_calls), base_(space_->allocStateSampler()), dim_(space_->getDimension()) {
    rng_.setLocalSeed(seed);
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef->getGoal().get());
    if (pdef->getStartStateCount() == 1 && goal != nullptr)
      phs_ = std::make_shared<ompl::ProlateHyperspheroid>(dim_, valuesOf(pdef->getStartState(0)),
                                                          valuesOf(goal->getState()));
  }

  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    if (!opt_->isFinite(max_cost)) {
      base_->sampleUniform(state);
      return true;
    }
    if (phs_ == nullptr) {
      for (unsigned i = 0; i < numIters_; ++i) {
        base_->sampleUniform(state);
        if (opt_->isCostBetterThan(heuristicSolnCost(state), max_cost)) return true;
      }
      return false;
    }
    if (max_cost.value() <= phs_->getMinTransverseDiameter()) return false;
    phs_->setTransverseDiameter(max_cost.value());
    const bool reject_in_box = phs_->getPhsMeasure() >= space_->getMeasure();
    std::vector<double> sphere(dim_);
    for (unsigned i = 0; i < numIters_; ++i) {
      if (reject_in_box) {
        base_->sampleUniform(state);
        if (phs_->isInPhs(valuesOf(state))) return true;
      } else {
        rng_.uniformInBall(1.0, sphere);
        phs_->transform(sphere.data(), valuesOf(state));
        if (space_->satisfiesBounds(state)) return true;
      }
    }
    return false;
  }

  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    for (unsigned i = 0; i < numIters_; ++i) {
      if (!sampleUniform(state, max_cost)) return false;
      if (!opt_->isCostBetterThan(heuristicSolnCost(state), min_cost)) return true;
    }
    return false;
  }

  bool hasInformedMeasure() const override { return phs_ != nullptr; }

  double getInformedMeasure(const ob::Cost& cost) const override {
    if (phs_ == nullptr || !opt_->isFinite(cost) || cost.value() <= phs_->getMinTransverseDiameter())
      return space_->getMeasure();
    return std::min(space_->getMeasure(), phs_->getPhsMeasure(cost.value()));
  }

  ob::Cost heuristicSolnCost(const ob::State* state) const override {
    if (phs_ == nullptr) return ob::InformedSampler::heuristicSolnCost(state);
    return ob::Cost(phs_->getPathLength(valuesOf(state)));
  }

 private:
  ob::StateSamplerPtr base_;
  unsigned int dim_;
  std::shared_ptr<ompl::ProlateHyperspheroid> phs_;
  ompl::RNG rng_;
};

/// Path length whose informed samplers are seeded (BIT*, ABIT*, AIT*,
/// Informed RRT*, SORRT* allocate them through the objective).
class SeededPathLengthObjective : public ob::PathLengthOptimizationObjective {
 public:
  SeededPathLengthObjective(const ob::SpaceInformationPtr& si, std::uint64_t seed)
      : ob::PathLengthOptimizationObjective(si), seeds_(std::make_shared<SeedSequence>(seed)) {}

  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    return std::make_shared<SeededInformedSampler>(pdef, max_calls, seeds_->next());
  }

 private:
  std::shared_ptr<SeedSequence> seeds_;
};

class SeededPathSimplifier : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal,
                       const ob::OptimizationObjectivePtr& objective, std::uint32_t seed)
      : og::PathSimplifier(si, goal, objective) {
    rng_.setLocalSeed(seed);
  }
};

/// A process-wide handler: drops Info/Debug, sends warnings and errors to stderr.
class StderrHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    if (level < ompl::msg::LOG_WARN || level == ompl::msg::LOG_NONE) return;
    std::fprintf(stderr, "ompl: %s: %s\n", level == ompl::msg::LOG_WARN ? "warning" : "error", text.c_str());
    std::fflush(stderr);
  }
};

/// OMPL's discrete motion check that remembers every motion it found valid.
/// The final whole-path check, in replay mode, skips a segment already found
/// valid with the same end states in the same direction: the same check
/// points, so the same verdict; only the counted checks fall.
class RememberingMotionValidator : public ob::DiscreteMotionValidator {
 public:
  using ob::DiscreteMotionValidator::DiscreteMotionValidator;
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Key k = key(s1, s2);
    if (replay_ && valid_.count(k) > 0) return true;
    const bool ok = ob::DiscreteMotionValidator::checkMotion(s1, s2);
    if (ok) valid_.insert(k);
    return ok;
  }
  void setReplay(bool replay) { replay_ = replay; }

 private:
  using Key = std::array<double, 14>;
  static Key key(const ob::State* s1, const ob::State* s2) {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    Key k;
    for (int i = 0; i < 7; ++i) {
      k[static_cast<std::size_t>(i)] = a[i];
      k[static_cast<std::size_t>(7 + i)] = b[i];
    }
    return k;
  }
  mutable std::set<Key> valid_;
  bool replay_{false};
};

}  // namespace

void detail::ensureOmplQuiet() {
  if (dynamic_cast<ompl::msg::OutputHandlerSTD*>(ompl::msg::getOutputHandler()) != nullptr) silenceOmplLogs();
}

// ---------------------------------------------------------------------------

std::string_view toString(PlanResult::Status status) {
  switch (status) {
    case PlanResult::Status::kSolved: return "solved";
    case PlanResult::Status::kApproximate: return "approximate";
    case PlanResult::Status::kNoPlan: return "no_plan";
    case PlanResult::Status::kInvalidStart: return "invalid_start";
    case PlanResult::Status::kInvalidGoal: return "invalid_goal";
  }
  return "unknown";
}

PlanResult::Status planStatusFromString(std::string_view name) {
  using S = PlanResult::Status;
  for (S s : {S::kSolved, S::kApproximate, S::kNoPlan, S::kInvalidStart, S::kInvalidGoal})
    if (toString(s) == name) return s;
  throw ConfigError("unknown plan status '" + std::string(name) +
                    "'; known: approximate, invalid_goal, invalid_start, no_plan, solved");
}

double pathLength(const std::vector<Vector7d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

JointValidityChecker::JointValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::function<bool(const Vector7d&)> is_valid)
    : ob::StateValidityChecker(si), is_valid_(std::move(is_valid)) {}

bool JointValidityChecker::isValid(const ob::State* state) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  return si_->satisfiesBounds(state) && is_valid_(toVector(state));
}

// ---------------------------------------------------------------------------

MotionPlanner::MotionPlanner(const Vector7d& lower, const Vector7d& upper, ValidityFn is_valid, PlannerConfig config)
    : MotionPlanner(lower, upper, std::move(is_valid), std::move(config), defaultPlannerRegistry()) {}

MotionPlanner::MotionPlanner(const Vector7d& lower, const Vector7d& upper, ValidityFn is_valid, PlannerConfig config,
                             PlannerRegistry registry)
    : lower_(lower), upper_(upper), is_valid_(std::move(is_valid)), config_(std::move(config)),
      registry_(std::make_shared<const PlannerRegistry>(std::move(registry))) {
  for (int i = 0; i < 7; ++i) {
    if (lower_[i] < upper_[i]) continue;
    std::ostringstream msg;
    msg << "MotionPlanner: joint " << i << " limits must have lower < upper (got [" << lower_[i] << ", "
        << upper_[i] << "])";
    throw ConfigError(msg.str());
  }
  if (!is_valid_) throw Error("MotionPlanner: empty validity function");
  config_.validate();
  detail::ensureOmplQuiet();
  // Fail now, not at the first query, on an unknown planner or parameter.
  auto space = std::make_shared<JointSpace>(lower_, upper_);
  registry_->make(std::make_shared<ob::SpaceInformation>(space), config_, 0);
  check_step_ = config_.check_resolution * (upper_ - lower_).norm();
}

bool MotionPlanner::isValid(const Vector7d& q) const {
  for (int i = 0; i < 7; ++i)
    if (!(q[i] >= lower_[i] && q[i] <= upper_[i])) return false;
  return is_valid_(q);
}

bool MotionPlanner::isMotionValid(const Vector7d& a, const Vector7d& b) const {
  if (!isValid(a) || !isValid(b)) return false;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / check_step_)));
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    Vector7d q;
    for (int j = 0; j < 7; ++j) q[j] = a[j] + (b[j] - a[j]) * t;  // as RealVectorStateSpace::interpolate
    if (!isValid(q)) return false;
  }
  return true;
}

og::SimpleSetupPtr makeSetup(const MotionPlanner& planner, const Vector7d& start, const Vector7d& goal,
                             std::uint64_t seed) {
  const PlannerConfig& config = planner.config();
  const Rng root(seed);
  auto space = std::make_shared<JointSpace>(planner.lower(), planner.upper());
  auto sampler_seeds = std::make_shared<SeedSequence>(root.fork("state_sampler").nextU64());
  space->setStateSamplerAllocator([sampler_seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededStateSampler>(s, sampler_seeds->next());
  });

  auto ss = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<JointValidityChecker>(si, planner.validity()));
  si->setMotionValidator(std::make_shared<RememberingMotionValidator>(si));
  si->setStateValidityCheckingResolution(config.check_resolution);

  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < 7; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  ss->setStartAndGoalStates(s, g);

  auto objective = std::make_shared<SeededPathLengthObjective>(si, root.fork("informed").nextU64());
  if (config.stop_on_first_solution) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss->setOptimizationObjective(objective);

  ss->setPlanner(planner.registry().make(si, config, root.fork("planner").nextU64()));
  ss->setup();
  ss->getPathSimplifier() =
      std::make_shared<SeededPathSimplifier>(si, ss->getGoal(), objective, root.fork("simplifier").nextU32());
  return ss;
}

ob::PlannerTerminationCondition makeTermination(const MotionPlanner& planner, const og::SimpleSetup& setup) {
  const PlannerConfig& config = planner.config();
  auto checker = std::dynamic_pointer_cast<JointValidityChecker>(setup.getStateValidityChecker());
  if (!checker) throw Error("makeTermination: the setup was not made by makeSetup()");
  const std::uint64_t first = checker->checks();
  const std::uint64_t max_checks = config.max_checks;
  const std::uint64_t max_iterations = config.max_iterations;
  const bool stop_on_solution = config.stop_on_first_solution;
  const bool timed = config.time_limit > 0.0;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.time_limit));
  ob::ProblemDefinitionPtr pdef = setup.getProblemDefinition();
  auto evaluations = std::make_shared<std::uint64_t>(0);
  return ob::PlannerTerminationCondition([=] {
    if (checker->checks() - first >= max_checks) return true;
    if (max_iterations > 0 && ++*evaluations > max_iterations) return true;
    if (stop_on_solution && pdef->hasExactSolution()) return true;
    return timed && Clock::now() >= deadline;
  });
}

PlanResult MotionPlanner::plan(const Vector7d& start, const Vector7d& goal, std::uint64_t seed) const {
  using Status = PlanResult::Status;
  PlanResult result;
  const auto t0 = Clock::now();
  // Start and goal first, before any planner sees them (some log about
  // invalid input states during setup).
  result.checks = 1;
  if (!isValid(start)) {
    result.status = Status::kInvalidStart;
    result.plan_ms = msSince(t0);
    return result;
  }
  result.checks = 2;
  if (!isValid(goal)) {
    result.status = Status::kInvalidGoal;
    result.plan_ms = msSince(t0);
    return result;
  }

  try {
    og::SimpleSetupPtr ss = makeSetup(*this, start, goal, seed);
    const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
    const auto checker = std::static_pointer_cast<const JointValidityChecker>(si->getStateValidityChecker());
    const auto motions = std::static_pointer_cast<RememberingMotionValidator>(si->getMotionValidator());
    const auto finish = [&](Status status) {
      result.status = status;
      result.checks += checker->checks();
      result.length = pathLength(result.path);
      return result;
    };

    if (config_.try_direct &&
        si->checkMotion(ss->getProblemDefinition()->getStartState(0), ss->getGoal()->as<ob::GoalState>()->getState())) {
      result.path = {start, goal};
      result.direct = true;
      result.plan_ms = msSince(t0);
      return finish(Status::kSolved);
    }

    const ob::PlannerStatus status = ss->solve(makeTermination(*this, *ss));
    result.plan_ms = msSince(t0);
    Status outcome = Status::kNoPlan;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) outcome = Status::kSolved;
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) outcome = Status::kApproximate;
    if (outcome == Status::kNoPlan || !ss->haveSolutionPath()) return finish(Status::kNoPlan);

    og::PathGeometric path = ss->getSolutionPath();
    const auto t1 = Clock::now();
    const std::uint64_t before = checker->checks();
    bool checked = false;
    if (config_.simplify && path.getStateCount() > 2) {
      const og::PathSimplifierPtr& simplifier = ss->getPathSimplifier();
      og::PathGeometric simplified = path;
      if (config_.simplify_max_checks == 0) {
        simplifier->simplifyMax(simplified);
      } else {
        const std::uint64_t budget = config_.simplify_max_checks;
        simplifier->simplify(simplified, ob::PlannerTerminationCondition([&checker, before, budget] {
                               return checker->checks() - before >= budget;
                             }),
                             false);
      }
      // shortcutPath() splices pieces of checked segments, whose check points
      // differ from the original ones, so a splice can fail the discrete check
      // the raw segments passed (OMPL then warns "Solution path may slightly
      // touch on an invalid region"). Keep the result only if it passes whole;
      // else shorten the raw path by vertex-to-vertex shortcuts only, each
      // checked as a whole segment.
      motions->setReplay(true);  // what planning and shortcutting found valid stays valid
      checked = simplified.check();
      if (checked) {
        path = simplified;
      } else if (path.check()) {
        checked = true;
        simplifier->reduceVertices(path);
        simplifier->collapseCloseVertices(path);
      }
    } else {
      motions->setReplay(true);
      checked = path.check();
    }
    result.simplify_checks = checker->checks() - before;
    result.simplify_ms = msSince(t1);
    if (!checked) return finish(Status::kNoPlan);  // a planner bug: never hand out an unchecked path

    result.path.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i) result.path.push_back(toVector(path.getState(i)));
    return finish(outcome);
  } catch (const ompl::Exception& e) {
    throw Error("planner '" + config_.planner + "' failed (seed " + std::to_string(seed) + "): " + e.what());
  }
}

// ---------------------------------------------------------------------------

void silenceOmplLogs() {
  static StderrHandler handler;
  ompl::msg::useOutputHandler(&handler);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

class OmplLogCapture::Handler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const char* tag = level >= ompl::msg::LOG_ERROR  ? "error"
                      : level == ompl::msg::LOG_WARN ? "warning"
                      : level == ompl::msg::LOG_INFO ? "info"
                                                     : "debug";
    text_ += std::string(tag) + ": " + text + "\n";
    if (level == ompl::msg::LOG_WARN) ++warnings_;
    if (level == ompl::msg::LOG_ERROR) ++errors_;
  }
  mutable std::mutex mutex_;
  std::string text_;
  int warnings_{0};
  int errors_{0};
};

OmplLogCapture::OmplLogCapture(ompl::msg::LogLevel level)
    : handler_(std::make_unique<Handler>()),
      previous_(ompl::msg::getOutputHandler()),
      previous_level_(ompl::msg::getLogLevel()) {
  ompl::msg::useOutputHandler(handler_.get());
  ompl::msg::setLogLevel(level);
}

OmplLogCapture::~OmplLogCapture() {
  ompl::msg::useOutputHandler(previous_);
  ompl::msg::setLogLevel(previous_level_);
}

std::string OmplLogCapture::text() const {
  std::lock_guard<std::mutex> lock(handler_->mutex_);
  return handler_->text_;
}

int OmplLogCapture::warnings() const {
  std::lock_guard<std::mutex> lock(handler_->mutex_);
  return handler_->warnings_;
}

int OmplLogCapture::errors() const {
  std::lock_guard<std::mutex> lock(handler_->mutex_);
  return handler_->errors_;
}

}  // namespace skillseq::planning
