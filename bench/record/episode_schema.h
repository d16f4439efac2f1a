// Validation of an episode file (bench/record/episode_recorder.cpp documents the
// format) before `skillseq viewer` inlines it: JSON syntax, required fields,
// types, ranges and frame order. A bad file stops with the first bad field.
#pragma once

#include <string>

namespace skillseq::bench {

/// Checks `text` against the "skillseq-episode" version 1 schema.
/// @throws Error "ORIGIN:LINE: FIELD: what was expected (got ...)" for the first
/// problem, FIELD a path such as frames[3].t or geometry[0].shapes[1].pose.
void validateEpisode(const std::string& text, const std::string& origin);

}  // namespace skillseq::bench
