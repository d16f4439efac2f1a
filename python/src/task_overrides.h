// Task configs with key overrides: `TaskEnv(overrides={"planner.planner": "PRM"})`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "skills/task_config.h"

namespace skillseq::python {

/// A dotted key path of the task file ("planner.planner", "env.max_steps") and
/// its new value as YAML text ("PRM", "4", "[0.6, 0.8]").
using TaskOverride = std::pair<std::string, std::string>;

/// Reads the task file at `path` (with its base: chain) and `overrides` as a
/// layer over it (ConfigMap::fromOverrides), validated as TaskConfig::load
/// does: unknown keys and bad values throw ConfigError naming the file's line,
/// or "override" for a key or value the overrides gave. No overrides:
/// exactly TaskConfig::load(path).
/// @throws skillseq::ConfigError for a bad key path, value or file.
skills::TaskConfig loadTaskConfig(const std::string& path, const std::vector<TaskOverride>& overrides);

}  // namespace skillseq::python
