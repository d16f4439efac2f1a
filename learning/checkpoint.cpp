#include "learning/checkpoint.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "world/error.h"

namespace skillseq::learning {

std::string CheckpointWriter::hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

void CheckpointWriter::u64(std::string_view name, std::uint64_t v) { out_ << name << ' ' << v << '\n'; }
void CheckpointWriter::i64(std::string_view name, std::int64_t v) { out_ << name << ' ' << v << '\n'; }
void CheckpointWriter::f64(std::string_view name, double v) { out_ << name << ' ' << hex(v) << '\n'; }
void CheckpointWriter::token(std::string_view name, std::string_view v) {
  SKILLSEQ_DEMAND(!v.empty() && v.find_first_of(" \t\n") == std::string_view::npos);
  out_ << name << ' ' << v << '\n';
}
void CheckpointWriter::vec(std::string_view name, const Eigen::VectorXd& v) {
  out_ << name << ' ' << v.size();
  for (Eigen::Index i = 0; i < v.size(); ++i) out_ << ' ' << hex(v[i]);
  out_ << '\n';
}
void CheckpointWriter::vec(std::string_view name, const std::vector<double>& v) {
  out_ << name << ' ' << v.size();
  for (double x : v) out_ << ' ' << hex(x);
  out_ << '\n';
}
std::ostream& CheckpointWriter::line(std::string_view name) { return out_ << name; }

void CheckpointReader::fail(const std::string& what) const {
  throw Error("checkpoint " + origin_ + " line " + std::to_string(line_no_) + ": " + what);
}

std::vector<std::string> CheckpointReader::line(std::string_view name) {
  std::string text;
  if (!std::getline(in_, text)) {
    ++line_no_;
    fail("unexpected end of file (expected '" + std::string(name) + "')");
  }
  ++line_no_;
  std::istringstream fields(text);
  std::string key;
  fields >> key;
  if (key != name) fail("expected '" + std::string(name) + "', got '" + key + "'");
  std::vector<std::string> out;
  for (std::string f; fields >> f;) out.push_back(f);
  return out;
}

double CheckpointReader::parseDouble(const std::string& text, const CheckpointReader* where) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    if (where) where->fail("bad number '" + text + "'");
    throw Error("bad number '" + text + "'");
  }
  return v;
}

std::uint64_t CheckpointReader::parseU64(const std::string& text) const {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0') fail("bad integer '" + text + "'");
  return v;
}

std::uint64_t CheckpointReader::u64(std::string_view name) {
  const auto f = line(name);
  if (f.size() != 1) fail("expected one value for '" + std::string(name) + "'");
  return parseU64(f[0]);
}

std::int64_t CheckpointReader::i64(std::string_view name) {
  const auto f = line(name);
  if (f.size() != 1) fail("expected one value for '" + std::string(name) + "'");
  char* end = nullptr;
  const long long v = std::strtoll(f[0].c_str(), &end, 10);
  if (*end != '\0') fail("bad integer '" + f[0] + "'");
  return v;
}

double CheckpointReader::f64(std::string_view name) {
  const auto f = line(name);
  if (f.size() != 1) fail("expected one value for '" + std::string(name) + "'");
  return parseDouble(f[0], this);
}

std::string CheckpointReader::token(std::string_view name) {
  const auto f = line(name);
  if (f.size() != 1) fail("expected one value for '" + std::string(name) + "'");
  return f[0];
}

std::vector<double> CheckpointReader::stdVec(std::string_view name) {
  const auto f = line(name);
  if (f.empty()) fail("expected a length for '" + std::string(name) + "'");
  const std::uint64_t n = parseU64(f[0]);
  if (f.size() != n + 1) fail("expected " + std::to_string(n) + " values for '" + std::string(name) + "'");
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 1; i < f.size(); ++i) out.push_back(parseDouble(f[i], this));
  return out;
}

Eigen::VectorXd CheckpointReader::vec(std::string_view name) {
  const std::vector<double> v = stdVec(name);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace skillseq::learning
