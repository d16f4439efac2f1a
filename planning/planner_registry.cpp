#include "planning/planner_registry.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "planning/motion_planner.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/rng.h"

namespace skillseq::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// ---------------------------------------------------------------------------
// PlannerConfig (declared in planner_config.h; defined here because the
// mapping form of `params` is matched against the default planners' names).

namespace {

struct Problem {
  std::string field;
  std::string message;
};

/// The first invalid field of `c`, if any.
std::optional<Problem> firstProblem(const PlannerConfig& c) {
  const auto bad = [](const char* field, const char* rule, const auto& value) {
    std::ostringstream msg;
    msg << rule << " (got " << value << ')';
    return Problem{field, msg.str()};
  };
  if (c.planner.empty()) return bad("planner", "must name a planner", "''");
  if (!(c.range >= 0.0)) return bad("range", "must be >= 0 (0 = OMPL's default)", c.range);
  if (!(c.goal_bias >= 0.0 && c.goal_bias <= 1.0)) return bad("goal_bias", "must be in [0, 1]", c.goal_bias);
  if (c.max_checks == 0) return bad("max_checks", "must be > 0", c.max_checks);
  if (!(c.time_limit >= 0.0)) return bad("time_limit", "must be >= 0 (0 = none)", c.time_limit);
  if (!(c.check_resolution > 0.0 && c.check_resolution <= 1.0))
    return bad("check_resolution", "must be in (0, 1]", c.check_resolution);
  for (const auto& [key, value] : c.params)
    if (key.empty()) return bad("params", "has an empty parameter name", value);
  return std::nullopt;
}

/// Union of the ParamSet names of the default planners (built once).
const std::set<std::string>& knownParamNames() {
  static const std::set<std::string> names = [] {
    std::set<std::string> out;
    PlannerRegistry registry = defaultPlannerRegistry();
    for (const auto& planner : registry.names())
      for (auto& p : registry.paramNames(planner)) out.insert(std::move(p));
    return out;
  }();
  return names;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

void PlannerConfig::validate() const {
  if (const auto problem = firstProblem(*this))
    throw ConfigError("planner." + problem->field + " " + problem->message);
}

PlannerConfig PlannerConfig::read(ConfigMap& map) { return read(map, PlannerConfig{}); }

PlannerConfig PlannerConfig::read(ConfigMap& map, const PlannerConfig& defaults) {
  PlannerConfig c = defaults;
  map.read("planner", c.planner);
  map.read("range", c.range);
  map.read("goal_bias", c.goal_bias);
  map.read("max_checks", c.max_checks);
  map.read("max_iterations", c.max_iterations);
  map.read("time_limit", c.time_limit);
  map.read("check_resolution", c.check_resolution);
  map.read("simplify", c.simplify);
  map.read("simplify_max_checks", c.simplify_max_checks);
  map.read("try_direct", c.try_direct);
  map.read("stop_on_first_solution", c.stop_on_first_solution);
  if (map.has("params")) {
    std::optional<ConfigMap> mapping;
    try {
      mapping = map.section("params");
    } catch (const ConfigError&) {
      // not a mapping: the string form below
    }
    if (mapping) {
      for (const auto& name : knownParamNames()) {
        if (!mapping->has(name)) continue;
        std::string value;
        mapping->read(name, value);
        c.params[name] = value;
      }
    } else {
      // "name=value" items separated by commas, semicolons or blanks.
      std::string text;
      map.read("params", text);
      for (char& ch : text)
        if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
      std::istringstream items(text);
      std::string item;
      while (items >> item) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
          map.fail("params", "expected 'name=value' items (got '" + item + "')");
        c.params[trim(item.substr(0, eq))] = trim(item.substr(eq + 1));
      }
    }
  }
  if (const auto problem = firstProblem(c)) map.fail(problem->field, problem->message);
  return c;
}

// ---------------------------------------------------------------------------
// Seeded planner wrappers.

namespace {

/// 32-bit seed for an ompl::RNG (mt19937 keeps 32 bits).
std::uint32_t rngSeed(std::uint64_t seed, std::string_view stream) { return Rng(seed).fork(stream).nextU32(); }

/// A planner whose own `rng_` (a protected member in most OMPL planners) is
/// reseeded after construction, which drew a seed from OMPL's process-wide
/// sequence. Planners without one (BIT*, AIT*, FMT, LazyPRM, BiTRRT, ...)
/// take all their randomness from the space's samplers.
template <class P>
class Seeded : public P {
 public:
  template <class... Args>
  Seeded(std::uint64_t seed, const ob::SpaceInformationPtr& si, Args&&... args)
      : P(si, std::forward<Args>(args)...) {
    if constexpr (requires(Seeded& s) { s.rng_.setLocalSeed(1u); }) this->rng_.setLocalSeed(rngSeed(seed, "rng"));
  }
};

// KPIECE's Discretization keeps its RNG (used to pick the motion to expand)
// private, with no setter. The only way to seed it short of OMPL's global
// setSeed() is to name the member in an explicit instantiation, where access
// checking does not apply ([temp.spec.general]/6). Each planner names its own
// protected Motion type in a tag nested in the subclass.
template <class Tag, typename Tag::type M>
struct PrivateMember {
  friend typename Tag::type privateMember(Tag) { return M; }
};

class SeededKPIECE1 : public og::KPIECE1 {
 public:
  struct DiscRng {
    using type = ompl::RNG og::Discretization<Motion>::*;
    friend type privateMember(DiscRng);
  };
  SeededKPIECE1(std::uint64_t seed, const ob::SpaceInformationPtr& si) : KPIECE1(si) {
    rng_.setLocalSeed(rngSeed(seed, "rng"));
    (disc_.*privateMember(DiscRng{})).setLocalSeed(rngSeed(seed, "disc"));
  }
};

class SeededBKPIECE1 : public og::BKPIECE1 {
 public:
  struct DiscRng {
    using type = ompl::RNG og::Discretization<Motion>::*;
    friend type privateMember(DiscRng);
  };
  SeededBKPIECE1(std::uint64_t seed, const ob::SpaceInformationPtr& si) : BKPIECE1(si) {
    rng_.setLocalSeed(rngSeed(seed, "rng"));
    (dStart_.*privateMember(DiscRng{})).setLocalSeed(rngSeed(seed, "disc_start"));
    (dGoal_.*privateMember(DiscRng{})).setLocalSeed(rngSeed(seed, "disc_goal"));
  }
};

class SeededLBKPIECE1 : public og::LBKPIECE1 {
 public:
  struct DiscRng {
    using type = ompl::RNG og::Discretization<Motion>::*;
    friend type privateMember(DiscRng);
  };
  SeededLBKPIECE1(std::uint64_t seed, const ob::SpaceInformationPtr& si) : LBKPIECE1(si) {
    rng_.setLocalSeed(rngSeed(seed, "rng"));
    (dStart_.*privateMember(DiscRng{})).setLocalSeed(rngSeed(seed, "disc_start"));
    (dGoal_.*privateMember(DiscRng{})).setLocalSeed(rngSeed(seed, "disc_goal"));
  }
};

/// STRIDE picks the motion to expand by a random walk down its GNAT
/// (NearestNeighborsGNAT::sample), so the tree's shape matters, and the GNAT
/// picks its pivots with its GreedyKCenters' private RNG. Reseeded whenever
/// setup() or clear() rebuilds the tree. (Other planners only query their
/// GNATs for exact nearest neighbours, which the pivots do not change.)
class SeededSTRIDE : public og::STRIDE {
 public:
  using Tree = ompl::NearestNeighborsGNAT<Motion*>;
  struct PivotSelector {
    using type = ompl::GreedyKCenters<Motion*> Tree::*;
    friend type privateMember(PivotSelector);
  };
  struct PivotRng {
    using type = ompl::RNG ompl::GreedyKCenters<Motion*>::*;
    friend type privateMember(PivotRng);
  };
  SeededSTRIDE(std::uint64_t seed, const ob::SpaceInformationPtr& si) : STRIDE(si), seed_(seed) {
    rng_.setLocalSeed(rngSeed(seed, "rng"));
    seedTree();
  }
  void setup() override {
    STRIDE::setup();
    seedTree();
  }
  void clear() override {
    STRIDE::clear();
    seedTree();
  }

 private:
  void seedTree() {
    if (!tree_) return;
    ompl::GreedyKCenters<Motion*>& pivots = (*tree_).*privateMember(PivotSelector{});
    (pivots.*privateMember(PivotRng{})).setLocalSeed(rngSeed(seed_, "gnat"));
  }
  std::uint64_t seed_;
};

template struct PrivateMember<SeededSTRIDE::PivotSelector, &SeededSTRIDE::Tree::pivotSelector_>;
template struct PrivateMember<SeededSTRIDE::PivotRng, &ompl::GreedyKCenters<SeededSTRIDE::Motion*>::rng_>;

template struct PrivateMember<SeededKPIECE1::DiscRng, &og::Discretization<SeededKPIECE1::Motion>::rng_>;
template struct PrivateMember<SeededBKPIECE1::DiscRng, &og::Discretization<SeededBKPIECE1::Motion>::rng_>;
template struct PrivateMember<SeededLBKPIECE1::DiscRng, &og::Discretization<SeededLBKPIECE1::Motion>::rng_>;

/// PRM / PRM* with OMPL 1.5's solve() made deterministic. OMPL grows the
/// roadmap in wall-clock slices (grow 2x ROADMAP_BUILD_TIME, expand 1x) while a
/// second thread polls for a start-goal connection every 1 ms, so where the
/// roadmap stops depends on timing. Here the same grow/expand alternation runs
/// in slices of termination-condition evaluations and the connection check
/// runs in this thread after each slice. Otherwise as PRM::solve.
template <class Base>
class DeterministicPRM : public Base {
 public:
  DeterministicPRM(std::uint64_t seed, const ob::SpaceInformationPtr& si) : Base(si) {
    this->rng_.setLocalSeed(rngSeed(seed, "rng"));
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    this->checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(this->pdef_->getGoal().get());
    if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = this->pis_.nextStart())
      this->startM_.push_back(this->addMilestone(this->si_->cloneState(st)));
    if (this->startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (!goal->couldSample()) return ob::PlannerStatus::INVALID_GOAL;
    if (goal->maxSampleCount() > this->goalM_.size() || this->goalM_.empty()) {
      const ob::State* st = this->goalM_.empty() ? this->pis_.nextGoal(ptc) : this->pis_.nextGoal();
      if (st != nullptr) this->goalM_.push_back(this->addMilestone(this->si_->cloneState(st)));
      if (this->goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    }
    if (!this->sampler_) this->sampler_ = this->si_->allocValidStateSampler();
    if (!this->simpleSampler_) this->simpleSampler_ = this->si_->allocStateSampler();

    this->addedNewSolution_ = false;
    this->bestCost_ = this->opt_->infiniteCost();
    ob::PathPtr sol;
    std::vector<ob::State*> xstates(kBounceSteps);
    this->si_->allocStates(xstates);
    bool grow = true;
    while (!ptc && !this->addedNewSolution_) {
      const unsigned slice = grow ? 2 * kSliceEvaluations : kSliceEvaluations;
      unsigned evaluations = 0;
      const ob::PlannerTerminationCondition slice_ptc([&] { return ptc() || ++evaluations > slice; });
      if (grow)
        this->growRoadmap(slice_ptc, xstates[0]);
      else
        this->expandRoadmap(slice_ptc, xstates);
      grow = !grow;
      if (goal->maxSampleCount() > this->goalM_.size())
        if (const ob::State* st = this->pis_.nextGoal())
          this->goalM_.push_back(this->addMilestone(this->si_->cloneState(st)));
      this->addedNewSolution_ = this->maybeConstructSolution(this->startM_, this->goalM_, sol);
    }
    this->si_->freeStates(xstates);

    if (sol) {
      ob::PlannerSolution psol(sol);
      psol.setPlannerName(this->getName());
      psol.setOptimized(this->opt_, this->bestCost_, this->addedNewSolution_);
      this->pdef_->addSolutionPath(psol);
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    const ob::Cost diff = this->constructApproximateSolution(this->startM_, this->goalM_, sol);
    if (!sol || !this->opt_->isFinite(diff)) return ob::PlannerStatus::TIMEOUT;
    this->pdef_->addSolutionPath(sol, true, diff.value(), this->getName());
    return ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }

 private:
  static constexpr unsigned kSliceEvaluations = 8;  // ~8 milestones per grow slice
  static constexpr unsigned kBounceSteps = 5;       // OMPL's magic::MAX_RANDOM_BOUNCE_STEPS
};

template <class P, class... Args>
PlannerRegistry::Factory seeded(Args... args) {
  return [=](const ob::SpaceInformationPtr& si, std::uint64_t seed) -> ob::PlannerPtr {
    return std::make_shared<Seeded<P>>(seed, si, args...);
  };
}

template <class P>
PlannerRegistry::Factory custom() {
  return [](const ob::SpaceInformationPtr& si, std::uint64_t seed) -> ob::PlannerPtr {
    return std::make_shared<P>(seed, si);
  };
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// PlannerRegistry

void PlannerRegistry::add(const std::string& name, Factory factory, bool optimizing, std::string note) {
  if (name.empty()) throw Error("PlannerRegistry::add: empty planner name");
  if (!factory) throw Error("PlannerRegistry::add: empty factory for planner '" + name + "'");
  if (entries_.count(name) != 0) throw Error("PlannerRegistry::add: planner '" + name + "' is already registered");
  entries_.emplace(name, Entry{std::move(factory), optimizing, std::move(note)});
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

bool PlannerRegistry::contains(const std::string& name) const { return entries_.count(name) != 0; }

const PlannerRegistry::Entry& PlannerRegistry::entry(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw ConfigError("unknown planner '" + name + "'; known: " + joined(names()));
  return it->second;
}

namespace {

void setParam(ob::Planner& planner, const std::string& planner_name, const std::string& key, std::string value) {
  ob::ParamSet& params = planner.params();
  if (!params.hasParam(key)) {
    std::vector<std::string> known;
    params.getParamNames(known);
    std::sort(known.begin(), known.end());
    throw ConfigError("planner '" + planner_name + "' has no parameter '" + key +
                      "'; known: " + (known.empty() ? std::string("(none)") : joined(known)));
  }
  if (value == "true") value = "1";  // OMPL's bool parameters parse 0/1 only
  if (value == "false") value = "0";
  bool ok = false;
  try {
    ok = params.setParam(key, value);
  } catch (const std::exception&) {  // some OMPL setters throw on unparsable text
    ok = false;
  }
  if (!ok) {
    const std::string range = params.getParam(key)->getRangeSuggestion();
    throw ConfigError("planner '" + planner_name + "': bad value '" + value + "' for parameter '" + key + "'" +
                      (range.empty() ? std::string() : " (range " + range + ")"));
  }
}

}  // namespace

ob::PlannerPtr PlannerRegistry::make(const ob::SpaceInformationPtr& si, const PlannerConfig& config,
                                     std::uint64_t seed) const {
  const Entry& e = entry(config.planner);
  detail::ensureOmplQuiet();  // setParam logs at debug level
  ob::PlannerPtr planner = e.factory(si, seed);
  SKILLSEQ_DEMAND(planner != nullptr);
  std::ostringstream value;
  value.precision(17);
  if (config.range > 0.0 && planner->params().hasParam("range")) {
    value << config.range;
    setParam(*planner, config.planner, "range", value.str());
  }
  if (planner->params().hasParam("goal_bias")) {
    value.str("");
    value << config.goal_bias;
    setParam(*planner, config.planner, "goal_bias", value.str());
  }
  for (const auto& [key, v] : config.params) setParam(*planner, config.planner, key, v);
  return planner;
}

std::vector<std::string> PlannerRegistry::paramNames(const std::string& name) const {
  const Entry& e = entry(name);
  detail::ensureOmplQuiet();
  auto space = std::make_shared<ob::RealVectorStateSpace>(7);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  std::vector<std::string> out;
  e.factory(si, 0)->params().getParamNames(out);
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------
// Default planners.
//
// Termination, with PlannerConfig::stop_on_first_solution (default) and the
// check budget (MotionPlanner stops every planner on max_checks, and once the
// problem definition holds an exact solution):
// - feasibility planners (RRTConnect, RRT, LazyRRT, TRRT, BiTRRT, KPIECE1,
//   BKPIECE1, LBKPIECE1, EST, BiEST, ProjEST, SBL, STRIDE, PDST, BiRLRT,
//   LazyPRM, PRM) return their first solution;
// - optimizing planners (`optimizing` = true: RRTstar, InformedRRTstar,
//   SORRTstar, RRTXstatic, RRTsharp, BITstar, ABITstar, AITstar, PRMstar,
//   LazyPRMstar) get a path-length objective whose cost threshold is +inf, so
//   their own "objective satisfied" test ends them at the first exact
//   solution; with stop_on_first_solution = false the threshold is OMPL's
//   default and they refine until the budget and return the best path;
// - FMT and BFMT end when their batch (num_samples = 1000) is processed;
// - LBTRRT only publishes its solution at the end, so it always spends the
//   whole budget.
// BITstar/ABITstar are built as OMPL's "kBITstar"/"kABITstar" (the k-nearest
// variants OMPL renames, with a warning, when named "BITstar"/"ABITstar").
//
// Checks spent on the 7-D test query of tests/planner_test.cpp (seed 7,
// simplification included): SORRTstar 1.3k, ABITstar 1.5k, BITstar 1.9k,
// BiRLRT 2.1k, LazyPRMstar 2.3k, AITstar 2.5k, RRTConnect 2.7k, LazyPRM 4.2k,
// LazyRRT 4.2k, BiEST 5.8k, PRM 8.8k, PRMstar 8.9k, RRT 10k, RRTstar and
// InformedRRTstar 18k, SBL 22k, KPIECE1 23k, EST 30k, ProjEST 30k, PDST 35k,
// RRTXstatic and RRTsharp 39k, BiTRRT 42k, TRRT 45k, BKPIECE1 45k, LBKPIECE1
// 47k, BFMT 59k, FMT 60k, STRIDE 83k: the default max_checks (20000) is not
// enough for the second half on such a query.
//
// Left out (OMPL 1.5.2 has them, but):
// - pRRT, pSBL, CForest, AnytimePathShortening: several threads, so the result
//   depends on scheduling;
// - SPARS, SPARStwo: poll for a solution from a second thread on a 1 ms timer,
//   as PRM does (not rewritten here); measured: a different path and check
//   count on each repeat;
// - LazyLBTRRT: aborts on an assertion in LPAstarOnGraph::removeEdge (Debian
//   builds OMPL with asserts on) on the 7-D test query;
// - RLRT: needs ~350000 checks (median of 31 seeds; 29/31 solved within 1e6)
//   on the test query that RRT solves in ~10000; BiRLRT is kept;
// - SST: solved 0/31 within 1e6 checks (its 0.2/0.1 selection/pruning radii
//   suit low-dimensional kinodynamic problems);
// - TSRRT needs a task-space projection, VFRRT a vector field, XXL a workspace
//   decomposition, QRRT a quotient-space sequence.

void addDefaultPlanners(PlannerRegistry& r) {
  const std::string first = "first solution";
  const std::string opt = "optimizing; objective threshold +inf ends it at the first exact solution";

  r.add("RRTConnect", seeded<og::RRTConnect>(), false, first + "; randomness from the samplers only");
  r.add("RRT", seeded<og::RRT>(), false, first);
  r.add("LazyRRT", seeded<og::LazyRRT>(), false, first);
  r.add("TRRT", seeded<og::TRRT>(), false, first);
  r.add("BiTRRT", seeded<og::BiTRRT>(), false, first);
  r.add("RRTstar", seeded<og::RRTstar>(), true, opt);
  r.add("InformedRRTstar", seeded<og::InformedRRTstar>(), true, opt + "; seeded direct informed sampler");
  r.add("SORRTstar", seeded<og::SORRTstar>(), true, opt + "; seeded direct informed sampler");
  r.add("RRTXstatic", seeded<og::RRTXstatic>(), true, opt);
  r.add("RRTsharp", seeded<og::RRTsharp>(), true, opt);
  r.add("LBTRRT", seeded<og::LBTRRT>(), true, "near-optimal; keeps going until the budget");
  r.add("BITstar", seeded<og::BITstar>("kBITstar"), true, opt + "; seeded direct informed sampler");
  r.add("ABITstar", seeded<og::ABITstar>("kABITstar"), true, opt + "; seeded direct informed sampler");
  r.add("AITstar", seeded<og::AITstar>(), true, opt + "; seeded direct informed sampler");
  r.add("PRM", custom<DeterministicPRM<og::PRM>>(), false,
        "first connection; deterministic single-threaded solve (OMPL's polls from a thread)");
  r.add("PRMstar", custom<DeterministicPRM<og::PRMstar>>(), true,
        opt + "; deterministic single-threaded solve (OMPL's polls from a thread)");
  r.add("LazyPRM", seeded<og::LazyPRM>(), false, first);
  r.add("LazyPRMstar", seeded<og::LazyPRMstar>(), true, opt);
  r.add("KPIECE1", custom<SeededKPIECE1>(), false, first + "; default projection: joints s0, s1, e1");
  r.add("BKPIECE1", custom<SeededBKPIECE1>(), false, first + "; default projection: joints s0, s1, e1");
  r.add("LBKPIECE1", custom<SeededLBKPIECE1>(), false, first + "; default projection: joints s0, s1, e1");
  r.add("EST", seeded<og::EST>(), false, first);
  r.add("BiEST", seeded<og::BiEST>(), false, first);
  r.add("ProjEST", seeded<og::ProjEST>(), false, first + "; default projection");
  r.add("SBL", seeded<og::SBL>(), false, first + "; default projection");
  r.add("STRIDE", custom<SeededSTRIDE>(), false, first + "; GNAT pivots seeded");
  r.add("PDST", seeded<og::PDST>(), false, first + "; default projection");
  r.add("FMT", seeded<og::FMT>(), true, "ends after its batch of num_samples (1000) or the budget");
  r.add("BFMT", seeded<og::BFMT>(), true, "ends after its batch of num_samples (1000) or the budget");
  r.add("BiRLRT", seeded<og::BiRLRT>(), false, first);
}

PlannerRegistry defaultPlannerRegistry() {
  PlannerRegistry r;
  addDefaultPlanners(r);
  return r;
}

}  // namespace skillseq::planning
