#include "skills/skill.h"

#include "world/error.h"

namespace skillseq::skills {

std::string_view toString(SkillId skill) {
  switch (skill) {
    case SkillId::kPull: return "pull";
    case SkillId::kGrasp: return "grasp";
    case SkillId::kPush: return "push";
    case SkillId::kPut: return "put";
  }
  return "?";
}

SkillId skillFromString(std::string_view name) {
  for (SkillId s : kAllSkills)
    if (toString(s) == name) return s;
  throw ConfigError("unknown skill '" + std::string(name) + "'; known: pull, grasp, push, put");
}

std::string_view toString(SkillStatus status) {
  switch (status) {
    case SkillStatus::kCompleted: return "completed";
    case SkillStatus::kUnreachable: return "unreachable";
    case SkillStatus::kNoPlan: return "no_plan";
    case SkillStatus::kCollision: return "collision";
    case SkillStatus::kTrackingError: return "tracking_error";
    case SkillStatus::kPhysicsDiverged: return "physics_diverged";
  }
  return "?";
}

}  // namespace skillseq::skills
