// The motion scripts of the four skills, one file each (pull.cpp, grasp.cpp,
// push.cpp, put.cpp). Each runs on an executor that has begun the skill, on
// the target of its skill instance.
#pragma once

#include "skills/motion_executor.h"
#include "skills/skill_instance.h"

namespace skillseq::skills::detail {

using world::Vector7d;

void runPull(MotionExecutor& ex, double x, double y, const SkillInstance& skill);
void runGrasp(MotionExecutor& ex, double x, double y, const SkillInstance& skill);
void runPush(MotionExecutor& ex, double x, double y, const SkillInstance& skill);
void runPut(MotionExecutor& ex, double x, double y, const SkillInstance& skill);

/// The fingers' link indices.
std::vector<int> fingerLinks(const world::World& w);
/// Fingers plus the gripper base and hand links (everything past the wrist).
std::vector<int> gripperLinks(const world::World& w);
/// The block both fingers touch now, -1 if none.
int heldBlock(const world::World& w);

}  // namespace skillseq::skills::detail
