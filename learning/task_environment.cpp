#include "learning/task_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skillseq::learning {
namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2;

/// The block's yaw [rad] folded into [-pi/4, pi/4): a cube's faces repeat every
/// quarter turn, and the Grasp aligns with the nearest one.
double foldedBlockYaw(const world::WorldState& w) {
  const Eigen::Matrix3d R = w.X_WBlock.rotation();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return yaw - kQuarterTurn * std::floor((yaw + kQuarterTurn / 2) / kQuarterTurn);
}

}  // namespace

Observation TaskEnvironment::observe(const skills::Observation& o, const world::WorldState* w) const {
  Observation v(o.begin(), o.end());
  if (observe_yaw_) v.push_back(foldedBlockYaw(w ? *w : env_->world().state()));
  return v;
}

TaskEnvironment::TaskEnvironment(const skills::TaskConfig& config)
    : env_(std::make_unique<skills::TaskEnv>(config)), observe_yaw_(config.env.observe_block_yaw) {
  const world::TableConfig& t = config.scene.table;
  spec_.observation_size = skills::kObservationSize;
  spec_.observation_low = {t.x[0], t.y[0], t.top_z, t.x[0], t.y[0], t.top_z};
  spec_.observation_high = {t.x[1], t.y[1], t.top_z + 0.5, t.x[1], t.y[1], t.top_z + 0.5};
  spec_.bounds = config.bounds;

  // The ranges the scene samples (world::sampleLayout): the block centre's x, y;
  // the handle's y is the cabinet's; its x is the cabinet front's less the closed
  // drawer's handle setback (world.cpp drawerPose) and less the opening, 0 to
  // drawer.travel over an episode. The heights are not sampled (block on the
  // table or lifted, handle at a fixed height) and keep the workspace range; the
  // block yaw is observed only with env.observe_block_yaw (below).
  const world::SceneConfig& sc = config.scene;
  const world::RandomizationConfig& rz = sc.randomization;
  const double setback = sc.cabinet.depth - sc.cabinet.side_wall - sc.drawer.back_gap - sc.drawer.depth - sc.handle.offset;
  spec_.sampled_low = {rz.block_x[0], rz.block_y[0], t.top_z,
                       rz.cabinet_front_x[0] + setback - sc.drawer.travel, rz.cabinet_y[0], t.top_z};
  spec_.sampled_high = {rz.block_x[1], rz.block_y[1], t.top_z + 0.5,
                        rz.cabinet_front_x[1] + setback, rz.cabinet_y[1], t.top_z + 0.5};

  // Reference points (skills::TaskConfig::relative_bounds): observation = block
  // xyz (0..2), handle xyz (3..5). Put aims at the drawer box centre, a fixed
  // offset behind the handle, so its box can be centred on 0 like the others.
  const double drawer_centre = sc.handle.offset + sc.drawer.depth / 2;
  spec_.reference[static_cast<std::size_t>(SkillId::kPull)] = {3, 4, 0.0, 0.0};
  spec_.reference[static_cast<std::size_t>(SkillId::kGrasp)] = {0, 1, 0.0, 0.0};
  spec_.reference[static_cast<std::size_t>(SkillId::kPush)] = {3, 4, 0.0, 0.0};
  spec_.reference[static_cast<std::size_t>(SkillId::kPut)] = {3, 4, drawer_centre, 0.0};
  spec_.relative_bounds = config.relative_bounds;
  spec_.max_steps = config.env.max_steps;
  if (observe_yaw_) {  // index 6: the folded yaw; its sampled range is the scene's, folded
    spec_.observation_size += 1;
    spec_.observation_low.push_back(-kQuarterTurn / 2);
    spec_.observation_high.push_back(kQuarterTurn / 2);
    spec_.sampled_low.push_back(std::max(-kQuarterTurn / 2, rz.block_yaw[0]));
    spec_.sampled_high.push_back(std::min(kQuarterTurn / 2, rz.block_yaw[1]));
  }
}

Observation TaskEnvironment::reset(std::uint64_t seed) { return observe(env_->reset(seed)); }

EnvStep TaskEnvironment::step(SkillId skill, double x, double y) {
  last_ = env_->step(skill, x, y);
  const skills::StepResult& r = last_;
  last_ms_ = r.outcome.totalMs();
  EnvStep s;
  s.reward = r.reward;
  const world::WorldState w = env_->world().state();  // one snapshot: yaw and physics flags
  s.observation = observe(r.observation, &w);
  s.done = r.done;
  s.stage = r.stage;
  s.new_stage = r.new_stage;
  s.invalid = r.invalid;
  s.collision = r.collision;
  s.end_reason = r.end_reason;
  s.solver_messages = w.solver_messages;
  s.diverged = w.diverged;
  return s;
}

std::optional<Action> TaskEnvironment::expertParameters(SkillId skill) const {
  return skills::oracleParameters(*env_, skill);
}

std::optional<Action> TaskEnvironment::expertAction() const { return skills::oracleAction(*env_); }

}  // namespace skillseq::learning
