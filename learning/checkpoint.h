// A small line-based text format for checkpoints: "name value..." per line,
// doubles as hexfloat (exact), names checked on reading.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace skillseq::learning {

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::ostream& out) : out_(out) {}
  void u64(std::string_view name, std::uint64_t v);
  void i64(std::string_view name, std::int64_t v);
  void f64(std::string_view name, double v);
  /// A token without whitespace (method names, history tokens).
  void token(std::string_view name, std::string_view v);
  void vec(std::string_view name, const Eigen::VectorXd& v);
  void vec(std::string_view name, const std::vector<double>& v);
  /// Starts a line "name" to which raw fields are appended (tables).
  std::ostream& line(std::string_view name);
  static std::string hex(double v);  ///< "%a" text.

 private:
  std::ostream& out_;
};

/// Reads what CheckpointWriter wrote, in the same order.
/// @throws skillseq::Error "checkpoint FILE line N: expected 'name'..." on mismatch.
class CheckpointReader {
 public:
  CheckpointReader(std::istream& in, std::string origin) : in_(in), origin_(std::move(origin)) {}
  std::uint64_t u64(std::string_view name);
  std::int64_t i64(std::string_view name);
  double f64(std::string_view name);
  std::string token(std::string_view name);
  Eigen::VectorXd vec(std::string_view name);
  std::vector<double> stdVec(std::string_view name);
  /// Reads the line "name ..." and returns its remaining fields.
  std::vector<std::string> line(std::string_view name);
  static double parseDouble(const std::string& text, const CheckpointReader* where = nullptr);
  std::uint64_t parseU64(const std::string& text) const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::istream& in_;
  std::string origin_;
  int line_no_{0};
};

}  // namespace skillseq::learning
