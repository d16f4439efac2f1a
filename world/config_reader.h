// Validated reading of YAML config files: every error names file:line, the key
// and what was expected; keys nobody reads are reported as unknown. A map can
// stack layers (a base file, the file over it, overrides): each key is read
// from the topmost layer that has it, and its errors name that layer's line.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace skillseq {

/// One mapping in a config file. Reading a key marks it known; `finish()`
/// then rejects every key that was not read. Absent keys keep their default.
class ConfigMap {
 public:
  /// @throws ConfigError "file:line:col: ..." for unreadable or malformed YAML.
  static ConfigMap loadFile(const std::string& path);
  /// `origin` stands for the file name in messages.
  static ConfigMap fromString(const std::string& text, const std::string& origin);
  /// Dotted keys with YAML values ("planner.planner" -> "PRM"), as a map whose
  /// messages name "origin 'key'". @throws ConfigError for a bad key or value.
  static ConfigMap fromOverrides(const std::vector<std::pair<std::string, std::string>>& overrides,
                                 const std::string& origin);
  /// A mapping already parsed as part of a larger file (an experiment's
  /// learner overrides): messages name `file` and the node's own line.
  static ConfigMap fromNode(const YAML::Node& mapping, const std::string& file);
  /// `top`'s keys over `base`'s: sections merge key by key, any other value
  /// (lists included) replaces the base's. Neither map may have been read yet.
  static ConfigMap layered(const ConfigMap& base, const ConfigMap& top);

  bool has(std::string_view key) const;
  /// Every key of every layer, sorted.
  std::vector<std::string> keys() const;
  /// The mapping under `key`; an empty map if absent. @throws if not a mapping.
  ConfigMap section(std::string_view key);

  void read(std::string_view key, double& value);
  void read(std::string_view key, int& value);
  void read(std::string_view key, std::uint64_t& value);
  void read(std::string_view key, bool& value);
  void read(std::string_view key, std::string& value);
  void read(std::string_view key, std::vector<double>& value);
  /// A list of strings (a single string reads as a list of one).
  void read(std::string_view key, std::vector<std::string>& value);
  /// The mapping under `key` as a map of its own (empty if absent): the key
  /// counts as read here, and the returned map's finish() checks its keys (to
  /// layer it over another file, as a task's scene_overrides over its scene).
  ConfigMap detach(std::string_view key);
  /// The mappings of a list under `key` (empty if absent), each a section of
  /// this map ("key[i]" in messages). @throws if not a list of mappings.
  std::vector<ConfigMap> list(std::string_view key);
  template <std::size_t N>
  void read(std::string_view key, std::array<double, N>& value) {
    std::vector<double> v(value.begin(), value.end());  // logged (resolved()) even when absent
    read(key, v);
    if (!has(key)) return;
    if (v.size() != N) fail(key, "expected a list of " + std::to_string(N) + " numbers");
    for (std::size_t i = 0; i < N; ++i) value[i] = v[i];
  }
  /// Reads a number and checks lo <= value <= hi (inclusive).
  void read(std::string_view key, double& value, double lo, double hi);
  void read(std::string_view key, int& value, int lo, int hi);
  /// Reads a string that must be one of `choices`.
  void readChoice(std::string_view key, std::string& value, const std::vector<std::string>& choices);

  /// @throws ConfigError at `key`'s line (or the map's line if absent).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  /// Rejects unread keys, here and in every section taken from this map.
  void finish() const;

  /// Every key read so far through this map, its sections and the map it was
  /// taken from, in read order, as (dotted key, resolved value as text); keys
  /// absent from the file show the default the reader kept. Lets a test
  /// compare what an empty file and a shipped file resolve to, field by field.
  std::vector<std::pair<std::string, std::string>> resolved() const;

  /// "file:line" of `key` (or of this map).
  std::string where(std::string_view key = {}) const;
  /// "file:line" of item `index` of the list under `key`.
  std::string where(std::string_view key, std::size_t index) const;
  /// The file of the layer `key` is read from (of the top layer if absent):
  /// what a relative path under `key` is relative to.
  const std::string& fileOf(std::string_view key) const;
  const std::string& path() const;  ///< Dotted key path of this map ("" at top).

  struct Impl;  ///< Private (config_reader.cpp).

 private:
  explicit ConfigMap(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

}  // namespace skillseq
