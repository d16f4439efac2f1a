#include "skills/skill_instance.h"

#include "world/error.h"

namespace skillseq::skills {
namespace {

std::string kindOf(const world::SceneObjects& o, const std::string& name) {
  if (o.drawerIndex(name) >= 0) return "a drawer";
  if (o.blockIndex(name) >= 0) return "a block";
  if (o.regionIndex(name) >= 0) return "a region";
  return "";
}

[[noreturn]] void wrongTarget(std::string_view text, const world::SceneObjects& o, const std::string& name,
                              const std::string& expected) {
  const std::string kind = kindOf(o, name);
  if (kind.empty()) throw Error("skill '" + std::string(text) + "': unknown object '" + name + "'");
  throw Error("skill '" + std::string(text) + "': '" + name + "' is " + kind + ", expected " + expected);
}

}  // namespace

SkillInstance parseSkillInstance(std::string_view text, const world::SceneObjects& o) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos || colon + 1 >= text.size())
    throw Error("skill '" + std::string(text) + "': expected skill:target, e.g. pull:drawer or put:on:blue");
  SkillInstance s;
  s.name = std::string(text);
  s.skill = skillFromString(text.substr(0, colon));
  std::string target(text.substr(colon + 1));
  switch (s.skill) {
    case SkillId::kPull:
    case SkillId::kPush:
      s.target_kind = TargetKind::kDrawer;
      s.target = o.drawerIndex(target);
      if (s.target < 0) wrongTarget(text, o, target, "a drawer");
      break;
    case SkillId::kGrasp:
      s.target_kind = TargetKind::kBlock;
      s.target = o.blockIndex(target);
      if (s.target < 0) wrongTarget(text, o, target, "a block");
      break;
    case SkillId::kPut:
      if (target.rfind("on:", 0) == 0) {
        target = target.substr(3);
        s.target_kind = TargetKind::kBlock;
        s.target = o.blockIndex(target);
        if (s.target < 0) wrongTarget(text, o, target, "a block (put:on:BLOCK)");
      } else if (o.drawerIndex(target) >= 0) {
        s.target_kind = TargetKind::kDrawer;
        s.target = o.drawerIndex(target);
      } else {
        s.target_kind = TargetKind::kRegion;
        s.target = o.regionIndex(target);
        if (s.target < 0) wrongTarget(text, o, target, "a drawer, a region or on:BLOCK");
      }
      break;
  }
  return s;
}

std::vector<SkillInstance> defaultSkillInstances() {
  return {{SkillId::kPull, TargetKind::kDrawer, 0, "pull:drawer"},
          {SkillId::kGrasp, TargetKind::kBlock, 0, "grasp:block"},
          {SkillId::kPush, TargetKind::kDrawer, 0, "push:drawer"},
          {SkillId::kPut, TargetKind::kDrawer, 0, "put:drawer"}};
}

}  // namespace skillseq::skills
