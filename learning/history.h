// The high-level state h_x(n, t): the last n skills before step t (paper §III-A).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "learning/environment.h"

namespace skillseq::learning {

/// Skill instances in chronological order (oldest first), one character per
/// skill: '0' + index, or '0' + num_skills + index for a skill that finished a
/// stage (only with high_level.state: skills_outcomes); the empty string is the
/// start of an episode. Ordered and compact, so it keys std::map and prints in
/// checkpoints as is (the paper's task: '0'..'3', '4'..'7').
using History = std::string;

/// `h` followed by `skill` (marked as having finished a stage if `finished`),
/// keeping only the last `n` skills (n = 0: all); `num_skills` instances.
History extendHistory(const History& h, SkillIndex skill, int n, int num_skills, bool finished = false);

/// "pull:drawer>grasp:block" (chronological; "+" after a skill that finished
/// a stage), "<start>" for the empty history; `names` per skill instance.
std::string describeHistory(const History& h, const std::vector<std::string>& names);

/// @throws skillseq::Error unless every character is a skill of `num_skills`
/// instances, finished or not ("-" reads as empty).
History parseHistory(std::string_view text, int num_skills);

/// The token a checkpoint stores ("-" for the empty history).
std::string historyToken(const History& h);

}  // namespace skillseq::learning
