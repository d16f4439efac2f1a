#include "learning/task_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skillseq::learning {
namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2;

/// A block's yaw [rad] folded into [-pi/4, pi/4): a cube's faces repeat every
/// quarter turn, and the Grasp aligns with the nearest one.
double foldedBlockYaw(const world::BlockState& b) {
  const Eigen::Matrix3d R = b.X_WB.rotation();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return yaw - kQuarterTurn * std::floor((yaw + kQuarterTurn / 2) / kQuarterTurn);
}

}  // namespace

Observation TaskEnvironment::observe(const skills::Observation& o, const world::WorldState* w) const {
  Observation v(o.begin(), o.end());
  if (observe_yaw_) {
    const world::WorldState s = w ? *w : env_->world().state();
    for (const world::BlockState& b : s.blocks) v.push_back(foldedBlockYaw(b));
  }
  return v;
}

TaskEnvironment::TaskEnvironment(const skills::TaskConfig& config)
    : env_(std::make_unique<skills::TaskEnv>(config)), observe_yaw_(config.env.observe_block_yaw) {
  const world::TableConfig& t = config.scene.table;
  const world::SceneConfig& sc = config.scene;
  const world::SceneObjects& objects = sc.objects;
  const skills::TaskDefinition& task = config.task;
  spec_.task = task.name;
  spec_.num_skills = task.numSkills();
  for (const skills::SkillInstance& k : task.skills) spec_.skill_names.push_back(k.name);
  spec_.num_stages = task.numStages();
  for (const skills::GoalStage& g : task.stages) spec_.stage_names.push_back(g.name);
  spec_.observation_size = skills::observationSize(objects);

  // Normalization: the workspace, per block and per handle. The sampled ranges
  // (world::sampleLayout): a block's centre x, y where it starts (a drawer's
  // block over both of the drawer's positions); a handle's y is its cabinet's,
  // its x the cabinet front's less the closed drawer's handle setback
  // (world::drawerPose) and less the opening, 0 to drawer.travel over an
  // episode. The heights are not sampled (a block on its support or lifted, a
  // handle at a fixed height) and keep the workspace range.
  const double setback = sc.cabinet.depth - sc.cabinet.side_wall - sc.drawer.back_gap - sc.drawer.depth - sc.handle.offset;
  for (std::size_t b = 0; b < objects.blocks.size(); ++b) {
    const skills::Span span = skills::sampledBlockSpan(sc, static_cast<int>(b));
    spec_.observation_low.insert(spec_.observation_low.end(), {t.x[0], t.y[0], t.top_z});
    spec_.observation_high.insert(spec_.observation_high.end(), {t.x[1], t.y[1], t.top_z + 0.5});
    spec_.sampled_low.insert(spec_.sampled_low.end(), {span.x0, span.y0, t.top_z});
    spec_.sampled_high.insert(spec_.sampled_high.end(), {span.x1, span.y1, t.top_z + 0.5});
  }
  for (const world::DrawerObject& d : objects.drawers) {
    spec_.observation_low.insert(spec_.observation_low.end(), {t.x[0], t.y[0], t.top_z});
    spec_.observation_high.insert(spec_.observation_high.end(), {t.x[1], t.y[1], t.top_z + 0.5});
    spec_.sampled_low.insert(spec_.sampled_low.end(), {d.front_x[0] + setback - sc.drawer.travel, d.y[0], t.top_z});
    spec_.sampled_high.insert(spec_.sampled_high.end(), {d.front_x[1] + setback, d.y[1], t.top_z + 0.5});
  }

  // Reference points (skills::TaskConfig::relative_bounds): Grasp and Put on a
  // block its centre, Pull and Push the handle, Put into a drawer its box
  // centre, a fixed offset behind the handle (so its box can be centred on 0
  // like the others), Put on a region the region's centre.
  const double drawer_centre = sc.handle.offset + sc.drawer.depth / 2;
  for (int i = 0; i < spec_.num_skills; ++i) {
    const skills::SkillInstance& k = task.skills[static_cast<std::size_t>(i)];
    learning::ReferencePoint r;
    switch (k.target_kind) {
      case skills::TargetKind::kBlock: {
        const int x = skills::blockObservationIndex(k.target);
        r = {x, x + 1, 0.0, 0.0};
        break;
      }
      case skills::TargetKind::kDrawer: {
        const int x = skills::handleObservationIndex(objects, k.target);
        r = {x, x + 1, k.skill == skills::SkillId::kPut ? drawer_centre : 0.0, 0.0};
        break;
      }
      case skills::TargetKind::kRegion: {
        const world::TableRegion& g = objects.regions[static_cast<std::size_t>(k.target)];
        r = {-1, -1, g.centreX(), g.centreY()};
        break;
      }
    }
    spec_.reference.push_back(r);
    // A drawer's inside about its box centre (the reference; the handle is at
    // the drawer's centre height), as the expert's drawerSpot counts blocks in it.
    const bool holds = k.skill == skills::SkillId::kPut && k.target_kind == skills::TargetKind::kDrawer;
    spec_.contents_half.push_back(holds ? std::array<double, 3>{sc.drawer.depth / 2, sc.drawer.width / 2,
                                                                sc.drawer.height / 2}
                                        : std::array<double, 3>{});
    spec_.bounds.push_back(config.instanceBounds(i));
    spec_.relative_bounds.push_back(config.instanceRelativeBounds(i));
  }
  for (std::size_t b = 0; b < objects.blocks.size(); ++b)
    spec_.block_entries.push_back(skills::blockObservationIndex(static_cast<int>(b)));
  spec_.max_steps = config.env.max_steps;
  if (observe_yaw_)  // after the positions: each block's folded yaw; its sampled range is the scene's, folded
    for (const world::BlockObject& b : objects.blocks) {
      spec_.observation_size += 1;
      spec_.observation_low.push_back(-kQuarterTurn / 2);
      spec_.observation_high.push_back(kQuarterTurn / 2);
      spec_.sampled_low.push_back(std::max(-kQuarterTurn / 2, b.yaw[0]));
      spec_.sampled_high.push_back(std::min(kQuarterTurn / 2, b.yaw[1]));
    }
  spec_.validate();
}

Observation TaskEnvironment::reset(std::uint64_t seed) { return observe(env_->reset(seed)); }

EnvStep TaskEnvironment::step(SkillIndex skill, double x, double y) {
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

std::optional<Action> TaskEnvironment::expertParameters(SkillIndex skill) const {
  return skills::oracleParameters(*env_, skill);
}

std::optional<Action> TaskEnvironment::expertAction() const { return skills::oracleAction(*env_); }

}  // namespace skillseq::learning
