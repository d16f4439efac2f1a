// A skill instance: one of the four skills with its target object, the
// discrete action a task allows ("pull:top_drawer", "grasp:red",
// "put:top_drawer", "put:on:blue", "put:table_left", "push:top_drawer").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "skills/skill.h"
#include "world/scene_objects.h"

namespace skillseq::skills {

/// What a skill instance acts on.
enum class TargetKind { kDrawer, kBlock, kRegion };

struct SkillInstance {
  SkillId skill{SkillId::kPull};
  TargetKind target_kind{TargetKind::kDrawer};
  int target{0};     ///< Index into the scene's drawers, blocks or regions.
  std::string name;  ///< As written in the task file, e.g. "put:on:blue".
};

/// Parses "skill:target" over `objects`: pull and push take a drawer, grasp a
/// block, put a drawer, a region or "on:" a block. @throws skillseq::Error
/// naming an unknown skill or object, or a target of the wrong kind.
SkillInstance parseSkillInstance(std::string_view text, const world::SceneObjects& objects);

/// The paper's four instances on the default objects: pull:drawer, grasp:block,
/// push:drawer, put:drawer (SkillId order, so instance i is skill i).
std::vector<SkillInstance> defaultSkillInstances();

}  // namespace skillseq::skills
