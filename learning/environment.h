// What a learner sees of a task: reset(seed) and step(skill, x, y) with the
// task's staged rewards, and the spec that sizes every learner (envpool's
// EnvSpec: how many skill instances, stages and observation entries).
// TaskEnvironment adapts skills::TaskEnv; ToyEnv is a fast stand-in with the
// paper's stage structure for tests.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skills/oracle.h"
#include "skills/skill.h"
#include "skills/task_config.h"

namespace skillseq::learning {

using skills::Action;
using skills::ParamBounds;
using Observation = std::vector<double>;
/// A skill instance of the environment, 0 .. EnvSpec::num_skills - 1.
using SkillIndex = skills::SkillIndex;

/// The result of one skill execution.
struct EnvStep {
  double reward{0.0};
  Observation observation;  ///< After the step.
  bool done{false};
  int stage{0};           ///< Highest stage reached so far in the episode (0..EnvSpec::num_stages).
  int new_stage{0};       ///< Stage finished by this step, 0 if none.
  bool invalid{false};    ///< The step finished no stage.
  bool collision{false};  ///< The step collided (or dropped the object).
  std::string end_reason;  ///< Why the episode ended ("" while running).
  int solver_messages{0};  ///< Physics solver messages (ODE LCP errors) since the episode's reset.
  bool diverged{false};    ///< The physics diverged (NaN, runaway speed, too many solver messages).
};

/// A skill's reference point read from an observation: (obs[x_index] + dx,
/// obs[y_index] + dy); an index of -1 reads 0 (a fixed point, such as a region's centre).
struct ReferencePoint {
  int x_index{0};
  int y_index{1};
  double dx{0.0};
  double dy{0.0};
  std::array<double, 2> at(const std::vector<double>& obs) const {
    return {(x_index < 0 ? 0.0 : obs[static_cast<std::size_t>(x_index)]) + dx,
            (y_index < 0 ? 0.0 : obs[static_cast<std::size_t>(y_index)]) + dy};
  }
};

/// Fixed facts about an environment a learner is built for; every size a
/// learner, a result file or a plot has comes from here.
struct EnvSpec {
  std::string task;                      ///< The task's name ("toy" for ToyEnv).
  int num_skills{0};                     ///< Skill instances (the discrete actions).
  std::vector<std::string> skill_names;  ///< Per instance, e.g. "put:on:blue".
  int num_stages{0};                     ///< Goal stages.
  std::vector<std::string> stage_names;  ///< Per stage.
  int observation_size{0};
  std::vector<double> observation_low;   ///< Normalization bounds per observation entry (the workspace).
  std::vector<double> observation_high;  ///< (> observation_low).
  /// The ranges the scene samples per observation entry (low_level.input_bounds:
  /// randomization); same size as observation_low, sampled_high > sampled_low.
  std::vector<double> sampled_low, sampled_high;
  std::vector<ParamBounds> bounds;  ///< Per instance: its (x, y) exploration region (world frame).
  /// low_level.parameter_frame: object. Per instance: its reference point (the
  /// object it acts on) and its (x, y) region relative to that point.
  std::vector<ReferencePoint> reference;
  std::vector<ParamBounds> relative_bounds;
  /// low_level.input: target_contents. Per instance: where its target holds
  /// blocks, a box of these half sizes about its reference point (x, y) and
  /// the reference's z entry (a Put into a drawer: the drawer's inside); all 0:
  /// the target holds none. Empty: the environment has no blocks to report.
  std::vector<std::array<double, 3>> contents_half;
  /// The observation index of each block's x (y and z follow), for contents_half.
  std::vector<int> block_entries;
  int max_steps{10};                     ///< Skill calls per episode.

  const ParamBounds& boundsOf(SkillIndex s) const { return bounds[static_cast<std::size_t>(s)]; }
  const ParamBounds& relativeBoundsOf(SkillIndex s) const { return relative_bounds[static_cast<std::size_t>(s)]; }
  const ReferencePoint& referenceOf(SkillIndex s) const { return reference[static_cast<std::size_t>(s)]; }
  /// contents_half of `s`, or all 0 when the environment gives none.
  std::array<double, 3> contentsOf(SkillIndex s) const {
    return contents_half.empty() ? std::array<double, 3>{} : contents_half[static_cast<std::size_t>(s)];
  }
  const std::string& skillName(SkillIndex s) const { return skill_names[static_cast<std::size_t>(s)]; }
  /// @throws skillseq::ConfigError naming the first inconsistent size.
  void validate() const;
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual const EnvSpec& spec() const = 0;
  /// Starts the episode of `seed` (same seed, same scene).
  virtual Observation reset(std::uint64_t seed) = 0;
  /// Runs skill instance `skill`; throws skillseq::Error after `done`.
  virtual EnvStep step(SkillIndex skill, double x, double y) = 0;
  /// An expert's parameters for `skill` in the current state, if the env has one.
  virtual std::optional<Action> expertParameters(SkillIndex skill) const = 0;
  /// An expert's next action in the current state, if the env has one.
  virtual std::optional<Action> expertAction() const = 0;
  virtual int stage() const = 0;
};

}  // namespace skillseq::learning
