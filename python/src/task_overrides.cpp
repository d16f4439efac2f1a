#include "task_overrides.h"

#include "world/config_reader.h"

namespace skillseq::python {

skills::TaskConfig loadTaskConfig(const std::string& path, const std::vector<TaskOverride>& overrides) {
  if (overrides.empty()) return skills::TaskConfig::load(path);
  // The overrides as the top layer over the file and its base: chain.
  const ConfigMap layer = ConfigMap::fromOverrides(overrides, "override");
  return skills::TaskConfig::load(path, &layer);
}

}  // namespace skillseq::python
