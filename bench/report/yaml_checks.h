// Strict checks on raw YAML nodes for the bench's own files (experiment configs,
// pre-registrations), read node by node: every error names file:line:col.
#pragma once

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

namespace skillseq::bench {

/// Parses `path`. @throws ConfigError "path: <cannot_open>" for an unreadable
/// file, "path:line:col: ..." for malformed YAML.
YAML::Node loadYamlFile(const std::string& path, const std::string& cannot_open);

/// @throws ConfigError "file:line:col: msg" at `n`.
[[noreturn]] void failAt(const std::string& file, const YAML::Node& n, const std::string& msg);

/// `map` must be a mapping whose keys are all in `known` (`where` prefixes the
/// key in messages; "" for the file's top level). @throws ConfigError.
void checkKeys(const std::string& file, const YAML::Node& map, const std::string& where,
               const std::set<std::string>& known);

}  // namespace skillseq::bench
