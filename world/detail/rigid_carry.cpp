// physics.carry rigid: a block held in the air by both fingers, settled in
// the grasp, rides the hand kinematically (ODE is not stepped) until the
// block or the robot touches anything else, the gripper opens or a guarded
// move starts; then the block is dynamic again with the hand's velocity and
// the contact that ended the ride acts on the next ODE step. Contact steps of
// a carry were 72 % of the stepped physics (issue 25).
#include <algorithm>
#include <cmath>

#include "world/detail/ode_util.h"
#include "world/detail/world_impl.h"

namespace skillseq::world {

using namespace detail;

// The block both fingers touch when nothing else touches it or the robot, or -1.
int World::Impl::heldInAir() const {
  int held = -1;
  for (const auto& [a, b] : touching) {
    const bool ra = isRobot(a), rb = isRobot(b);
    if (!ra && !rb) continue;
    const int link = ra ? a : b, other = ra ? b : a;
    if (!isGripper(link) || !isBlock(other)) return -1;
    if (held >= 0 && held != other) return -1;
    held = other;
  }
  if (held < 0) return -1;
  bool left = false, right = false;
  for (const auto& [a, b] : touching) {
    if (a != held && b != held) continue;
    const int other = a == held ? b : a;
    if (!isRobot(other)) return -1;  // on a support or against another block
    left = left || other == ids.finger_left;
    right = right || other == ids.finger_right;
  }
  return left && right ? parts[static_cast<std::size_t>(held)].object : -1;
}

bool World::Impl::carryAllowed() const {
  return carry_rigid && arm_mode == ArmMode::kHybrid && free_motion != FreeMotion::kDynamic && closing &&
         !whole_arm_compliance && !grasp_joint;
}

// After a dynamic step: counts the steps the held block has been still in
// the hand and begins the ride once it has been for physics.carry_settle_steps.
void World::Impl::updateCarry() {
  const int block = carryAllowed() && kinematic_links == arm_bodies.size() ? heldInAir() : -1;
  bool others_asleep = block >= 0;
  for (std::size_t i = 0; i < block_bodies.size() && others_asleep; ++i)
    if (static_cast<int>(i) != block && dBodyIsEnabled(block_bodies[i])) others_asleep = false;
  for (dBodyID d : drawer_bodies)
    if (others_asleep && dBodyIsEnabled(d)) others_asleep = false;
  if (!others_asleep) {
    carry_still_steps = 0;
    return;
  }
  const dBodyID b = block_bodies[static_cast<std::size_t>(block)];
  const dBodyID hand = bodies[static_cast<std::size_t>(hand_body)].id;
  const dReal* p = dBodyGetPosition(b);
  dVector3 v_hand;
  dBodyGetPointVel(hand, p[0], p[1], p[2], v_hand);
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  const dReal* w_hand = dBodyGetAngularVel(hand);
  const double dv = std::sqrt(std::pow(v[0] - v_hand[0], 2) + std::pow(v[1] - v_hand[1], 2) + std::pow(v[2] - v_hand[2], 2));
  const double dw = std::sqrt(std::pow(w[0] - w_hand[0], 2) + std::pow(w[1] - w_hand[1], 2) + std::pow(w[2] - w_hand[2], 2));
  const double still = config.physics.carry_still_speed;
  if (dv > still || dw * config.block.size / 2 > still || carry_block != block) {
    carry_block = block;
    carry_still_steps = 0;
    return;
  }
  if (++carry_still_steps < config.physics.carry_settle_steps) return;
  // Begin: the block's pose in the hand's frame as FK places the hand, so the
  // ride is a pure function of the kinematic state.
  finger_now = {dJointGetSliderPosition(fingers[0]), dJointGetSliderPosition(fingers[1])};
  robot->linkPoses(q_now, finger_now[0], -finger_now[1], X_now);
  const Eigen::Isometry3d& X_WH = X_now[static_cast<std::size_t>(hand_link)];
  X_HB = X_WH.inverse() * bodyPose(b);
  carried = block;
  carry_fingers = finger_now;
  dBodySetKinematic(b);
  guard_valid = false;
}

// Whether the ride goes on after this step's contact pass.
bool World::Impl::carryHolds() const {
  return carryAllowed() && heldInAir() == carried;
}

// One step of the ride: the arm on its servo law, the fingers where they
// closed on the block, the block fixed in the hand (placed by placeBodies).
void World::Impl::carryStep() {
  dJointGroupEmpty(contact_group);
  q_prev = q_now;
  finger_prev = finger_now;
  q_now = servoStep();
  finger_now = carry_fingers;
  last_free_h = stepLength();
  dt_units += static_cast<std::uint64_t>(step_multiple);
  ++step_count;
  ++kinematic_steps;
  ++carry_steps;
  kinematic_links = arm_bodies.size();
  stale = true;
  last_step_free = true;
  placeBodies();  // the next contact pass reads them
}

// Ends the ride: the block keeps the velocity of its last placement.
void World::Impl::endCarry() {
  const dBodyID b = block_bodies[static_cast<std::size_t>(carried)];
  dBodySetDynamic(b);  // re-applies the stored mass
  dBodyEnable(b);
  carried = -1;
  carry_block = -1;
  carry_still_steps = 0;
}

}  // namespace skillseq::world
