#include "task_overrides.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::python {
namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : key + '.') {
    if (c != '.') {
      part += c;
      continue;
    }
    if (part.empty()) throw ConfigError("override '" + key + "': expected a dotted key such as planner.planner");
    parts.push_back(part);
    part.clear();
  }
  return parts;
}

}  // namespace

skills::TaskConfig loadTaskConfig(const std::string& path, const std::vector<TaskOverride>& overrides) {
  if (overrides.empty()) return skills::TaskConfig::load(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read the task file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(path + ": the task file is not a mapping");
  for (const auto& [key, value_text] : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      throw ConfigError("override '" + key + "': bad value '" + value_text + "': " + e.what());
    }
    const std::vector<std::string> parts = splitKey(key);
    // Node::reset rebinds; `node = node[k]` would assign through the reference.
    YAML::Node node;
    node.reset(root);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = node[parts[i]];
      if (child.IsDefined() && !child.IsNull() && !child.IsMap())
        throw ConfigError("override '" + key + "': '" + parts[i] + "' holds a value, not a section of keys");
      if (!child.IsDefined() || child.IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[i]]);
    }
    node[parts.back()] = value;
  }
  YAML::Emitter out;
  out << root;
  ConfigMap map = ConfigMap::fromString(out.c_str(), path + " (with overrides)");
  skills::TaskConfig c = skills::TaskConfig::read(map, std::filesystem::path(path).parent_path().string());
  map.finish();
  c.source = path;
  return c;
}

}  // namespace skillseq::python
