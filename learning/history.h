// The high-level state h_x(n, t): the last n skills before step t (paper §III-A).
#pragma once

#include <string>
#include <string_view>

#include "learning/environment.h"

namespace skillseq::learning {

/// Skills in chronological order (oldest first), one character '0'..'3' per
/// SkillId, or '4'..'7' for a skill that finished a stage (only with
/// high_level.state: skills_outcomes); the empty string is the start of an
/// episode. Ordered and compact, so it keys std::map and prints in checkpoints as is.
using History = std::string;

/// `h` followed by `skill` (marked as having finished a stage if `finished`),
/// keeping only the last `n` skills (n = 0: all).
History extendHistory(const History& h, SkillId skill, int n, bool finished = false);

/// "pull>grasp" (chronological; "pull+" for a skill that finished a stage),
/// "<start>" for the empty history.
std::string describeHistory(const History& h);

/// @throws skillseq::Error unless every character is '0'..'7' ("-" reads as empty).
History parseHistory(std::string_view text);

/// The token a checkpoint stores ("-" for the empty history).
std::string historyToken(const History& h);

}  // namespace skillseq::learning
