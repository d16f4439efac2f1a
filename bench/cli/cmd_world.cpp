// `skillseq scene` and `skillseq sim`: the world on its own, no planning.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/json_writer.h"
#include "bench/record/sweep_script.h"
#include "planning/reachability.h"
#include "world/world.h"

namespace skillseq::bench {
namespace {

using world::Vector7d;

Json isometryJson(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond r(X.linear());
  return Json::object()
      .set("position", std::vector<double>{p.x(), p.y(), p.z()})
      .set("quaternion_wxyz", std::vector<double>{r.w(), r.x(), r.y(), r.z()});
}

void runScene(const std::string& scene_path, std::uint64_t seed, bool json) {
  const world::SceneConfig config = world::SceneConfig::load(scene_path);
  world::World w(config);
  w.reset(seed);
  const planning::Kinematics kinematics(w.robotPtr());
  const planning::SceneReachability reach = planning::checkReachability(w, kinematics, planning::IkConfig{});
  const world::WorldState s = w.state();
  const world::SceneLayout& l = w.layout();
  if (json) {
    Json r = Json::object();
    r.set("handle_closed", reach.handle_closed)
        .set("handle_open", reach.handle_open)
        .set("block", reach.block)
        .set("put", reach.put)
        .set("all", reach.all());
    Json out = Json::object();
    out.set("seed", seed)
        .set("cabinet", isometryJson(s.X_WCabinet))
        .set("cabinet_front_x", l.cabinet_front_x)
        .set("handle", std::vector<double>{s.handle.x(), s.handle.y(), s.handle.z()})
        .set("block", isometryJson(s.X_WBlock))
        .set("block_yaw", l.block_yaw)
        .set("tcp", isometryJson(s.X_WT))
        .set("reachable", r);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("scene %s, seed %llu\n", scene_path.c_str(), static_cast<unsigned long long>(seed));
  std::printf("  cabinet centre   (%.4f, %.4f, %.4f)  front face x %.4f\n",
              s.X_WCabinet.translation().x(), s.X_WCabinet.translation().y(),
              s.X_WCabinet.translation().z(), l.cabinet_front_x);
  std::printf("  handle (closed)  (%.4f, %.4f, %.4f)\n", s.handle.x(), s.handle.y(), s.handle.z());
  std::printf("  block            (%.4f, %.4f, %.4f)  yaw %.4f rad\n", s.X_WBlock.translation().x(),
              s.X_WBlock.translation().y(), s.X_WBlock.translation().z(), l.block_yaw);
  std::printf("  tool at home     (%.4f, %.4f, %.4f)\n", s.X_WT.translation().x(),
              s.X_WT.translation().y(), s.X_WT.translation().z());
  auto yes = [](bool b) { return b ? "reachable" : "NOT reachable"; };
  std::printf("  handle closed %s, handle open %s, block %s, put over drawer %s\n", yes(reach.handle_closed),
              yes(reach.handle_open), yes(reach.block), yes(reach.put));
}

void runSim(const std::string& scene_path, std::uint64_t seed, int steps, bool json) {
  const world::SceneConfig config = world::SceneConfig::load(scene_path);
  world::World w(config);
  w.reset(seed);
  const Vector7d start = w.state().q;
  const std::vector<SweepWaypoint> script = sweepScript(w);
  const auto t_begin = std::chrono::steady_clock::now();  // measured, never decisive
  Vector7d q, qd;
  bool close = false;
  for (int i = 0; i < steps; ++i) {
    sweepTarget(script, start, static_cast<double>(i) * config.physics.dt, q, qd, close);
    w.setArmTarget(q, qd);
    if (close) w.closeGripper(); else w.openGripper();
    w.step();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  const world::WorldState s = w.state();
  int handle_contacts = 0, table_contacts = 0;
  for (const world::ContactRecord& c : w.contactLog()) {
    const bool robot = w.isRobotPart(c.a) || w.isRobotPart(c.b);
    if (robot && (c.a == w.partIds().handle || c.b == w.partIds().handle)) handle_contacts += c.steps;
    if (robot && (c.a == w.partIds().table || c.b == w.partIds().table)) table_contacts += c.steps;
  }
  const double steps_per_s = wall > 0 ? steps / wall : 0.0;
  const double rtf = steps_per_s * config.physics.dt;
  if (json) {
    Json out = Json::object();
    out.set("hash", hex64(w.stateHash()))
        .set("seed", seed)
        .set("steps", steps)
        .set("sim_time", s.time)
        .set("steps_per_s", steps_per_s)
        .set("real_time_factor", rtf)
        .set("diverged", s.diverged)
        .set("drawer_opening", s.drawer_opening)
        .set("robot_handle_contact_steps", handle_contacts)
        .set("robot_table_contact_steps", table_contacts);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("sim seed %llu: %d steps (%.2f s simulated)\n", static_cast<unsigned long long>(seed),
              steps, s.time);
  std::printf("  state hash        %s\n", hex64(w.stateHash()).c_str());
  std::printf("  steps per second  %.0f (real-time factor %.1f)\n", steps_per_s, rtf);
  std::printf("  robot-handle contact steps %d, robot-table %d, drawer opening %.4f m%s\n",
              handle_contacts, table_contacts, s.drawer_opening, s.diverged ? ", DIVERGED" : "");
}

}  // namespace

void addWorldCommands(CLI::App& app) {
  struct Options {
    std::string scene_path = world::defaultScenePath();
    std::uint64_t seed = 1;
    int steps = 5000;
    bool json = false;
  };
  auto o = std::make_shared<Options>();

  CLI::App* scene = app.add_subcommand("scene", "Print the sampled scene of a seed");
  scene->add_option("--scene", o->scene_path, "Scene config (YAML)");
  scene->add_option("--seed", o->seed, "Episode seed")->check(CLI::NonNegativeNumber);
  scene->add_flag("--json", o->json, "One JSON object on stdout");
  scene->callback([o] { runScene(o->scene_path, o->seed, o->json); });

  CLI::App* sim = app.add_subcommand("sim", "Step a scripted arm sweep and print the state hash");
  sim->add_option("--scene", o->scene_path, "Scene config (YAML)");
  sim->add_option("--seed", o->seed, "Episode seed")->check(CLI::NonNegativeNumber);
  sim->add_option("--steps", o->steps, "Physics steps")->check(CLI::PositiveNumber);
  sim->add_flag("--json", o->json, "One JSON object on stdout");
  sim->callback([o] { runSim(o->scene_path, o->seed, o->steps, o->json); });
}

}  // namespace skillseq::bench
