#include "learning/environment.h"

#include "world/error.h"

namespace skillseq::learning {

void EnvSpec::validate() const {
  const auto n = static_cast<std::size_t>(num_skills);
  requireThat(num_skills >= 1, "the environment's num_skills", num_skills, "must be >= 1");
  requireThat(num_stages >= 1, "the environment's num_stages", num_stages, "must be >= 1");
  requireThat(skill_names.size() == n && bounds.size() == n && reference.size() == n && relative_bounds.size() == n,
              "the environment's per-skill lists", skill_names.size(), "must each have num_skills entries");
  requireThat(contents_half.empty() || contents_half.size() == n, "the environment's contents_half",
              contents_half.size(), "must be empty or have num_skills entries");
  for (const int b : block_entries)
    requireThat(b >= 0 && b + 2 < observation_size, "the environment's block_entries", b,
                "must index a block's x, y, z in the observation");
  requireThat(stage_names.size() == static_cast<std::size_t>(num_stages), "the environment's stage_names",
              stage_names.size(), "must have num_stages entries");
  requireThat(observation_size >= 1 && observation_low.size() == static_cast<std::size_t>(observation_size) &&
                  observation_high.size() == static_cast<std::size_t>(observation_size),
              "the environment's observation bounds", observation_low.size(), "must have observation_size entries");
}

}  // namespace skillseq::learning
