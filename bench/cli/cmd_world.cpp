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
#include "skills/task_config.h"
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

// The scene of `seed`: the task's objects (--task) or the scene file's default ones.
world::SceneConfig sceneConfig(const std::string& scene_path, const std::string& task) {
  if (!task.empty()) return skills::TaskConfig::load(skills::resolveTaskPath(task)).scene;
  return world::SceneConfig::load(scene_path);
}

void runScene(const world::SceneConfig& config, const std::string& source, std::uint64_t seed, bool json) {
  world::World w(config);
  w.reset(seed);
  const planning::Kinematics kinematics(w.robotPtr());
  const planning::SceneReachability reach = planning::checkReachability(w, kinematics, planning::IkConfig{});
  const world::WorldState s = w.state();
  const world::SceneLayout& l = w.layout();
  const world::SceneObjects& o = config.objects;
  if (json) {
    Json drawers = Json::array();
    for (std::size_t k = 0; k < s.drawers.size(); ++k) {
      const world::DrawerState& d = s.drawers[k];
      drawers.push(Json::object()
                       .set("name", o.drawers[k].name)
                       .set("cabinet", isometryJson(d.X_WCabinet))
                       .set("cabinet_front_x", l.drawers[k].front_x)
                       .set("opening", d.opening)
                       .set("handle", std::vector<double>{d.handle.x(), d.handle.y(), d.handle.z()})
                       .set("reachable", Json::object()
                                             .set("handle_closed", reach.drawers[k].handle_closed)
                                             .set("handle_open", reach.drawers[k].handle_open)
                                             .set("put", reach.drawers[k].put)));
    }
    Json blocks = Json::array();
    for (std::size_t i = 0; i < s.blocks.size(); ++i)
      blocks.push(Json::object()
                      .set("name", o.blocks[i].name)
                      .set("pose", isometryJson(s.blocks[i].X_WB))
                      .set("yaw", l.blocks[i].yaw)
                      .set("reachable", reach.blocks[i] != 0));
    Json out = Json::object();
    out.set("seed", seed).set("drawers", drawers).set("blocks", blocks).set("tcp", isometryJson(s.X_WT)).set("reachable", reach.all());
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  auto yes = [](bool b) { return b ? "reachable" : "NOT reachable"; };
  std::printf("scene %s, seed %llu\n", source.c_str(), static_cast<unsigned long long>(seed));
  for (std::size_t k = 0; k < s.drawers.size(); ++k) {
    const world::DrawerState& d = s.drawers[k];
    std::printf("  drawer %-10s cabinet centre (%.4f, %.4f, %.4f)  front face x %.4f, opening %.3f\n",
                o.drawers[k].name.c_str(), d.X_WCabinet.translation().x(), d.X_WCabinet.translation().y(),
                d.X_WCabinet.translation().z(), l.drawers[k].front_x, d.opening);
    std::printf("    handle         (%.4f, %.4f, %.4f): closed %s, open %s, put over it %s\n", d.handle.x(), d.handle.y(),
                d.handle.z(), yes(reach.drawers[k].handle_closed), yes(reach.drawers[k].handle_open),
                yes(reach.drawers[k].put));
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    const Eigen::Vector3d b = s.blocks[i].X_WB.translation();
    std::printf("  block  %-10s (%.4f, %.4f, %.4f)  yaw %.4f rad, %s\n", o.blocks[i].name.c_str(), b.x(), b.y(), b.z(),
                l.blocks[i].yaw, yes(reach.blocks[i] != 0));
  }
  std::printf("  tool at home     (%.4f, %.4f, %.4f)\n", s.X_WT.translation().x(), s.X_WT.translation().y(),
              s.X_WT.translation().z());
}

void runSim(const world::SceneConfig& config, std::uint64_t seed, int steps, bool json) {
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
  const auto kind = [&](int part) { return w.parts()[static_cast<std::size_t>(part)].kind; };
  for (const world::ContactRecord& c : w.contactLog()) {
    const bool robot = w.isRobotPart(c.a) || w.isRobotPart(c.b);
    if (robot && (kind(c.a) == world::PartKind::kHandle || kind(c.b) == world::PartKind::kHandle)) handle_contacts += c.steps;
    if (robot && (c.a == w.partIds().table || c.b == w.partIds().table)) table_contacts += c.steps;
  }
  // The sweep pushes the first drawer's handle.
  const double opening = s.drawers.empty() ? 0.0 : s.drawers.front().opening;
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
        .set("drawer_opening", opening)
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
              handle_contacts, table_contacts, opening, s.diverged ? ", DIVERGED" : "");
}

}  // namespace

void addWorldCommands(CLI::App& app) {
  struct Options {
    std::string scene_path = world::defaultScenePath();
    std::string task;
    std::uint64_t seed = 1;
    int steps = 5000;
    bool json = false;
  };
  auto o = std::make_shared<Options>();

  CLI::App* scene = app.add_subcommand("scene", "Print the sampled scene of a seed");
  scene->add_option("--scene", o->scene_path, "Scene config (YAML)");
  scene->add_option("--task", o->task, "A task (file or shipped name, `skillseq tasks`): its objects in the scene");
  scene->add_option("--seed", o->seed, "Episode seed")->check(CLI::NonNegativeNumber);
  scene->add_flag("--json", o->json, "One JSON object on stdout");
  scene->callback([o] {
    runScene(sceneConfig(o->scene_path, o->task), o->task.empty() ? o->scene_path : o->task, o->seed, o->json);
  });

  CLI::App* sim = app.add_subcommand("sim", "Step a scripted arm sweep and print the state hash");
  sim->add_option("--scene", o->scene_path, "Scene config (YAML)");
  sim->add_option("--task", o->task, "A task (file or shipped name): its objects in the scene");
  sim->add_option("--seed", o->seed, "Episode seed")->check(CLI::NonNegativeNumber);
  sim->add_option("--steps", o->steps, "Physics steps")->check(CLI::PositiveNumber);
  sim->add_flag("--json", o->json, "One JSON object on stdout");
  sim->callback([o] { runSim(sceneConfig(o->scene_path, o->task), o->seed, o->steps, o->json); });
}

}  // namespace skillseq::bench
