#include "skills/detail/skill_motions.h"

#include <algorithm>

namespace skillseq::skills::detail {

std::vector<int> fingerLinks(const world::World& w) {
  return {w.robot().arm().finger_left, w.robot().arm().finger_right};
}

std::vector<int> gripperLinks(const world::World& w) {
  // Every link rigidly attached past the last arm joint, plus the fingers.
  const world::RobotModel& r = w.robot();
  std::vector<int> out;
  for (std::size_t i = 0; i < r.links().size(); ++i) {
    int p = static_cast<int>(i);
    while (p >= 0 && p != r.arm().joints[6]) p = r.link(p).parent;
    if (p == r.arm().joints[6] && static_cast<int>(i) != r.arm().joints[6]) out.push_back(static_cast<int>(i));
  }
  return out;
}

int heldBlock(const world::World& w) {
  const world::PartIds& p = w.partIds();
  const auto& touching = w.touching();
  auto touches = [&](int a, int b) {
    return std::binary_search(touching.begin(), touching.end(), std::make_pair(std::min(a, b), std::max(a, b)));
  };
  for (std::size_t i = 0; i < p.blocks.size(); ++i)
    if (touches(p.blocks[i], p.finger_left) && touches(p.blocks[i], p.finger_right)) return static_cast<int>(i);
  return -1;
}

}  // namespace skillseq::skills::detail
