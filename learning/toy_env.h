// A fast 2-D stand-in for the drawer task with the same stage structure, for
// tests and quick experiments: each skill finishes its stage only in order and
// only within `tolerance` of a target that depends on the state.
#pragma once

#include "learning/environment.h"
#include "world/config_reader.h"

namespace skillseq::learning {

/// Field names are the keys under `environment.toy:`.
struct ToyConfig {
  double tolerance{0.05};  ///< Success radius (inf-norm) around each target; in (0, 0.5].
  double travel{0.2};      ///< How far the "drawer" (handle) moves when opened; in [0, 0.5].
  int max_steps{10};       ///< Skill calls per episode; in [1, 1000].
  skills::RewardConfig rewards;  ///< The paper's rewards, as skills::TaskConfig's `env.rewards`.

  void validate() const;  ///< @throws ConfigError naming the field.
  static ToyConfig read(ConfigMap& map);
};

/// The state: a handle h = (hx, hy) sampled in [0.6, 0.8] x [0.2, 0.4] and a
/// block b sampled in [0.2, 0.4] x [0.6, 0.8] (unit workspace). The observation
/// mirrors skills::TaskEnv's: (bx, by, bz, hx, hy, hz). Targets: Pull at h (opens:
/// hx -= travel), Grasp at b (bz = 0.3), Put at (hx + 0.1, hy) (block into the
/// drawer), Push at (hx - 0.05, hy) (closes: done). A wrong skill aimed within
/// tolerance of the handle is a collision.
class ToyEnv final : public Environment {
 public:
  explicit ToyEnv(const ToyConfig& config = {});
  const EnvSpec& spec() const override { return spec_; }
  Observation reset(std::uint64_t seed) override;
  /// Skill i is skills::SkillId i (pull, grasp, push, put).
  EnvStep step(SkillIndex skill, double x, double y) override;
  std::optional<Action> expertParameters(SkillIndex skill) const override;
  std::optional<Action> expertAction() const override;
  int stage() const override { return stage_; }

 private:
  Observation observation() const;
  std::array<double, 2> target(skills::SkillId skill) const;
  ToyConfig config_;
  EnvSpec spec_;
  double hx_{0}, hy_{0}, bx_{0}, by_{0}, bz_{0};
  int stage_{0};
  int steps_{0};
  bool done_{true};
};

}  // namespace skillseq::learning
