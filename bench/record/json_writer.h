// A small ordered JSON writer for the CLI's --json outputs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace skillseq::bench {

/// Builds one JSON value; keys keep insertion order. Numbers print with
/// round-trip precision; non-finite numbers become null.
class Json {
 public:
  static Json object();
  static Json array();
  Json(double v);
  Json(int v);
  Json(std::int64_t v);
  Json(std::uint64_t v);
  Json(bool v);
  Json(const char* v);
  Json(std::string v);
  Json(const std::vector<double>& v);

  /// Adds a key to an object (or an element to an array with key empty).
  Json& set(std::string_view key, Json value);
  Json& push(Json value);
  std::string dump() const;

 private:
  Json() = default;
  enum class Kind { kNull, kNumber, kInteger, kUnsigned, kBool, kString, kObject, kArray };
  Kind kind_{Kind::kNull};
  double number_{0};
  std::int64_t integer_{0};
  std::uint64_t unsigned_{0};
  bool bool_{false};
  std::string string_;
  std::vector<std::pair<std::string, Json>> items_;
};

/// Hex string of a 64-bit hash (16 digits).
std::string hex64(std::uint64_t v);

}  // namespace skillseq::bench
