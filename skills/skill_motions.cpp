#include "skills/detail/skill_motions.h"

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

}  // namespace skillseq::skills::detail
