// grasp.mode attach: while the fingers close on a block that both have
// touched for 3 consecutive steps, a fixed joint binds it to the hand.
#include <algorithm>

#include "world/detail/world_impl.h"

namespace skillseq::world {

void World::Impl::updateGraspJoint() {
  if (!grasp_attach) return;
  if (!closing) {
    if (grasp_joint) dJointDestroy(grasp_joint);
    grasp_joint = nullptr;
    grasp_touch_steps = 0;
    return;
  }
  if (grasp_joint) return;
  auto touches = [&](int finger, int block) {
    return std::binary_search(touching.begin(), touching.end(),
                              std::make_pair(std::min(finger, block), std::max(finger, block)));
  };
  int held = -1;  // the first block both fingers touch
  for (std::size_t i = 0; i < ids.blocks.size() && held < 0; ++i)
    if (touches(ids.finger_left, ids.blocks[i]) && touches(ids.finger_right, ids.blocks[i])) held = static_cast<int>(i);
  grasp_touch_steps = held >= 0 ? grasp_touch_steps + 1 : 0;
  if (grasp_touch_steps >= 3) {
    const int hand = link_body[static_cast<std::size_t>(robot->link(ids.finger_left).parent)];
    grasp_joint = dJointCreateFixed(world, nullptr);
    dJointAttach(grasp_joint, block_bodies[static_cast<std::size_t>(held)], bodies[static_cast<std::size_t>(hand)].id);
    dJointSetFixed(grasp_joint);
  }
}

}  // namespace skillseq::world
