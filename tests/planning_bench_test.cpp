// Tests of `skillseq plan-bench` and its query set on the real drawer scene:
// every registry planner solves a standard real query with a path that is
// collision-free at a fine resolution; same seed, same paths (in one process
// and across processes); OMPL's benchmark log converts to its SQLite database.
#define BOOST_TEST_MODULE planning_bench_test
#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/experiment/plan_bench.h"
#include "bench/experiment/planner_ablation.h"
#include "planning/collision_model.h"
#include "planning/motion_planner.h"
#include "planning/ompl_access.h"
#include "tests/test_support.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"
#include "world/world.h"

namespace fs = std::filesystem;
namespace sb = skillseq::bench;
namespace sp = skillseq::planning;
using sb::Vector7d;

namespace {

constexpr double kFineStep = 0.005;     // [rad] re-check spacing of returned paths
constexpr int kSetSize = 8;             // one period of the goal-kind cycle
constexpr std::uint64_t kSetSeed = 1;
// Open drawer, from the handle pre-pose (after the pull) to the put pose over
// the drawer. (Query 7, into the drawer, is a narrow goal that the unidirectional
// RRT* family only approaches within 400000 checks.)
constexpr std::size_t kStandard = 3;
constexpr int kSkipReturnCode = 77;     // ctest SKIP_RETURN_CODE of planning_bench_ompl_log_test

const skillseq::skills::TaskConfig& task() {
  static const skillseq::skills::TaskConfig config =
      skillseq::skills::TaskConfig::load(skillseq::skills::defaultTaskPath());
  return config;
}

const sb::QuerySet& querySet() {
  static const sb::QuerySet set(task(), kSetSize, kSetSeed);
  return set;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = sp::defaultPlannerRegistry().names();
  return names;
}

const sb::Exclusion* exclusion(const std::string& name) {
  for (const sb::Exclusion& e : sb::excludedFromAll())
    if (e.name == name) return &e;
  return nullptr;
}

/// The bench's config for `name`, planner forced to run (no straight-line
/// shortcut), with budgets for a test of function, not speed: the task's 20000
/// checks are not enough for the slow half of the registry on a real query.
sp::PlannerConfig functionConfig(const std::string& name) {
  sp::PlannerConfig c = sb::plannerConfigFor(task().planner, name, sp::defaultPlannerRegistry());
  c.try_direct = false;
  c.max_checks = 400000;
  // LBTRRT always spends its whole budget.
  if (name == "LBTRRT") c.max_checks = 40000;
  // FMT/BFMT end after one batch; 1000 samples (OMPL's default) are too sparse
  // here, and FMT checks every edge of its batch.
  if (name == "FMT" || name == "BFMT") c.params["num_samples"] = "2000";
  if (name == "FMT") c.max_checks = 1000000;
  return c;
}

/// Re-checks `path` against an unpadded model of `query`'s scene every
/// kFineStep rad (2-norm) along each segment, vertices included. The planner
/// checks padded shapes at its coarser motion-check step; this is the true
/// geometry in between.
bool pathValidFine(const sb::PlanQuery& query, const std::vector<Vector7d>& path, std::string& where) {
  skillseq::world::World world(task().scene);
  sb::resetToScene(world, query);
  sp::CollisionConfig exact = task().collision;
  exact.padding = 0.0;
  sp::CollisionModel model(world.robotPtr(), exact);
  model.syncScene(world);
  const sp::Kinematics& kin = querySet().kinematics();
  const auto valid = [&](const Vector7d& q) {
    return kin.withinLimits(q) && model.isValid(q, querySet().fingerQ());
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!valid(path[i])) {
      where = "waypoint " + std::to_string(i);
      return false;
    }
    if (i == 0) continue;
    const Vector7d& a = path[i - 1];
    const Vector7d& b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kFineStep)));
    for (int k = 1; k < n; ++k)
      if (!valid(a + (b - a) * (static_cast<double>(k) / n))) {
        where = "segment " + std::to_string(i) + " at " + std::to_string(static_cast<double>(k) / n);
        return false;
      }
  }
  return true;
}

std::string run(const std::string& cmd, int* status = nullptr) {
  std::array<char, 4096> buf{};
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  BOOST_TEST_REQUIRE(pipe != nullptr);
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int rc = pclose(pipe);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

/// The string or number after "key": in the first occurrence at or after `from`.
std::string jsonValue(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return "";
  auto start = at + key.size() + 4;
  if (json[start] == '"') {
    ++start;
    return json.substr(start, json.find('"', start) - start);
  }
  return json.substr(start, json.find_first_of(",}]", start) - start);
}

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("skillseq_planning_bench_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

BOOST_AUTO_TEST_CASE(query_set_is_valid_and_covers_the_pose_kinds) {
  const sb::QuerySet& set = querySet();
  BOOST_TEST_REQUIRE(set.size() == static_cast<std::size_t>(kSetSize));
  std::map<sb::PoseKind, int> goals;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const sb::PlanQuery& q = set.queries()[i];
    BOOST_TEST_CONTEXT("query " << i) {
      BOOST_TEST(q.scene_seed == kSetSeed + i);
      BOOST_TEST(q.drawer_open == (i % 2 == 1));
      BOOST_TEST(set.collision(i).isValid(q.start, set.fingerQ()));
      BOOST_TEST(set.collision(i).isValid(q.goal, set.fingerQ()));
      BOOST_TEST(set.kinematics().withinLimits(q.start));
      BOOST_TEST(set.kinematics().withinLimits(q.goal));
      BOOST_TEST((q.start_kind != q.goal_kind));
    }
    ++goals[q.goal_kind];
  }
  BOOST_TEST(goals[sb::PoseKind::kHandlePrepose] == 3);
  BOOST_TEST(goals[sb::PoseKind::kBlockPregrasp] == 2);
  BOOST_TEST(goals[sb::PoseKind::kDrawerPut] == 2);
  BOOST_TEST(goals[sb::PoseKind::kDrawerInto] == 1);
  // The goal poses are where the kinds say: the tool above the block, in front
  // of the handle, over the drawer.
  skillseq::world::World world(task().scene);
  for (const sb::PlanQuery& q : set.queries()) {
    sb::resetToScene(world, q);
    const skillseq::world::WorldState s = world.state();
    const Eigen::Vector3d p = set.kinematics().tcpPose(q.goal).translation();
    const double t = task().scene.table.top_z;
    BOOST_TEST_CONTEXT("query " << q.index << " goal " << sb::toString(q.goal_kind)) {
      switch (q.goal_kind) {
        case sb::PoseKind::kBlockPregrasp:
          BOOST_TEST((p.head<2>() - s.blocks[0].X_WB.translation().head<2>()).norm() < 0.03);
          BOOST_TEST(std::abs(p.z() - (t + task().grasp.pregrasp_height)) < 1e-3);
          break;
        case sb::PoseKind::kHandlePrepose:
          BOOST_TEST((p - (s.drawers[0].handle - Eigen::Vector3d(task().pull.approach, 0, 0))).norm() < 0.03);
          break;
        case sb::PoseKind::kDrawerPut:
        case sb::PoseKind::kDrawerInto:
          BOOST_TEST(q.drawer_open);
          BOOST_TEST((p.head<2>() - s.drawers[0].X_WDrawer.translation().head<2>()).norm() < 0.05);
          break;
        case sb::PoseKind::kHome: BOOST_TEST(false); break;
      }
    }
  }
  // The standard query of the next test needs a planner: its straight line collides.
  std::size_t current = kStandard;
  const sp::MotionPlanner planner = sb::makeBenchPlanner(set, task().planner, &current);
  const sb::PlanQuery& standard = set.queries()[kStandard];
  BOOST_TEST(!planner.isMotionValid(standard.start, standard.goal));
}

BOOST_AUTO_TEST_CASE(poses_without_ik_are_redrawn_deterministically) {
  // A weak IK (12 iterations, one restart) misses many poses: the set redraws
  // them from its stream and still comes out the same twice.
  skillseq::skills::TaskConfig weak = task();
  weak.ik.max_iterations = 12;
  weak.ik.restarts = 1;
  const sb::QuerySet a(weak, kSetSize, kSetSeed);
  const sb::QuerySet b(weak, kSetSize, kSetSeed);
  int redraws = 0;
  for (const sb::PlanQuery& q : a.queries()) redraws += q.redraws;
  BOOST_TEST(redraws > 0);
  BOOST_TEST(a.hash() == b.hash());
  BOOST_TEST(a.hash() != querySet().hash());
  for (std::size_t i = 0; i < a.size(); ++i) {
    BOOST_TEST(a.collision(i).isValid(a.queries()[i].start, a.fingerQ()));
    BOOST_TEST(a.collision(i).isValid(a.queries()[i].goal, a.fingerQ()));
  }
}

BOOST_DATA_TEST_CASE(every_planner_solves_the_standard_real_query, boost::unit_test::data::make(plannerNames()),
                     name) {
  // Excluded from 'all' and not run here: it solves none of the real queries
  // that need a planner (see excludedFromAll()).
  if (name == "BiTRRT") {
    BOOST_TEST_REQUIRE(exclusion(name) != nullptr);
    BOOST_TEST_MESSAGE(name << " skipped: " << exclusion(name)->reason);
    return;
  }
  const sb::QuerySet& set = querySet();
  const sb::PlanQuery& q = set.queries()[kStandard];
  std::size_t current = kStandard;
  const sp::MotionPlanner planner = sb::makeBenchPlanner(set, functionConfig(name), &current);
  sp::OmplLogCapture log(ompl::msg::LOG_ERROR);
  const sp::PlanResult r = planner.plan(q.start, q.goal, q.plan_seed);
  BOOST_TEST_MESSAGE(name << ": " << sp::toString(r.status) << ", " << r.checks << " checks, " << r.plan_ms << " + "
                          << r.simplify_ms << " ms, length " << r.length);
  BOOST_TEST(log.errors() == 0, log.text());
  BOOST_TEST_REQUIRE(r.solved(), name << ": " << sp::toString(r.status) << " after " << r.checks << " checks");
  BOOST_TEST(!r.direct);
  BOOST_TEST_REQUIRE(r.path.size() >= 2u);
  BOOST_TEST(r.path.front() == q.start);
  BOOST_TEST(r.path.back() == q.goal);
  std::string where;
  BOOST_TEST(pathValidFine(q, r.path, where), name << ": collides at " << where);
}

BOOST_AUTO_TEST_CASE(same_seed_same_paths_in_one_process_whatever_ran_before) {
  sp::PlannerConfig c = sb::plannerConfigFor(task().planner, "RRTConnect", sp::defaultPlannerRegistry());
  c.try_direct = false;  // every query exercises the planner and the simplifier
  const std::vector<sp::PlanResult> first = sb::runPlanner(querySet(), c);
  // Something else in between: another set, another planner.
  const sb::QuerySet other(task(), 4, kSetSeed + 100);
  const std::vector<sp::PlanResult> other_results =
      sb::runPlanner(other, sb::plannerConfigFor(task().planner, "KPIECE1", sp::defaultPlannerRegistry()));
  // A fresh set from the same seed: the same queries and, planned again, the same paths.
  const sb::QuerySet again_set(task(), kSetSize, kSetSeed);
  BOOST_TEST(again_set.hash() == querySet().hash());
  BOOST_TEST(other.hash() != querySet().hash());
  const std::vector<sp::PlanResult> again = sb::runPlanner(again_set, c);
  BOOST_TEST_REQUIRE(first.size() == again.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    BOOST_TEST_CONTEXT("query " << i) {
      BOOST_TEST(first[i].solved());
      BOOST_TEST(first[i].checks == again[i].checks);
      BOOST_TEST(sb::pathHash(first[i].path) == sb::pathHash(again[i].path));
    }
  }
  BOOST_TEST(sb::summarize("RRTConnect", first).path_hash == sb::summarize("RRTConnect", again).path_hash);
}

BOOST_AUTO_TEST_CASE(same_seed_same_paths_across_processes) {
  const std::string cmd = std::string(SKILLSEQ_CLI) + " plan-bench --planners RRTConnect --queries 5 --seed 3 --json";
  int rc_a = -1, rc_b = -1;
  const std::string a = run(cmd, &rc_a);
  const std::string b = run(cmd, &rc_b);
  BOOST_TEST(rc_a == 0);
  BOOST_TEST(rc_b == 0);
  // Exactly one JSON object on stdout, on one line.
  BOOST_TEST_REQUIRE(a.size() > 2u);
  BOOST_TEST(a.front() == '{');
  BOOST_TEST(a.substr(a.size() - 2) == "}\n");
  BOOST_TEST(a.find('\n') == a.size() - 1);
  for (const char* key : {"name", "success_rate", "median_path_length", "median_checks", "path_hash", "queries",
                          "seed", "query_hash"})
    BOOST_TEST_CONTEXT(key) {
      BOOST_TEST(!jsonValue(a, key).empty());
      BOOST_TEST(jsonValue(a, key) == jsonValue(b, key));
    }
  for (const char* key : {"median_ms", "p95_ms"}) BOOST_TEST(!jsonValue(a, key).empty());
  BOOST_TEST(jsonValue(a, "queries") == "5");
  BOOST_TEST(jsonValue(a, "seed") == "3");

  // The same numbers in this process, after everything the other tests ran.
  const sb::QuerySet set(task(), 5, 3);
  const sb::PlannerStats mine =
      sb::summarize("RRTConnect", sb::runPlanner(set, sb::plannerConfigFor(task().planner, "RRTConnect",
                                                                            sp::defaultPlannerRegistry())));
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(mine.path_hash));
  BOOST_TEST(jsonValue(a, "path_hash") == hash);
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(set.hash()));
  BOOST_TEST(jsonValue(a, "query_hash") == hash);

  // A different seed gives different queries and paths.
  const std::string c = run(std::string(SKILLSEQ_CLI) + " plan-bench --planners RRTConnect --queries 5 --seed 4 --json");
  BOOST_TEST(jsonValue(c, "query_hash") != jsonValue(a, "query_hash"));
  BOOST_TEST(jsonValue(c, "path_hash") != jsonValue(a, "path_hash"));
}

BOOST_AUTO_TEST_CASE(planner_ablation_table_has_each_variants_planner_stats) {
  // Two variants: the default task (RRTConnect) and a copy whose planner is PRM.
  const fs::path dir = fs::temp_directory_path() / ("skillseq_planning_bench_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string prm_task = (dir / "prm.task.yaml").string();
  {
    // The shipped task with only the planner swapped, as a planner variant is made.
    std::string text = skillseq::test::slurp(skillseq::skills::defaultTaskPath());
    const std::string from = "planner: RRTConnect";
    BOOST_TEST_REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "planner: PRM");
    text.replace(text.find("scene: scenes/drawer.yaml"), std::string("scene: scenes/drawer.yaml").size(),
                 "scene: " + skillseq::world::dataDir() + "/scenes/drawer.yaml");
    std::ofstream out(prm_task);
    out << text;
  }
  sb::writePlanBench(dir.string(), {{"improved", skillseq::skills::defaultTaskPath()}, {"improved-prm", prm_task}}, 4, 2);
  std::ifstream in(dir / sb::kPlanBenchFile);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    rows.push_back(f);
  }
  BOOST_TEST_REQUIRE(rows.size() == 3u);
  BOOST_TEST(rows[0][0] == "variant");
  BOOST_TEST(rows[0][11] == "path_hash");
  const sb::QuerySet set(task(), 4, 2);
  const auto registry = sp::defaultPlannerRegistry();
  for (const auto& [row, planner] : {std::pair<std::size_t, std::string>{1, "RRTConnect"}, {2, "PRM"}}) {
    BOOST_TEST_CONTEXT(planner) {
      BOOST_TEST_REQUIRE(rows[row].size() == 12u);
      BOOST_TEST(rows[row][1] == planner);
      const sb::PlannerStats s =
          sb::summarize(planner, sb::runPlanner(set, sb::plannerConfigFor(task().planner, planner, registry)));
      BOOST_TEST(rows[row][2] == "4");
      BOOST_TEST(std::stoi(rows[row][3]) == s.solved);
      char hash[17];
      std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.path_hash));
      BOOST_TEST(rows[row][11] == hash);
    }
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(unknown_planner_is_a_config_error) {
  int rc = 0;
  const std::string out =
      run(std::string(SKILLSEQ_CLI) + " plan-bench --planners RRTConect --queries 1 2>&1", &rc);
  BOOST_TEST(rc == 2);
  BOOST_TEST(out.find("unknown planner 'RRTConect'; known: ") != std::string::npos, out);
  const std::string list = run(std::string(SKILLSEQ_CLI) + " plan-bench --list");
  for (const std::string& name : plannerNames()) BOOST_TEST(list.find(name) != std::string::npos, name);
}

// Run on its own by the ctest entry planning_bench_ompl_log_test, which treats
// exit code 77 as skipped (planning_bench_test filters it out). Exits 77 when
// ompl_benchmark_statistics (Debian package ompl-demos) is not installed.
BOOST_AUTO_TEST_CASE(ompl_log_converts_to_a_sqlite_database) {
  int rc = -1;
  const std::string tool = run("command -v ompl_benchmark_statistics", &rc);
  if (rc != 0 || tool.empty()) {
    std::fprintf(stderr, "skipped: ompl_benchmark_statistics not found (Debian package ompl-demos)\n");
    std::exit(kSkipReturnCode);
  }
  const std::filesystem::path dir = scratchDir("ompl_log");
  const std::string log = (dir / "x.log").string();
  const std::string db = (dir / "x.db").string();
  std::filesystem::remove(db);
  const std::string out = run(std::string(SKILLSEQ_CLI) + " plan-bench --queries 3 --ompl-log '" + log +
                                  "' --ompl-time-limit 0.2 2>&1",
                              &rc);
  BOOST_TEST_REQUIRE(rc == 0, out);
  BOOST_TEST_REQUIRE(std::filesystem::exists(log));
  const std::string stats = run("ompl_benchmark_statistics '" + log + "' -d '" + db + "' 2>&1", &rc);
  BOOST_TEST(rc == 0, stats);
  BOOST_TEST_REQUIRE(std::filesystem::exists(db));
  BOOST_TEST(std::filesystem::file_size(db) > 0u);
  // One run per planner and query, if python3 can count them.
  const std::string python = run("command -v python3", &rc);
  if (rc == 0 && !python.empty()) {
    const std::string count = run("python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
                                  "print(c.execute('select count(*) from runs').fetchone()[0], "
                                  "c.execute('select count(*) from plannerConfigs').fetchone()[0])\" '" +
                                      db + "'",
                                  &rc);
    BOOST_TEST(rc == 0);
    const std::size_t planners = sb::allBenchPlanners(sp::defaultPlannerRegistry()).size();
    BOOST_TEST(count == std::to_string(3 * planners) + " " + std::to_string(planners) + "\n");
  }
  std::filesystem::remove_all(dir.parent_path());
}
