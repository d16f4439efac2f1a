#include "world/scene.h"

namespace skillseq::world {

SceneLayout sampleLayout(const SceneConfig& config, Rng& rng) {
  const RandomizationConfig& r = config.randomization;
  SceneLayout layout;
  layout.cabinet_front_x = rng.uniform(r.cabinet_front_x[0], r.cabinet_front_x[1]);
  layout.cabinet_y = rng.uniform(r.cabinet_y[0], r.cabinet_y[1]);
  layout.block_x = rng.uniform(r.block_x[0], r.block_x[1]);
  layout.block_y = rng.uniform(r.block_y[0], r.block_y[1]);
  layout.block_yaw = rng.uniform(r.block_yaw[0], r.block_yaw[1]);
  return layout;
}

SceneLayout layoutForSeed(const SceneConfig& config, std::uint64_t seed) {
  Rng rng = Rng(seed).fork("scene");
  return sampleLayout(config, rng);
}

}  // namespace skillseq::world
