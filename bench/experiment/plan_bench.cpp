// plan-bench's seeded query set over sampled scenes, the planners run on it, and their statistics.
#include "bench/experiment/plan_bench.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "planning/ik.h"
#include "planning/ompl_benchmark.h"
#include "world/error.h"
#include "world/fnv_hash.h"
#include "world/rng.h"
#include "world/scene.h"
#include "world/world.h"

namespace skillseq::bench {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kPi = 3.14159265358979323846;
constexpr int kStartFallback = 32;  // redraws before the start falls back to home
constexpr int kGoalFallback = 64;   // ... and the goal to the block pre-grasp
constexpr int kMaxDraws = 128;
constexpr double kJitter = 0.015;   // position jitter of a redrawn pose [m]

double microsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// Wall and CPU stopwatch.
struct Stopwatch {
  Clock::time_point wall{Clock::now()};
  double cpu{threadCpuMs()};
  void record(Timings& t, double scale = 1.0) const {
    t.wall.push_back(microsSince(wall) * scale);
    t.cpu.push_back((threadCpuMs() - cpu) * 1e3 * scale);
  }
};

// Goal kinds by query index (period 8; odd indices have the drawer open).
constexpr PoseKind kGoalCycle[8] = {PoseKind::kHandlePrepose, PoseKind::kBlockPregrasp, PoseKind::kHandlePrepose,
                                    PoseKind::kDrawerPut,     PoseKind::kBlockPregrasp, PoseKind::kDrawerPut,
                                    PoseKind::kHandlePrepose, PoseKind::kDrawerInto};

bool needsOpenDrawer(PoseKind k) { return k == PoseKind::kDrawerPut || k == PoseKind::kDrawerInto; }

PoseKind goalKind(int i) { return kGoalCycle[i % 8]; }

PoseKind startKind(int i) {
  if (i == 0) return PoseKind::kHome;
  const PoseKind prev = goalKind(i - 1);
  const bool open = i % 2 == 1;
  if ((needsOpenDrawer(prev) && !open) || prev == goalKind(i)) return PoseKind::kHome;
  return prev;
}

double yawOf(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

// The block-aligned top-down yaw closest to the home tool yaw (as the Grasp
// skill picks it); `alt` takes the next equivalent one (a quarter turn on).
double blockYaw(const world::WorldState& s, bool alt) {
  const double home_yaw = -kPi / 4;
  const double b = yawOf(s.blocks.at(0).X_WB);
  const double k = std::round((home_yaw - b) / (kPi / 2));
  return b + (k + (alt ? 1.0 : 0.0)) * kPi / 2;
}

// The tool pose of `kind` in scene state `s`. Draw 0 is the nominal pose; later
// draws jitter the position and may take the equivalent grasp variant.
// kDrawerInto always draws its spot in the drawer from `rng`.
Eigen::Isometry3d poseFor(PoseKind kind, const world::WorldState& s, const skills::TaskConfig& c, int draw,
                          Rng& rng) {
  const double t = c.scene.table.top_z;
  Eigen::Vector3d jitter = Eigen::Vector3d::Zero();
  bool alt = false;
  if (draw > 0) {
    jitter.x() = rng.uniform(-kJitter, kJitter);
    jitter.y() = rng.uniform(-kJitter, kJitter);
    alt = rng.bernoulli(0.5);
  }
  switch (kind) {
    case PoseKind::kBlockPregrasp: {
      const Eigen::Vector3d b = s.blocks.at(0).X_WB.translation();
      return planning::topDownToolPose(Eigen::Vector3d(b.x(), b.y(), t + c.grasp.pregrasp_height) + jitter,
                                       blockYaw(s, alt));
    }
    case PoseKind::kHandlePrepose: {
      const Eigen::Vector3d p = s.drawers.at(0).handle - Eigen::Vector3d(c.pull.approach, 0.0, 0.0);
      return planning::forwardToolPose(p + jitter, alt ? -planning::kHandleRoll : planning::kHandleRoll);
    }
    case PoseKind::kDrawerPut: {
      const Eigen::Vector3d d = s.drawers.at(0).X_WDrawer.translation();
      return planning::topDownToolPose(Eigen::Vector3d(d.x(), d.y(), t + c.put.carry_height) + jitter,
                                       blockYaw(s, alt));
    }
    case PoseKind::kDrawerInto: {
      const Eigen::Vector3d d = s.drawers.at(0).X_WDrawer.translation();
      const double rim = c.scene.drawer.centre_z + c.scene.drawer.height / 2;  // above the table
      const double h = rng.bernoulli(0.5) ? c.put.release_height : rim - 0.02;
      const Eigen::Vector3d p(d.x() + rng.uniform(-0.03, 0.03), d.y() + rng.uniform(-0.03, 0.03), t + h);
      return planning::topDownToolPose(p, blockYaw(s, alt) + rng.uniform(-0.3, 0.3));
    }
    case PoseKind::kHome: break;
  }
  SKILLSEQ_DEMAND(false);
  return Eigen::Isometry3d::Identity();
}

}  // namespace

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

std::string_view toString(PoseKind kind) {
  switch (kind) {
    case PoseKind::kHome: return "home";
    case PoseKind::kBlockPregrasp: return "block_pregrasp";
    case PoseKind::kHandlePrepose: return "handle_prepose";
    case PoseKind::kDrawerPut: return "drawer_put";
    case PoseKind::kDrawerInto: return "drawer_into";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------
// QuerySet

QuerySet::QuerySet(const skills::TaskConfig& config, int queries, std::uint64_t seed)
    : config_(config), seed_(seed) {
  if (queries < 0) throw ConfigError("plan-bench: --queries must be >= 0 (got " + std::to_string(queries) + ")");
  world::World world(config_.scene);
  kinematics_ = std::make_shared<const planning::Kinematics>(world.robotPtr());
  finger_q_ = world.fingerTravel();
  Vector7d home;
  for (int j = 0; j < 7; ++j) home[j] = config_.scene.control.home[static_cast<std::size_t>(j)];
  const Rng root = Rng(seed).fork("plan-bench");

  for (int i = 0; i < queries; ++i) {
    PlanQuery q;
    q.index = i;
    q.scene_seed = seed + static_cast<std::uint64_t>(i);
    q.drawer_open = i % 2 == 1;
    q.plan_seed = root.fork(static_cast<std::uint64_t>(i)).fork("planner").nextU64();
    resetToScene(world, q);
    auto model = std::make_unique<planning::CollisionModel>(world.robotPtr(), config_.collision);
    model->syncScene(world);
    const world::WorldState state = world.state();
    const auto valid = [&](const Vector7d& c) { return model->isValid(c, finger_q_); };

    const auto solve = [&](PoseKind kind, int draw, Rng& rng, Vector7d& out) {
      if (kind == PoseKind::kHome) {
        out = home;
        return valid(home);
      }
      const Eigen::Isometry3d X = poseFor(kind, state, config_, draw, rng);
      Rng timing_rng = rng;  // the same restarts, for the timing-only solve below
      const Stopwatch with_collision;
      const planning::IkResult ik = planning::solveIk(*kinematics_, X, home, config_.ik, rng, valid);
      with_collision.record(ik_us_);
      const Stopwatch without;
      planning::solveIk(*kinematics_, X, home, config_.ik, timing_rng);
      without.record(ik_free_us_);
      if (!ik.solved()) return false;
      out = ik.q;
      return true;
    };

    const Rng stream = root.fork(static_cast<std::uint64_t>(i)).fork("poses");
    bool found = false;
    for (int draw = 0; draw < kMaxDraws && !found; ++draw) {
      Rng rng = stream.fork(static_cast<std::uint64_t>(draw));
      q.goal_kind = draw < kGoalFallback ? goalKind(i) : PoseKind::kBlockPregrasp;
      q.start_kind = draw < kStartFallback ? startKind(i) : PoseKind::kHome;
      if (q.start_kind == q.goal_kind) q.start_kind = PoseKind::kHome;
      q.redraws = draw;
      found = solve(q.start_kind, draw, rng, q.start) && solve(q.goal_kind, draw, rng, q.goal) &&
              (q.start - q.goal).norm() > 1e-6;
    }
    if (!found)
      throw Error("plan-bench: query " + std::to_string(i) + " (scene seed " + std::to_string(q.scene_seed) +
                  ", drawer " + (q.drawer_open ? "open" : "closed") + "): no collision-free IK for " +
                  std::string(toString(q.start_kind)) + " -> " + std::string(toString(q.goal_kind)) + " after " +
                  std::to_string(kMaxDraws) + " draws");
    queries_.push_back(q);
    collision_.push_back(std::move(model));
  }
}

void resetToScene(world::World& world, const PlanQuery& query) {
  const world::SceneConfig& c = world.config();
  if (!query.drawer_open) {
    world.reset(query.scene_seed);
    return;
  }
  world::SceneLayout layout = world::layoutForSeed(c, query.scene_seed);
  for (world::DrawerLayout& d : layout.drawers) d.opening = c.drawer.travel;
  Vector7d home;
  for (int j = 0; j < 7; ++j) home[j] = c.control.home[static_cast<std::size_t>(j)];
  world.reset(layout, query.scene_seed, home);
}

QuerySet::~QuerySet() = default;
QuerySet::QuerySet(QuerySet&&) noexcept = default;
QuerySet& QuerySet::operator=(QuerySet&&) noexcept = default;

std::uint64_t QuerySet::hash() const {
  FnvHash h;
  h.add(seed_);
  for (const PlanQuery& q : queries_) {
    h.add(static_cast<std::uint64_t>(q.index));
    h.add(q.scene_seed);
    h.add(static_cast<std::uint64_t>(q.drawer_open));
    h.add(toString(q.start_kind));
    h.add(toString(q.goal_kind));
    for (int j = 0; j < 7; ++j) h.add(q.start[j]);
    for (int j = 0; j < 7; ++j) h.add(q.goal[j]);
    h.add(q.plan_seed);
  }
  return h.value();
}

// ---------------------------------------------------------------------------
// Planners

const std::vector<Exclusion>& excludedFromAll() {
  // Measured on `plan-bench --seed 1` (data/task.yaml, 20000 checks).
  static const std::vector<Exclusion> excluded = {
      {"BFMT",
       "one batch of num_samples = 1000 is too sparse for this scene: 0 of the 16 seed-1 queries the straight line "
       "does not solve; planner.params num_samples: 2000 solves them at ~170000 checks (1.9 s) per query"},
      {"BiTRRT",
       "solves none of the seed-1 queries the straight line does not solve, even with 400000 checks (its transition "
       "test penalizes every extension under the path-length objective)"},
      {"FMT",
       "one batch of num_samples = 1000 is too sparse for this scene: 0 of the 16 seed-1 queries the straight line "
       "does not solve; num_samples: 2000 solves them at ~400000 checks (4.6 s) per query"},
      {"LazyRRT",
       "grows its tree without validity checks, so the check budget does not bound its time: "
       "query 15 of seed 1 ran 236 s (80 s CPU) and found no plan"},
  };
  return excluded;
}

std::vector<std::string> allBenchPlanners(const planning::PlannerRegistry& registry) {
  std::vector<std::string> out;
  for (const std::string& name : registry.names()) {
    const auto& ex = excludedFromAll();
    if (std::none_of(ex.begin(), ex.end(), [&](const Exclusion& e) { return e.name == name; }))
      out.push_back(name);
  }
  return out;
}

planning::PlannerConfig plannerConfigFor(const planning::PlannerConfig& base, const std::string& name,
                                         const planning::PlannerRegistry& registry,
                                         std::vector<std::string>* dropped) {
  planning::PlannerConfig c = base;
  c.planner = name;
  const std::vector<std::string> known = registry.paramNames(name);  // throws for an unknown name
  c.params.clear();
  for (const auto& [key, value] : base.params) {
    if (std::binary_search(known.begin(), known.end(), key))
      c.params[key] = value;
    else if (dropped)
      dropped->push_back(key);
  }
  return c;
}

planning::MotionPlanner makeBenchPlanner(const QuerySet& set, const planning::PlannerConfig& config,
                                         const std::size_t* current) {
  const double finger_q = set.fingerQ();
  return planning::MotionPlanner(
      set.kinematics().lower(), set.kinematics().upper(),
      [&set, current, finger_q](const Vector7d& q) { return set.collision(*current).isValid(q, finger_q); },
      config);
}

std::vector<planning::PlanResult> runPlanner(
    const QuerySet& set, const planning::PlannerConfig& config,
    const std::function<void(const PlanQuery&, const planning::PlanResult&)>& on_result,
    std::vector<double>* cpu_ms) {
  std::size_t current = 0;
  const planning::MotionPlanner planner = makeBenchPlanner(set, config, &current);
  std::vector<planning::PlanResult> results;
  results.reserve(set.size());
  for (current = 0; current < set.size(); ++current) {
    const PlanQuery& q = set.queries()[current];
    const double cpu0 = threadCpuMs();
    results.push_back(planner.plan(q.start, q.goal, q.plan_seed));
    if (cpu_ms) cpu_ms->push_back(threadCpuMs() - cpu0);
    if (on_result) on_result(q, results.back());
  }
  return results;
}

Timings timeValidityChecks(const QuerySet& set, int per_query) {
  Timings us;
  std::vector<Vector7d> states;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const PlanQuery& q = set.queries()[i];
    const planning::CollisionModel& model = set.collision(i);
    states.clear();
    for (int k = 0; k <= per_query + 1; ++k)
      states.push_back(q.start + (static_cast<double>(k) / (per_query + 1)) * (q.goal - q.start));
    int free = 0;
    const Stopwatch batch;
    for (const Vector7d& c : states) free += model.isValid(c, set.fingerQ()) ? 1 : 0;
    batch.record(us, 1.0 / static_cast<double>(states.size()));
    SKILLSEQ_DEMAND(free >= 2);  // start and goal are valid
  }
  return us;
}

// ---------------------------------------------------------------------------
// Statistics

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::uint64_t pathHash(const std::vector<Vector7d>& path) {
  FnvHash h;
  for (const Vector7d& q : path)
    for (int j = 0; j < 7; ++j) h.add(q[j]);
  h.add(static_cast<std::uint64_t>(path.size()));
  return h.value();
}

PlannerStats summarize(const std::string& name, const std::vector<planning::PlanResult>& results,
                       const std::vector<double>& cpu_ms) {
  PlannerStats s;
  s.name = name;
  s.queries = static_cast<int>(results.size());
  std::vector<double> ms, length, checks, simplify, planned;
  FnvHash h;
  for (const planning::PlanResult& r : results) {
    ms.push_back(r.plan_ms + r.simplify_ms);
    checks.push_back(static_cast<double>(r.checks));
    if (!r.direct && r.status != planning::PlanResult::Status::kInvalidStart &&
        r.status != planning::PlanResult::Status::kInvalidGoal) {
      if (r.solved()) simplify.push_back(r.simplify_ms);
      planned.push_back(r.plan_ms + r.simplify_ms);
    }
    if (r.solved()) {
      ++s.solved;
      if (r.direct) ++s.direct;
      length.push_back(r.length);
    }
    h.add(toString(r.status));
    h.add(pathHash(r.path));
  }
  s.success_rate = s.queries > 0 ? static_cast<double>(s.solved) / s.queries : 0.0;
  s.median_ms = median(ms);
  s.p95_ms = percentile(ms, 95.0);
  s.median_path_length = median(length);
  s.median_checks = median(checks);
  s.planned = static_cast<int>(planned.size());
  s.median_planned_ms = median(planned);
  s.median_simplify_ms = median(simplify);
  if (cpu_ms.size() == results.size()) {
    s.median_cpu_ms = median(cpu_ms);
    s.p95_cpu_ms = percentile(cpu_ms, 95.0);
  }
  s.path_hash = h.value();
  return s;
}

// ---------------------------------------------------------------------------
// OMPL's benchmark log

void writeOmplBenchmarkLog(const QuerySet& set, const planning::PlannerConfig& base,
                           const std::vector<std::string>& planners, double time_limit, const std::string& file) {
  if (set.size() == 0 || planners.empty()) throw Error("plan-bench: --ompl-log needs at least one query and planner");
  if (!(time_limit > 0.0)) throw ConfigError("plan-bench: --ompl-time-limit must be > 0");
  std::size_t current = 0;
  const planning::MotionPlanner planner =
      makeBenchPlanner(set, plannerConfigFor(base, planners.front(), planning::defaultPlannerRegistry()), &current);
  planning::OmplBenchmarkRequest request;
  request.time_limit = time_limit;
  request.setup_seed = set.queries().front().plan_seed;
  request.parameters = {{"queries", std::to_string(set.size())}, {"bench_seed", std::to_string(set.seed())}};
  for (const std::string& name : planners)
    request.planners.emplace_back(plannerConfigFor(base, name, planner.registry()),
                                  Rng(set.seed()).fork("ompl-log").fork(name).nextU64());
  std::vector<planning::BenchmarkQuery> queries;
  for (const PlanQuery& q : set.queries()) queries.push_back({q.start, q.goal});
  planning::writeOmplBenchmarkLog(planner, queries, request, [&current](std::size_t j) { current = j; }, file);
}

}  // namespace skillseq::bench
