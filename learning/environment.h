// What a learner sees of a task: reset(seed) and step(skill, x, y) with the
// paper's staged rewards. TaskEnvironment adapts skills::TaskEnv; ToyEnv is a
// fast stand-in with the same stage structure for tests.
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
using skills::SkillId;
using skills::kNumSkills;
using Observation = std::vector<double>;

inline constexpr int kNumStages = 4;  ///< Open, grasp, put, close (paper §IV-A).

/// The result of one skill execution.
struct EnvStep {
  double reward{0.0};
  Observation observation;  ///< After the step.
  bool done{false};
  int stage{0};           ///< Highest stage reached so far in the episode (0..kNumStages).
  int new_stage{0};       ///< Stage finished by this step, 0 if none.
  bool invalid{false};    ///< The step finished no stage.
  bool collision{false};  ///< The step collided (or dropped the object).
  std::string end_reason;  ///< Why the episode ended ("" while running).
  int solver_messages{0};  ///< Physics solver messages (ODE LCP errors) since the episode's reset.
  bool diverged{false};    ///< The physics diverged (NaN, runaway speed, too many solver messages).
};

/// A skill's reference point read from an observation: (obs[x_index] + dx, obs[y_index] + dy).
struct ReferencePoint {
  int x_index{0};
  int y_index{1};
  double dx{0.0};
  double dy{0.0};
  std::array<double, 2> at(const std::vector<double>& obs) const {
    return {obs[static_cast<std::size_t>(x_index)] + dx, obs[static_cast<std::size_t>(y_index)] + dy};
  }
};

/// Fixed facts about an environment a learner is built for.
struct EnvSpec {
  int observation_size{0};
  std::vector<double> observation_low;   ///< Normalization bounds per observation entry (the workspace).
  std::vector<double> observation_high;  ///< (> observation_low).
  /// The ranges the scene samples per observation entry (low_level.input_bounds:
  /// randomization); same size as observation_low, sampled_high > sampled_low.
  std::vector<double> sampled_low, sampled_high;
  std::array<ParamBounds, kNumSkills> bounds;  ///< Each skill's (x, y) exploration region (world frame).
  /// low_level.parameter_frame: object. Each skill's reference point (the object
  /// it acts on) and its (x, y) region relative to that point.
  std::array<ReferencePoint, kNumSkills> reference;
  std::array<ParamBounds, kNumSkills> relative_bounds;
  int max_steps{10};                     ///< Skill calls per episode.

  const ParamBounds& boundsOf(SkillId s) const { return bounds[static_cast<std::size_t>(s)]; }
  const ParamBounds& relativeBoundsOf(SkillId s) const { return relative_bounds[static_cast<std::size_t>(s)]; }
  const ReferencePoint& referenceOf(SkillId s) const { return reference[static_cast<std::size_t>(s)]; }
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual const EnvSpec& spec() const = 0;
  /// Starts the episode of `seed` (same seed, same scene).
  virtual Observation reset(std::uint64_t seed) = 0;
  /// Runs one skill; throws skillseq::Error after `done`.
  virtual EnvStep step(SkillId skill, double x, double y) = 0;
  /// An expert's parameters for `skill` in the current state, if the env has one.
  virtual std::optional<Action> expertParameters(SkillId skill) const = 0;
  /// An expert's next action in the current state, if the env has one.
  virtual std::optional<Action> expertAction() const = 0;
  virtual int stage() const = 0;
};

/// Index of a skill in [0, kNumSkills).
inline int skillIndex(SkillId s) { return static_cast<int>(s); }
inline SkillId skillAt(int i) { return static_cast<SkillId>(i); }

}  // namespace skillseq::learning
