// `skillseq record`: runs a policy for one episode and writes the episode file
// that `skillseq viewer` turns into a replay page.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/commands.h"
#include "bench/episode_recorder.h"
#include "bench/json_writer.h"
#include "bench/sweep_script.h"
#include "world/error.h"
#include "world/world.h"

namespace skillseq::bench {
namespace {

using world::Vector7d;

struct RecordOptions {
  std::string scene_path = world::defaultScenePath();
  std::uint64_t seed = 1;
  int steps = 5000;  ///< Physics steps; the sim policy's budget (the same default as `sim`).
  std::string policy = "sim";
  std::string out = "episode.json";
  double rate_hz = EpisodeRecorder::kDefaultRateHz;
};

/// Drives `world` (already reset, recorder attached) through one episode and
/// marks its skill segments on `recorder`.
using Policy = std::function<void(world::World& world, EpisodeRecorder& recorder,
                                  const RecordOptions& options)>;

// The scripted sweep of `skillseq sim`, step for step (same targets, same
// hash), with each waypoint as a pseudo-skill whose target is the tool's
// (x, y) at that waypoint. Pseudo-skills have no reward: 0.
void runSweep(world::World& w, EpisodeRecorder& rec, const RecordOptions& o) {
  const double dt = w.config().physics.dt;
  const Vector7d start = w.state().q;
  const std::vector<SweepWaypoint> script = sweepScript(start);
  const world::RobotModel& robot = w.robot();
  const auto toolXy = [&](const Vector7d& q) {
    const Eigen::Vector3d p = robot.linkPoses(q, 0.0).at(static_cast<std::size_t>(robot.arm().tcp)).translation();
    return std::pair{p.x(), p.y()};
  };
  // Segment i covers [ends[i-1], ends[i]) of script time; the last one holds at the end.
  std::vector<double> ends;
  double t_end = 0.0;
  for (const SweepWaypoint& wp : script) ends.push_back(t_end += wp.duration);
  const auto segmentAt = [&](double t) {
    std::size_t i = 0;
    while (i < ends.size() && t >= ends[i]) ++i;
    return i;  // == script.size(): holding after the last waypoint
  };
  const auto begin = [&](std::size_t seg) {
    const bool hold = seg == script.size();
    const Vector7d& q = hold ? script.back().q : script[seg].q;
    const auto [x, y] = toolXy(q);
    std::string name = hold ? "hold" : "sweep " + std::to_string(seg + 1);
    if (!hold && script[seg].close_gripper) name += " (closed)";
    rec.beginSkill(name, x, y);
  };
  const auto end = [&] {
    const world::WorldState s = w.state();
    rec.endSkill(0.0, stageReached(w), s.diverged ? "diverged" : "completed",
                 s.diverged ? "physics diverged" : "");
  };

  Vector7d q, qd;
  bool close = false;
  std::size_t seg = segmentAt(0.0);
  begin(seg);
  for (int i = 0; i < o.steps; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (const std::size_t now = segmentAt(t); now != seg) {
      end();
      begin(seg = now);
    }
    sweepTarget(script, start, t, q, qd, close);
    w.setArmTarget(q, qd);
    if (close) w.closeGripper(); else w.openGripper();
    w.step();
  }
  end();
}

// The registry of policies: `oracle` and RESULTS_DIR arrive with the skills
// and learning libraries; each is one more branch here.
Policy policyFor(const std::string& name) {
  if (name == "sim") return runSweep;
  if (name == "oracle") throw Error("policy 'oracle' needs the skills library (not built yet)");
  if (std::filesystem::is_directory(name))
    throw Error("policy '" + name + "' (a results directory) needs the learning library (not built yet)");
  throw Error("unknown policy '" + name +
              "'; known: sim, oracle, or a results directory of `skillseq train`");
}

void runRecord(const RecordOptions& o) {
  const Policy policy = policyFor(o.policy);
  const world::SceneConfig config = world::SceneConfig::load(o.scene_path);
  world::World w(config);
  w.reset(o.seed);
  EpisodeRecorder rec(o.rate_hz);
  rec.setMeta("policy", o.policy);
  rec.setMetaInteger("seed", o.seed);
  rec.setMeta("scene", o.scene_path);
  rec.attach(w);
  policy(w, rec, o);
  rec.detach();
  rec.write(o.out);
  const world::WorldState s = w.state();
  std::printf("recorded %zu frames (%.2f s simulated, %zu skills, hash %s) to %s\n", rec.frames().size(),
              s.time, rec.skills().size(), hex64(w.stateHash()).c_str(), o.out.c_str());
}

}  // namespace

void addRecordCommands(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* record = app.add_subcommand("record", "Run a policy for one episode and write an episode file for `viewer`");
  record->add_option("--policy", o->policy, "sim (the scripted sweep of `sim`), oracle, or a results directory")
      ->capture_default_str();
  record->add_option("--scene", o->scene_path, "Scene config (YAML)");
  record->add_option("--seed", o->seed, "Episode seed")->capture_default_str();
  record->add_option("--steps", o->steps, "Physics steps (policy sim)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  record->add_option("--rate", o->rate_hz, "Frames per second of simulated time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  record->add_option("--out", o->out, "Episode file (JSON)")->capture_default_str();
  record->callback([o] { runRecord(*o); });
}

}  // namespace skillseq::bench
