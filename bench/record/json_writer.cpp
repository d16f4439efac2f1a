// The ordered JSON writer: escaping, nesting, number formatting.
#include "bench/record/json_writer.h"

#include <cmath>
#include <cstdio>

namespace skillseq::bench {
namespace {

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace

Json Json::object() { Json j; j.kind_ = Kind::kObject; return j; }
Json Json::array() { Json j; j.kind_ = Kind::kArray; return j; }
Json::Json(double v) : kind_(Kind::kNumber), number_(v) {}
Json::Json(int v) : kind_(Kind::kInteger), integer_(v) {}
Json::Json(std::int64_t v) : kind_(Kind::kInteger), integer_(v) {}
Json::Json(std::uint64_t v) : kind_(Kind::kUnsigned), unsigned_(v) {}
Json::Json(bool v) : kind_(Kind::kBool), bool_(v) {}
Json::Json(const char* v) : kind_(Kind::kString), string_(v) {}
Json::Json(std::string v) : kind_(Kind::kString), string_(std::move(v)) {}
Json::Json(const std::vector<double>& v) : kind_(Kind::kArray) {
  for (double x : v) items_.emplace_back("", Json(x));
}

Json& Json::set(std::string_view key, Json value) {
  items_.emplace_back(std::string(key), std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  items_.emplace_back("", std::move(value));
  return *this;
}

std::string Json::dump() const {
  switch (kind_) {
    case Kind::kNull: return "null";
    case Kind::kNumber: {
      if (!std::isfinite(number_)) return "null";
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", number_);
      return buf;
    }
    case Kind::kInteger: return std::to_string(integer_);
    case Kind::kUnsigned: return std::to_string(unsigned_);
    case Kind::kBool: return bool_ ? "true" : "false";
    case Kind::kString: return quote(string_);
    case Kind::kObject: {
      std::string out = "{";
      for (std::size_t i = 0; i < items_.size(); ++i)
        out += (i ? ", " : "") + quote(items_[i].first) + ": " + items_[i].second.dump();
      return out + "}";
    }
    case Kind::kArray: {
      std::string out = "[";
      for (std::size_t i = 0; i < items_.size(); ++i) out += (i ? ", " : "") + items_[i].second.dump();
      return out + "]";
    }
  }
  return "null";
}

std::string hex64(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace skillseq::bench
