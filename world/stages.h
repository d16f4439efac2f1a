// Stage predicates of the task (paper §IV): pure functions of a world state.
#pragma once

#include "world/scene_config.h"
#include "world/world_state.h"

namespace skillseq::world {

/// Part indices the predicates need (see World::parts()).
struct PartIds {
  int finger_left{-1}, finger_right{-1}, block{-1}, table{-1}, floor{-1};
  int cabinet{-1}, drawer{-1}, handle{-1};
};

struct StageFlags {
  bool drawer_open{false};      ///< Stage 1: opened at least stages.drawer_open.
  bool block_grasped{false};    ///< Stage 2: touching both fingers, between them, lifted.
  /// Stage 3: every corner inside the inner walls, above the floor and below
  /// the rims, no finger touching, and at rest (speed < stages.rest_speed).
  bool block_in_drawer{false};
  bool task_done{false};        ///< Stage 4: drawer closed with the block inside.
  bool block_off_table{false};  ///< Unrecoverable: the block fell.
  bool diverged{false};         ///< Unrecoverable: physics blew up.
};

bool touching(const WorldState& s, int a, int b);
bool drawerOpen(const WorldState& s, const SceneConfig& c);
bool drawerClosed(const WorldState& s, const SceneConfig& c);
bool blockGrasped(const WorldState& s, const SceneConfig& c, const PartIds& p);
bool blockInDrawer(const WorldState& s, const SceneConfig& c, const PartIds& p);
bool blockOffTable(const WorldState& s, const SceneConfig& c);
StageFlags evaluateStages(const WorldState& s, const SceneConfig& c, const PartIds& p);

}  // namespace skillseq::world
