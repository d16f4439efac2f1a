// One episode's layout, sampled from the scene's randomization ranges.
#pragma once

#include <cstdint>

#include "world/rng.h"
#include "world/scene_config.h"

namespace skillseq::world {

struct SceneLayout {
  double cabinet_front_x{0.77};  ///< x of the case's front face [m].
  double cabinet_y{-0.52};       ///< y of the case's centre [m].
  double block_x{0.56};          ///< Block centre [m].
  double block_y{-0.12};
  double block_yaw{0.0};         ///< [rad]
  double drawer_opening{0.0};    ///< Initial slider position [m].
};

/// Draws a layout uniformly from `config.randomization` (closed drawer).
SceneLayout sampleLayout(const SceneConfig& config, Rng& rng);

/// The layout of episode `seed`: sampleLayout on Rng(seed).fork("scene").
SceneLayout layoutForSeed(const SceneConfig& config, std::uint64_t seed);

}  // namespace skillseq::world
