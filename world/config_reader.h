// Validated reading of YAML config files: every error names file:line, the key
// and what was expected; keys nobody reads are reported as unknown.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace skillseq {

/// One mapping in a config file. Reading a key marks it known; `finish()`
/// then rejects every key that was not read. Absent keys keep their default.
class ConfigMap {
 public:
  /// @throws ConfigError "file:line:col: ..." for unreadable or malformed YAML.
  static ConfigMap loadFile(const std::string& path);
  /// `origin` stands for the file name in messages.
  static ConfigMap fromString(const std::string& text, const std::string& origin);

  bool has(std::string_view key) const;
  /// The mapping under `key`; an empty map if absent. @throws if not a mapping.
  ConfigMap section(std::string_view key);

  void read(std::string_view key, double& value);
  void read(std::string_view key, int& value);
  void read(std::string_view key, std::uint64_t& value);
  void read(std::string_view key, bool& value);
  void read(std::string_view key, std::string& value);
  void read(std::string_view key, std::vector<double>& value);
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
  const std::string& path() const;  ///< Dotted key path of this map ("" at top).

 private:
  struct Impl;
  explicit ConfigMap(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

}  // namespace skillseq
