// Tests of the OMPL planning layer: registry, seeded per-query determinism,
// validity of returned paths, errors, and time parameterization.
#define BOOST_TEST_MODULE planner_test
#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "planning/motion_planner.h"
#include "planning/ompl_access.h"
#include "planning/planner_config.h"
#include "planning/planner_registry.h"
#include "planning/trajectory.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/fnv_hash.h"
#include "world/rng.h"

namespace sp = skillseq::planning;
using sp::Vector7d;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFineStep = 0.005;  // [rad] re-check spacing of returned paths
constexpr const char* kHashEnv = "SKILLSEQ_PLANNER_TEST_PRINT_HASHES";

Vector7d vec(std::array<double, 7> v) { return Eigen::Map<const Vector7d>(v.data()); }

// Baxter right-arm joint limits (s0 s1 e0 e1 w0 w1 w2).
const Vector7d kLower = vec({-1.7017, -2.147, -3.0541, -0.05, -3.059, -1.5708, -3.059});
const Vector7d kUpper = vec({1.7017, 1.047, 3.0541, 2.618, 3.059, 2.094, 3.059});

/// An axis-aligned joint-space box; unbounded along joints left at +-inf.
struct Box {
  Vector7d lo, hi;
};

/// A wall across s0 in [-0.3, 0.3] with one slot: it can only be crossed with
/// s1 > 0.5 and e1 < 1.2 (about 8 % of the wall's cross-section), so the
/// straight swing from s0 = -1 to s0 = +1 at s1 = 0 is blocked.
std::vector<Box> obstacles() {
  Box low_s1{vec({-0.3, -kInf, -kInf, -kInf, -kInf, -kInf, -kInf}), vec({0.3, 0.5, kInf, kInf, kInf, kInf, kInf})};
  Box high_e1{vec({-0.3, 0.5, -kInf, 1.2, -kInf, -kInf, -kInf}), vec({0.3, kInf, kInf, kInf, kInf, kInf, kInf})};
  // A block in front of the slot, so the shortest detour is not a plain bend.
  Box pillar{vec({-0.75, 0.1, -1.0, 0.2, -kInf, -kInf, -kInf}), vec({-0.45, 0.9, 1.0, 1.5, kInf, kInf, kInf})};
  return {low_s1, high_e1, pillar};
}

bool insideAny(const Vector7d& q, double margin) {
  static const std::vector<Box> boxes = obstacles();
  for (const Box& b : boxes)
    if (((q.array() >= b.lo.array() - margin) && (q.array() <= b.hi.array() + margin)).all()) return true;
  return false;
}

bool freeExact(const Vector7d& q) { return !insideAny(q, 0.0); }

/// The planner's checker pads the boxes by just over half a motion-check step:
/// two checked states at most one step apart that are both outside the padded
/// boxes bound a segment that cannot touch the true ones (as the FCL checker
/// will pad its geometry).
sp::MotionPlanner makePlanner(sp::PlannerConfig config = {},
                              sp::PlannerRegistry registry = sp::defaultPlannerRegistry()) {
  const double margin = 0.5 * config.check_resolution * (kUpper - kLower).norm() + 1e-3;
  return sp::MotionPlanner(kLower, kUpper, [margin](const Vector7d& q) { return !insideAny(q, margin); },
                           std::move(config), std::move(registry));
}

const Vector7d kStart = vec({-1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0});
const Vector7d kGoal = vec({1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0});
const Vector7d kOtherStart = vec({-1.2, -0.5, 1.0, 0.5, 0.5, 0.0, -1.0});
const Vector7d kOtherGoal = vec({1.2, -0.3, -1.0, 0.8, -0.5, 1.0, 1.0});

/// Budget for the every-planner tests: the optimizing and roadmap planners need
/// more than the default 20000 checks on this query.
constexpr std::uint64_t kTestChecks = 200000;

sp::PlannerConfig configFor(const std::string& planner) {
  sp::PlannerConfig c;
  c.planner = planner;
  // LBTRRT never stops before its budget; a smaller one keeps the test fast.
  c.max_checks = planner == "LBTRRT" ? 40000 : kTestChecks;
  return c;
}

std::uint64_t pathHash(const std::vector<Vector7d>& path) {
  skillseq::FnvHash h;
  for (const auto& q : path)
    for (int j = 0; j < 7; ++j) h.add(q[j]);
  h.add(static_cast<std::uint64_t>(path.size()));
  return h.value();
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// Every segment re-checked against the unpadded boxes every kFineStep rad.
bool pathValidFine(const std::vector<Vector7d>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!freeExact(path[i])) return false;
    if (((path[i].array() < kLower.array()) || (path[i].array() > kUpper.array())).any()) return false;
    if (i == 0) continue;
    const Vector7d& a = path[i - 1];
    const Vector7d& b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kFineStep)));
    for (int k = 1; k < n; ++k)
      if (!freeExact(a + (b - a) * (static_cast<double>(k) / n))) return false;
  }
  return true;
}

/// Seed of the standard query in the repeat and cross-process tests.
constexpr std::uint64_t kHashSeed = 7;

/// Path hashes of the standard query (seed kHashSeed) per planner, this process.
std::map<std::string, std::uint64_t>& referenceHashes() {
  static std::map<std::string, std::uint64_t> hashes;
  return hashes;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = sp::defaultPlannerRegistry().names();
  return names;
}

/// Fails the test on any OMPL warning or error logged during its lifetime.
struct QuietOmpl {
  sp::OmplLogCapture capture{ompl::msg::LOG_WARN};
  ~QuietOmpl() { BOOST_TEST(capture.text() == "", "OMPL logged:\n" << capture.text()); }
};

}  // namespace

// ---------------------------------------------------------------------------
// Registry and configuration

BOOST_AUTO_TEST_CASE(registry_lists_required_planners_sorted) {
  const auto names = plannerNames();
  BOOST_TEST(std::is_sorted(names.begin(), names.end()));
  for (const char* required : {"RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "PRM",
                               "PRMstar", "LazyPRM", "LazyPRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "BiEST",
                               "SBL", "STRIDE", "FMT", "BFMT"})
    BOOST_TEST(std::count(names.begin(), names.end(), required) == 1, "missing " << required);
  sp::PlannerRegistry r = sp::defaultPlannerRegistry();
  BOOST_CHECK_THROW(r.add("RRT", [](const auto&, std::uint64_t) { return ompl::base::PlannerPtr(); }),
                    skillseq::Error);
}

BOOST_AUTO_TEST_CASE(unknown_planner_lists_known_names) {
  sp::PlannerConfig c;
  c.planner = "RRTConect";
  try {
    makePlanner(c);
    BOOST_FAIL("no exception");
  } catch (const skillseq::ConfigError& e) {
    const std::string msg = e.what();
    BOOST_TEST(msg.rfind("unknown planner 'RRTConect'; known: ", 0) == 0, msg);
    BOOST_TEST(msg.find("BITstar, BKPIECE1") != std::string::npos, msg);
    BOOST_TEST(msg.find("RRTConnect") != std::string::npos, msg);
  }
}

BOOST_AUTO_TEST_CASE(bad_planner_parameter_is_an_error) {
  sp::PlannerConfig c;
  c.params["no_such_param"] = "1";
  try {
    makePlanner(c);
    BOOST_FAIL("no exception");
  } catch (const skillseq::ConfigError& e) {
    BOOST_TEST(std::string(e.what()) ==
               "planner 'RRTConnect' has no parameter 'no_such_param'; known: intermediate_states, range");
  }
  c.params.clear();
  c.params["range"] = "not-a-number";
  BOOST_CHECK_THROW(makePlanner(c), skillseq::ConfigError);
  // A good one is applied.
  c.params["range"] = "0.25";
  const sp::MotionPlanner planner = makePlanner(c);
  auto setup = sp::makeSetup(planner, kStart, kGoal, 1);
  std::string range;
  BOOST_TEST(setup->getPlanner()->params().getParam("range", range));
  BOOST_TEST(std::stod(range) == 0.25);
}

BOOST_AUTO_TEST_CASE(config_validate_names_field) {
  sp::PlannerConfig c;
  c.goal_bias = 1.5;
  BOOST_CHECK_EXCEPTION(c.validate(), skillseq::ConfigError, [](const skillseq::ConfigError& e) {
    return std::string(e.what()).find("planner.goal_bias") != std::string::npos;
  });
  c = {};
  c.max_checks = 0;
  BOOST_CHECK_THROW(c.validate(), skillseq::ConfigError);
  c = {};
  c.check_resolution = 0.0;
  BOOST_CHECK_THROW(c.validate(), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(config_read_from_yaml) {
  auto file = skillseq::ConfigMap::fromString(
      "planning:\n"
      "  planner: PRM\n"
      "  range: 0.3\n"
      "  goal_bias: 0.1\n"
      "  max_checks: 5000\n"
      "  max_iterations: 700\n"
      "  time_limit: 0\n"
      "  check_resolution: 0.01\n"
      "  simplify: false\n"
      "  try_direct: false\n"
      "  stop_on_first_solution: false\n"
      "  params:\n"
      "    max_nearest_neighbors: 5\n",
      "test.yaml");
  QuietOmpl quiet;  // reading builds the default planners once to learn their parameter names
  auto section = file.section("planning");
  const sp::PlannerConfig c = sp::PlannerConfig::read(section);
  file.finish();
  BOOST_TEST(c.planner == "PRM");
  BOOST_TEST(c.range == 0.3);
  BOOST_TEST(c.goal_bias == 0.1);
  BOOST_TEST(c.max_checks == 5000u);
  BOOST_TEST(c.max_iterations == 700u);
  BOOST_TEST(c.check_resolution == 0.01);
  BOOST_TEST(!c.simplify);
  BOOST_TEST(!c.try_direct);
  BOOST_TEST(!c.stop_on_first_solution);
  BOOST_TEST(c.params.size() == 1u);
  BOOST_TEST(c.params.at("max_nearest_neighbors") == "5");

  auto text_form = skillseq::ConfigMap::fromString("params: \"range=0.2, intermediate_states=1\"\n", "t.yaml");
  const sp::PlannerConfig t = sp::PlannerConfig::read(text_form);
  BOOST_TEST(t.params.at("range") == "0.2");
  BOOST_TEST(t.params.at("intermediate_states") == "1");

  auto unknown = skillseq::ConfigMap::fromString("params:\n  warp_drive: 9\n", "u.yaml");
  sp::PlannerConfig::read(unknown);
  BOOST_CHECK_THROW(unknown.finish(), skillseq::ConfigError);

  auto bad = skillseq::ConfigMap::fromString("goal_bias: 3\n", "b.yaml");
  BOOST_CHECK_EXCEPTION(sp::PlannerConfig::read(bad), skillseq::ConfigError, [](const skillseq::ConfigError& e) {
    return std::string(e.what()).rfind("b.yaml:", 0) == 0;
  });
}

BOOST_AUTO_TEST_CASE(status_strings_round_trip) {
  using S = sp::PlanResult::Status;
  for (S s : {S::kSolved, S::kApproximate, S::kNoPlan, S::kInvalidStart, S::kInvalidGoal})
    BOOST_TEST((sp::planStatusFromString(sp::toString(s)) == s));
  BOOST_TEST(sp::toString(S::kNoPlan) == "no_plan");
  BOOST_CHECK_THROW(sp::planStatusFromString("done"), skillseq::ConfigError);
}

// ---------------------------------------------------------------------------
// Planning

BOOST_AUTO_TEST_CASE(ompl_never_logs_to_stdout) {
  const sp::MotionPlanner planner = makePlanner();
  BOOST_TEST(dynamic_cast<ompl::msg::OutputHandlerSTD*>(ompl::msg::getOutputHandler()) == nullptr);
  BOOST_TEST(ompl::msg::getLogLevel() >= ompl::msg::LOG_WARN);
}

BOOST_AUTO_TEST_CASE(direct_motion_skips_the_planner) {
  const sp::MotionPlanner planner = makePlanner();
  const Vector7d goal = vec({-1.5, 0.2, 0.3, 1.1, 0.0, 0.4, 0.2});
  BOOST_TEST(planner.isMotionValid(kStart, goal));
  const sp::PlanResult r = planner.plan(kStart, goal, 1);
  BOOST_TEST(r.solved());
  BOOST_TEST(r.direct);
  BOOST_TEST(r.path.size() == 2u);
  BOOST_TEST(r.length == (goal - kStart).norm());
  BOOST_TEST(!planner.isMotionValid(kStart, kGoal));
}

BOOST_AUTO_TEST_CASE(invalid_start_and_goal) {
  QuietOmpl quiet;
  const sp::MotionPlanner planner = makePlanner(configFor("BITstar"));
  const Vector7d in_wall = vec({0.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0});
  Vector7d out_of_limits = kGoal;
  out_of_limits[0] = 2.0;
  BOOST_TEST((planner.plan(in_wall, kGoal, 1).status == sp::PlanResult::Status::kInvalidStart));
  BOOST_TEST((planner.plan(kStart, in_wall, 1).status == sp::PlanResult::Status::kInvalidGoal));
  BOOST_TEST((planner.plan(kStart, out_of_limits, 1).status == sp::PlanResult::Status::kInvalidGoal));
}

BOOST_AUTO_TEST_CASE(tiny_budgets_give_no_exact_plan) {
  sp::PlannerConfig c;
  c.max_checks = 30;
  const sp::PlanResult r = makePlanner(c).plan(kStart, kGoal, 1);
  BOOST_TEST((r.status != sp::PlanResult::Status::kSolved));
  BOOST_TEST(r.checks < 200u);
  c = {};
  c.max_iterations = 3;
  const sp::PlanResult it = makePlanner(c).plan(kStart, kGoal, 1);
  BOOST_TEST((it.status != sp::PlanResult::Status::kSolved));
  BOOST_TEST(it.checks < 500u);
}

BOOST_DATA_TEST_CASE(every_planner_solves_and_repeats, boost::unit_test::data::make(plannerNames()), name) {
  QuietOmpl quiet;
  const sp::MotionPlanner planner = makePlanner(configFor(name));
  const sp::PlanResult first = planner.plan(kStart, kGoal, kHashSeed);
  BOOST_TEST_REQUIRE((first.status == sp::PlanResult::Status::kSolved), name << ": " << sp::toString(first.status));
  BOOST_TEST(!first.direct);
  BOOST_TEST_REQUIRE(first.path.size() >= 3u);
  BOOST_TEST((first.path.front() == kStart));
  BOOST_TEST((first.path.back() == kGoal));
  BOOST_TEST(pathValidFine(first.path), name << ": path invalid at " << kFineStep << " rad");
  BOOST_TEST(first.length == sp::pathLength(first.path));
  BOOST_TEST(first.checks > first.simplify_checks);
  BOOST_TEST_MESSAGE(name << ": " << first.path.size() << " waypoints, length " << first.length << ", "
                          << first.checks << " checks (" << first.simplify_checks << " simplifying), "
                          << first.plan_ms << " + " << first.simplify_ms << " ms");

  referenceHashes()[name] = pathHash(first.path);  // compared with a child process below

  // Other queries in between (other planner, other seed, other problem).
  makePlanner(configFor("RRT")).plan(kOtherStart, kOtherGoal, 3);
  planner.plan(kOtherStart, kOtherGoal, 99);

  const sp::PlanResult again = planner.plan(kStart, kGoal, kHashSeed);
  BOOST_TEST(pathHash(again.path) == pathHash(first.path), name << ": same seed, different path");
  BOOST_TEST(again.checks == first.checks);
}

BOOST_AUTO_TEST_CASE(different_seed_gives_different_path) {
  for (const char* name : {"RRTConnect", "RRT", "PRM", "KPIECE1", "BITstar", "EST", "STRIDE"}) {
    BOOST_TEST_CONTEXT(name) {
      const sp::MotionPlanner planner = makePlanner(configFor(name));
      const sp::PlanResult a = planner.plan(kStart, kGoal, 1);
      const sp::PlanResult b = planner.plan(kStart, kGoal, 2);
      BOOST_TEST(a.solved());
      BOOST_TEST(b.solved());
      BOOST_TEST(pathHash(a.path) != pathHash(b.path));
    }
  }
}

// The final whole-path check skips the motions planning already found valid:
// without shortcutting, the raw path is made of them only, so it costs one
// check (OMPL's PathGeometric::check tests the first state itself; before, a
// check per interpolated point); with shortcutting, only the spliced segments
// are checked again.
BOOST_AUTO_TEST_CASE(the_final_path_check_reuses_the_motions_found_valid) {
  for (const char* name : {"RRTConnect", "RRT"}) {
    BOOST_TEST_CONTEXT(name) {
      sp::PlannerConfig c = configFor(name);
      c.simplify = false;
      const sp::PlanResult raw = makePlanner(c).plan(kStart, kGoal, kHashSeed);
      BOOST_TEST_REQUIRE(raw.solved());
      BOOST_TEST_REQUIRE(!raw.direct);
      BOOST_TEST(raw.path.size() >= 3u);
      BOOST_TEST(raw.simplify_checks == 1u);
      BOOST_TEST(pathValidFine(raw.path));
    }
  }
}

// simplify_max_checks bounds shortcutting; 0 is OMPL's simplifyMax. The raw
// plan is the same either way (same seed), only the simplification differs.
BOOST_AUTO_TEST_CASE(simplify_max_checks_bounds_the_shortcutting) {
  sp::PlannerConfig c = configFor("RRTConnect");
  c.simplify_max_checks = 0;
  const sp::PlanResult full = makePlanner(c).plan(kStart, kGoal, kHashSeed);
  c.simplify_max_checks = 40;
  const sp::PlanResult bounded = makePlanner(c).plan(kStart, kGoal, kHashSeed);
  BOOST_TEST_REQUIRE(full.solved());
  BOOST_TEST_REQUIRE(bounded.solved());
  BOOST_TEST(full.checks - full.simplify_checks == bounded.checks - bounded.simplify_checks);
  // The condition is polled between OMPL's shortcut rounds (a round may overrun
  // the budget, and the result is checked whole after): fewer checks, not exactly 40.
  c.simplify_max_checks = 300;
  const sp::PlanResult more = makePlanner(c).plan(kStart, kGoal, kHashSeed);
  BOOST_TEST(bounded.simplify_checks < more.simplify_checks);
  BOOST_TEST(more.simplify_checks < full.simplify_checks);
  BOOST_TEST(pathValidFine(bounded.path));
  BOOST_TEST(bounded.length > full.length);  // simplifyMax shortens further
  BOOST_TEST_MESSAGE("simplify checks: " << bounded.simplify_checks << " (budget 40), " << more.simplify_checks
                                         << " (300), " << full.simplify_checks << " (simplifyMax); length "
                                         << bounded.length << ", " << more.length << ", " << full.length);
}

BOOST_AUTO_TEST_CASE(unsimplified_and_budgeted_runs_are_deterministic) {
  sp::PlannerConfig c = configFor("RRTstar");
  c.simplify = false;
  c.stop_on_first_solution = false;  // refine until the budget: same result twice
  c.max_checks = 30000;
  const sp::MotionPlanner planner = makePlanner(c);
  const sp::PlanResult a = planner.plan(kStart, kGoal, 5);
  makePlanner(configFor("PRM")).plan(kOtherStart, kOtherGoal, 5);
  const sp::PlanResult b = planner.plan(kStart, kGoal, 5);
  BOOST_TEST(a.solved());
  BOOST_TEST(a.checks >= c.max_checks);
  BOOST_TEST(pathHash(a.path) == pathHash(b.path));
  BOOST_TEST(pathValidFine(a.path));
}

/// Child mode of cross_process_paths_match: prints one hash line per planner.
BOOST_AUTO_TEST_CASE(print_path_hashes) {
  BOOST_TEST(!plannerNames().empty());
  if (std::getenv(kHashEnv) == nullptr) return;
  for (const auto& name : plannerNames())
    std::cout << "hash " << name << ' '
              << hex(pathHash(makePlanner(configFor(name)).plan(kStart, kGoal, kHashSeed).path)) << std::endl;
}

BOOST_AUTO_TEST_CASE(cross_process_paths_match) {
  if (std::getenv(kHashEnv) != nullptr) return;  // we are the child
  // The child has run nothing before and has a different OMPL global seed
  // (time-based), so any unseeded RNG shows up as a different path.
  const std::string self = boost::unit_test::framework::master_test_suite().argv[0];
  const std::string command = std::string(kHashEnv) + "=1 '" + self +
                              "' --run_test=print_path_hashes --log_level=nothing --report_level=no "
                              "--color_output=no 2>&1";
  std::FILE* child = popen(command.c_str(), "r");
  BOOST_TEST_REQUIRE(child != nullptr);
  std::map<std::string, std::string> theirs;
  char line[512];
  while (std::fgets(line, sizeof line, child) != nullptr) {
    std::istringstream in(line);
    std::string tag, name, hash;
    if (in >> tag >> name >> hash && tag == "hash") theirs[name] = hash;
  }
  BOOST_TEST(pclose(child) == 0);
  BOOST_TEST(theirs.size() == plannerNames().size());
  for (const auto& name : plannerNames()) {
    // Computed by every_planner_solves_and_repeats after other planners ran (or now).
    if (referenceHashes().count(name) == 0)
      referenceHashes()[name] = pathHash(makePlanner(configFor(name)).plan(kStart, kGoal, kHashSeed).path);
    const std::string ours = hex(referenceHashes()[name]);
    BOOST_TEST(theirs[name] == ours, name << ": child " << theirs[name] << " vs parent " << ours);
  }
}

BOOST_AUTO_TEST_CASE(setup_for_benchmarking_is_seeded) {
  const sp::MotionPlanner planner = makePlanner();
  const auto solve = [&](std::uint64_t seed) {
    auto ss = sp::makeSetup(planner, kStart, kGoal, seed);
    BOOST_TEST(bool(ss->solve(sp::makeTermination(planner, *ss))));
    std::vector<Vector7d> path;
    const auto& p = ss->getSolutionPath();
    for (std::size_t i = 0; i < p.getStateCount(); ++i)
      path.push_back(Eigen::Map<const Vector7d>(
          p.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values));
    return pathHash(path);
  };
  const std::uint64_t a = solve(4);
  solve(5);
  BOOST_TEST(solve(4) == a);
}

// ---------------------------------------------------------------------------
// Time parameterization

namespace {

void checkTrajectory(const sp::JointTrajectory& traj, const std::vector<Vector7d>& path, const Vector7d& vmax,
                     const Vector7d& amax, double dt) {
  const std::size_t n = traj.t.size();
  BOOST_TEST_REQUIRE(n >= 2u);
  BOOST_TEST(traj.q.size() == n);
  BOOST_TEST(traj.qd.size() == n);
  BOOST_TEST(traj.t.back() >= traj.duration());
  BOOST_TEST(traj.t.back() < traj.duration() + dt);
  BOOST_TEST((traj.q.front() == path.front()));
  BOOST_TEST((traj.q.back() == path.back()));
  BOOST_TEST(traj.qd.front().norm() == 0.0);
  BOOST_TEST(traj.qd.back().norm() == 0.0);
  BOOST_TEST_REQUIRE(traj.waypoint_t.size() == path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    Vector7d q, qd;
    traj.sample(traj.waypoint_t[i], q, qd);
    BOOST_TEST((q == path[i]), "waypoint " << i);
    if (i > 0) BOOST_TEST(traj.waypoint_t[i] >= traj.waypoint_t[i - 1]);
  }
  const double tol = 1e-9;
  for (std::size_t i = 0; i < n; ++i) {
    BOOST_TEST(traj.t[i] == static_cast<double>(i) * dt);
    BOOST_TEST(((traj.qd[i].cwiseAbs().array() <= vmax.array() + tol).all()), "velocity sample " << i);
    if (i + 1 < n) {
      const Vector7d v = (traj.q[i + 1] - traj.q[i]) / dt;
      BOOST_TEST(((v.cwiseAbs().array() <= vmax.array() * (1 + 1e-9) + tol).all()), "finite-difference v at " << i);
    }
    if (i > 0 && i + 1 < n) {
      const Vector7d a = (traj.q[i + 1] - 2 * traj.q[i] + traj.q[i - 1]) / (dt * dt);
      BOOST_TEST(((a.cwiseAbs().array() <= amax.array() * (1 + 1e-6) + 1e-6).all()), "finite-difference a at " << i);
    }
  }
  // Starts at rest: the first step needs at most amax.
  const Vector7d a0 = 2 * (traj.q[1] - traj.q[0]) / (dt * dt);
  BOOST_TEST(((a0.cwiseAbs().array() <= amax.array() * (1 + 1e-6) + 1e-6).all()));
}

}  // namespace

BOOST_AUTO_TEST_CASE(time_parameterization_respects_limits_and_waypoints) {
  const sp::MotionPlanner planner = makePlanner();
  const sp::PlanResult r = planner.plan(kStart, kGoal, 7);
  BOOST_TEST_REQUIRE(r.solved());
  const Vector7d vmax = vec({1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0});
  const Vector7d amax = vec({3.0, 3.0, 3.0, 3.0, 8.0, 8.0, 8.0});
  const double dt = 0.002;
  const sp::JointTrajectory traj = sp::timeParameterize(r.path, vmax, amax, dt);
  checkTrajectory(traj, r.path, vmax, amax, dt);
  // Every sample lies inside the box of the knot segment it belongs to, so the
  // motion stays close to the checked path: re-check it against the true boxes.
  for (const auto& q : traj.q) BOOST_TEST(freeExact(q));
  BOOST_TEST_MESSAGE("RRTConnect path: " << r.path.size() << " waypoints, " << r.length << " rad, trajectory "
                                         << traj.duration() << " s");

  // Unsplit segments: same guarantees.
  const sp::JointTrajectory coarse = sp::timeParameterize(r.path, vmax, amax, dt, 0.0);
  checkTrajectory(coarse, r.path, vmax, amax, dt);

  // Deterministic.
  const sp::JointTrajectory again = sp::timeParameterize(r.path, vmax, amax, dt);
  BOOST_TEST(pathHash(again.q) == pathHash(traj.q));

  // sample() reproduces the samples and is clamped.
  Vector7d q, qd;
  traj.sample(traj.t[17], q, qd);
  BOOST_TEST((q - traj.q[17]).norm() < 1e-12);
  BOOST_TEST((qd - traj.qd[17]).norm() < 1e-12);
  traj.sample(traj.t[17] + 0.3 * dt, q, qd);
  BOOST_TEST(((q - traj.q[17]).cwiseAbs().array() <= vmax.array() * dt).all());
  traj.sample(-1.0, q, qd);
  BOOST_TEST((q == r.path.front()));
  traj.sample(traj.duration() + 1.0, q, qd);
  BOOST_TEST((q == r.path.back()));
  BOOST_TEST(qd.norm() == 0.0);
}

// The duration scan skips every h below accelerationBound without testing it:
// sound only if no such h is feasible. Random segments, durations from 1e-4 of
// the bound up to it: none feasible; and the bound is not vacuous (for most
// segments a feasible duration lies within 10x of it).
BOOST_AUTO_TEST_CASE(acceleration_bound_never_excludes_a_feasible_duration) {
  skillseq::Rng rng(20261218);
  const Vector7d vmax = vec({1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0});
  const Vector7d amax = vec({3.0, 3.0, 3.0, 3.0, 8.0, 8.0, 8.0});
  int below_tested = 0, near_feasible = 0, with_bound = 0;
  for (int n = 0; n < 2000; ++n) {
    // As the knot pass makes them: end velocities along the segment [1/s x delta].
    Vector7d p0, p1, m0, m1;
    const double k0 = rng.uniform(0.0, 6.0), k1 = rng.bernoulli(0.2) ? 0.0 : rng.uniform(0.0, 6.0);
    for (int j = 0; j < 7; ++j) {
      p0[j] = rng.uniform(-1.0, 1.0);
      p1[j] = p0[j] + (rng.bernoulli(0.1) ? 0.0 : rng.uniform(-0.2, 0.2));
      m0[j] = k0 * (p1[j] - p0[j]);
      m1[j] = k1 * (p1[j] - p0[j]);
    }
    const double bound = sp::detail::accelerationBound(p1 - p0, m0, m1, amax);
    if (!(bound > 0.0)) continue;
    ++with_bound;
    for (double f = 1e-4; f < 1.0; f *= 1.07) {
      BOOST_TEST_INFO("segment " << n << ", h = " << f << " x bound " << bound);
      BOOST_TEST(!sp::detail::segmentFeasible(p0, p1, m0, m1, f * bound, vmax, amax));
      ++below_tested;
    }
    for (double f = 1.0; f < 10.0; f *= 1.01)
      if (sp::detail::segmentFeasible(p0, p1, m0, m1, f * bound, vmax, amax)) {
        ++near_feasible;
        break;
      }
  }
  BOOST_TEST_MESSAGE(with_bound << " segments with a bound, " << below_tested << " durations below it (all infeasible), "
                                << near_feasible << " feasible within 10x of it");
  BOOST_TEST(with_bound > 1500);
  BOOST_TEST(near_feasible > with_bound / 4);
}

BOOST_AUTO_TEST_CASE(time_parameterization_straight_line_and_corner) {
  const Vector7d vmax = Vector7d::Constant(1.0);
  const Vector7d amax = Vector7d::Constant(2.0);
  const double dt = 0.001;
  // A straight line with a collinear middle waypoint: no stop there, stays on the line.
  const Vector7d a = Vector7d::Zero();
  const Vector7d b = vec({1.0, 0.5, 0, 0, 0, 0, 0});
  const Vector7d c = vec({2.0, 1.0, 0, 0, 0, 0, 0});
  const sp::JointTrajectory line = sp::timeParameterize({a, b, c}, vmax, amax, dt);
  checkTrajectory(line, {a, b, c}, vmax, amax, dt);
  Vector7d q_mid, qd_mid;
  line.sample(line.waypoint_t[1], q_mid, qd_mid);
  BOOST_TEST(qd_mid[0] == 1.0, "no stop at a collinear waypoint");
  for (const auto& q : line.q) BOOST_TEST(std::abs(q[1] - 0.5 * q[0]) < 1e-12);
  // Time-optimal: 2 rad at 1 rad/s with 0.5 s ramps at 2 rad/s^2 = 2.5 s.
  BOOST_TEST(line.duration() >= 2.5 - 1e-9);
  BOOST_TEST(line.duration() < 2.55);

  // A right-angle corner: joint 0 stops, joint 1 starts; the motion stays in
  // the box of each knot segment (within the spacing of the corner).
  const Vector7d corner = vec({1.0, 0.0, 0, 0, 0, 0, 0});
  const Vector7d end = vec({1.0, 1.0, 0, 0, 0, 0, 0});
  const sp::JointTrajectory turn = sp::timeParameterize({a, corner, end}, vmax, amax, dt);
  checkTrajectory(turn, {a, corner, end}, vmax, amax, dt);
  for (const auto& q : turn.q) {
    BOOST_TEST(q[0] <= 1.0 + 1e-12);
    BOOST_TEST(std::min(1.0 - q[0], q[1]) <= sp::kDefaultKnotSpacing + 1e-12);
  }

  // Degenerate inputs.
  const sp::JointTrajectory still = sp::timeParameterize({a, a}, vmax, amax, dt);
  BOOST_TEST(still.t.size() == 1u);
  BOOST_TEST(still.duration() == 0.0);
  BOOST_TEST(still.waypoint_t.size() == 2u);
  BOOST_CHECK_THROW(sp::timeParameterize({}, vmax, amax, dt), skillseq::Error);
  BOOST_CHECK_THROW(sp::timeParameterize({a, b}, vmax, amax, 0.0), skillseq::Error);
  BOOST_CHECK_THROW(sp::timeParameterize({a, b}, Vector7d::Zero(), amax, dt), skillseq::Error);
}
