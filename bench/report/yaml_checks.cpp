// Strict checks on raw YAML nodes, shared by the experiment and pre-registration readers.
#include "bench/report/yaml_checks.h"

#include "world/error.h"

namespace skillseq::bench {

YAML::Node loadYamlFile(const std::string& path, const std::string& cannot_open) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": " + cannot_open);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

void failAt(const std::string& file, const YAML::Node& n, const std::string& msg) {
  const YAML::Mark m = n.Mark();
  throw ConfigError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " + msg);
}

void checkKeys(const std::string& file, const YAML::Node& map, const std::string& where,
               const std::set<std::string>& known) {
  if (!map.IsMap()) failAt(file, map, (where.empty() ? "the file" : where) + ": expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (known.count(k)) continue;
    std::string list;
    for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
    failAt(file, kv.first, "unknown key '" + (where.empty() ? "" : where + ".") + k + "'; known: " + list);
  }
}

}  // namespace skillseq::bench
