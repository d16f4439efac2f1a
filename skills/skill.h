// The paper's four parameterized skills (its Table I) and what executing one reports.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace skillseq::skills {

/// Each skill takes an (x, y) parameter in the world frame [m].
enum class SkillId { kPull = 0, kGrasp = 1, kPush = 2, kPut = 3 };
inline constexpr int kNumSkills = 4;
inline constexpr std::array<SkillId, kNumSkills> kAllSkills{SkillId::kPull, SkillId::kGrasp,
                                                          SkillId::kPush, SkillId::kPut};

/// "pull", "grasp", "push", "put".
std::string_view toString(SkillId skill);
/// @throws skillseq::ConfigError naming the known skills.
SkillId skillFromString(std::string_view name);

enum class SkillStatus {
  kCompleted,         ///< The motion ran to its end (a stage may or may not follow).
  kUnreachable,       ///< No IK solution for a pose the skill needs.
  kNoPlan,            ///< The planner found no collision-free motion.
  kCollision,         ///< Stopped: an unexpected contact during execution.
  kTrackingError,     ///< The arm could not follow its trajectory.
  kPhysicsDiverged,   ///< The simulation blew up.
};

/// "completed", "unreachable", "no_plan", "collision", "tracking_error", "physics_diverged".
std::string_view toString(SkillStatus status);

/// What one skill execution did and what it cost.
struct SkillOutcome {
  SkillStatus status{SkillStatus::kCompleted};
  std::string reason;          ///< Which phase failed and why; empty when completed.
  bool collision{false};       ///< A contact outside the phase's allowed ones happened.
  std::string collision_pair;  ///< The first such pair, "link|part".
  std::uint64_t sim_steps{0};  ///< Physics steps taken.
  double ik_ms{0.0};           ///< Wall time in IK (measured, never decisive).
  double plan_ms{0.0};         ///< Wall time in OMPL planning and Cartesian lines.
  double physics_ms{0.0};      ///< Wall time stepping ODE.
  double shortcut_ms{0.0};     ///< Of plan_ms: OMPL path simplification.
  double sync_ms{0.0};         ///< Of plan_ms: syncing the collision scene with the world.
  double contact_ms{0.0};      ///< Of physics_ms: the contact monitor.

  bool completed() const { return status == SkillStatus::kCompleted; }
  double totalMs() const { return ik_ms + plan_ms + physics_ms; }
};

}  // namespace skillseq::skills
