// Every scene the randomization can sample is within the arm's reach: the
// ranges in data/scenes/drawer.yaml are chosen so (shared/facts/workspace.md).
#define BOOST_TEST_MODULE reachability_test
#include <boost/test/unit_test.hpp>

#include "planning/reachability.h"
#include "world/scene_config.h"

namespace sw = skillseq::world;
namespace sp = skillseq::planning;

BOOST_AUTO_TEST_CASE(two_hundred_sampled_scenes_are_reachable) {
  const sw::SceneConfig config = sw::SceneConfig::load(sw::defaultScenePath());
  sw::World w(config);
  const sp::Kinematics kinematics(w.robotPtr());
  int ok = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    w.reset(seed);
    const sp::SceneReachability r = sp::checkReachability(w, kinematics, sp::IkConfig{});
    BOOST_TEST_CONTEXT("seed " << seed) {
      BOOST_TEST_REQUIRE(r.drawers.size() == 1u);
      BOOST_TEST_REQUIRE(r.blocks.size() == 1u);
      BOOST_TEST(r.drawers[0].handle_closed);
      BOOST_TEST(r.drawers[0].handle_open);
      BOOST_TEST(static_cast<bool>(r.blocks[0]));
      BOOST_TEST(r.drawers[0].put);
    }
    ok += r.all();
    BOOST_TEST((w.layout().blocks[0].x == sw::layoutForSeed(config, seed).blocks[0].x));  // left as it was
  }
  BOOST_TEST_MESSAGE(ok << "/200 scenes fully reachable");
}

BOOST_AUTO_TEST_CASE(a_cabinet_out_of_reach_is_reported) {
  sw::SceneConfig far = sw::SceneConfig::load(sw::defaultScenePath());
  far.table.x = {0.35, 2.5};
  far.objects.drawers.at(0).front_x = {1.6, 1.6};
  sw::World w(far);
  w.reset(1);
  const sp::Kinematics kinematics(w.robotPtr());
  const sp::SceneReachability r = sp::checkReachability(w, kinematics, sp::IkConfig{});
  BOOST_TEST(!r.drawers[0].handle_closed);
  BOOST_TEST(!r.drawers[0].put);
  BOOST_TEST(static_cast<bool>(r.blocks[0]));
  BOOST_TEST(!r.all());
}
