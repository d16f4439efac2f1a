// The motion scripts of the four skills, one file each (pull.cpp, grasp.cpp,
// push.cpp, put.cpp). Each runs on an executor that has begun the skill.
#pragma once

#include "skills/motion_executor.h"

namespace skillseq::skills::detail {

using world::Vector7d;

void runPull(MotionExecutor& ex, double x, double y);
void runGrasp(MotionExecutor& ex, double x, double y);
void runPush(MotionExecutor& ex, double x, double y);
void runPut(MotionExecutor& ex, double x, double y);

/// The fingers' link indices.
std::vector<int> fingerLinks(const world::World& w);
/// Fingers plus the gripper base and hand links (everything past the wrist).
std::vector<int> gripperLinks(const world::World& w);

}  // namespace skillseq::skills::detail
