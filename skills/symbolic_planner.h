// The task's symbolic model and a breadth-first planner over it: each skill
// instance has preconditions and effects on which drawers are open and where
// each block is, the goal stages are conjunctions of predicates, and the
// shortest skill sequence through every stage in order is the expert's plan
// (STRIPS-style; Fikes and Nilsson 1971).
#pragma once

#include <vector>

#include "skills/skill_instance.h"
#include "world/predicates.h"
#include "world/scene_config.h"
#include "world/world_state.h"

namespace skillseq::skills {

/// Where a block is, symbolically.
struct BlockPlace {
  enum class Kind { kTable, kRegion, kDrawer, kBlock, kHeld };
  Kind kind{Kind::kTable};
  int index{-1};  ///< The region, drawer or block below (-1 for table and held).
  bool operator==(const BlockPlace&) const = default;
  auto operator<=>(const BlockPlace&) const = default;
};

struct SymbolicState {
  std::vector<char> open;          ///< Per drawer.
  std::vector<BlockPlace> blocks;  ///< Per block.
  bool operator==(const SymbolicState&) const = default;
  auto operator<=>(const SymbolicState&) const = default;
};

/// The state a scene starts in: its drawers' open flags and each block's
/// support (a block on the table whose sampling range lies in a region is at it).
SymbolicState initialState(const world::SceneObjects& objects);
/// The symbolic state of a world state: open(d) from the opening, and per
/// block the first of holding, in(d), on(b2), at(r) that holds, else the table.
SymbolicState abstractState(const world::WorldState& s, const world::SceneConfig& c, const world::PartIds& ids);

bool applicable(const SymbolicState& s, const SkillInstance& skill);
/// The state after `skill` (which must be applicable).
SymbolicState apply(const SymbolicState& s, const SkillInstance& skill);
bool holds(const world::Predicate& p, const SymbolicState& s);

/// A goal stage's conjunction.
using Conjunction = std::vector<world::Predicate>;

struct SkillPlan {
  bool found{false};
  std::vector<int> skills;  ///< Indices into the task's skill instances, in order.
  int stages{0};            ///< Highest stage some sequence reaches (all of them if found).
};

/// The shortest sequence of at most `max_length` skills from `start`, with
/// `stage` stages already reached, that reaches every stage in order (a stage
/// counts once its conjunction holds after a skill, as in the environment).
/// Ties go to the earlier skill in `skills`.
SkillPlan planSkills(const SymbolicState& start, int stage, const std::vector<SkillInstance>& skills,
                     const std::vector<Conjunction>& stages, int max_length);

}  // namespace skillseq::skills
