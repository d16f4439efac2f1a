#include "skills/oracle.h"

namespace skillseq::skills {

Action oracleParameters(const TaskEnv& env, SkillId skill) {
  const world::WorldState s = env.world().state();
  const world::SceneConfig& c = env.config().scene;
  switch (skill) {
    case SkillId::kPull:  // the bar centre
      return {skill, s.handle.x(), s.handle.y()};
    case SkillId::kGrasp:  // the block centre
      return {skill, s.X_WBlock.translation().x(), s.X_WBlock.translation().y()};
    case SkillId::kPut:  // over the drawer's centre
      return {skill, s.X_WDrawer.translation().x(), s.X_WDrawer.translation().y()};
    case SkillId::kPush:  // just in front of the bar
      return {skill, s.handle.x() - c.handle.radius - 0.01, s.handle.y()};
  }
  return {};
}

Action oracleAction(const TaskEnv& env) {
  static constexpr SkillId kOrder[4] = {SkillId::kPull, SkillId::kGrasp, SkillId::kPut, SkillId::kPush};
  const int stage = env.stage();
  return oracleParameters(env, kOrder[stage < 4 ? stage : 3]);
}

}  // namespace skillseq::skills
