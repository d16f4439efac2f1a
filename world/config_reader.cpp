#include "world/config_reader.h"

#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "world/error.h"

namespace skillseq {

struct ConfigMap::Impl {
  YAML::Node node;
  std::string file;
  std::string path;  // dotted
  std::set<std::string> used;
  std::vector<std::shared_ptr<Impl>> children;
  // Shared by a file's map and all its sections: (dotted key, value) per read.
  std::shared_ptr<std::vector<std::pair<std::string, std::string>>> log =
      std::make_shared<std::vector<std::pair<std::string, std::string>>>();
};

namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string dotted(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
std::string text(int v) { return std::to_string(v); }
std::string text(std::uint64_t v) { return std::to_string(v); }
std::string text(bool v) { return v ? "true" : "false"; }
std::string text(const std::string& v) { return "\"" + v + "\""; }
std::string text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
  return s + "]";
}

// yaml-cpp keeps both entries of a repeated key and node[key] finds the first;
// the file then says two things and one is silently dropped.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& file) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(non-scalar key)");
      if (!seen.insert(key).second) throw ConfigError(location(file, kv.first.Mark()) + ": duplicate key '" + key + "'");
      rejectDuplicateKeys(kv.second, file);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(item, file);
  }
}

}  // namespace

ConfigMap::ConfigMap(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

ConfigMap ConfigMap::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return fromString(buffer.str(), path);
}

ConfigMap ConfigMap::fromString(const std::string& text, const std::string& origin) {
  auto impl = std::make_shared<Impl>();
  impl->file = origin;
  try {
    impl->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(location(origin, e.mark) + ": malformed YAML: " + e.msg);
  }
  rejectDuplicateKeys(impl->node, origin);
  if (impl->node.IsNull()) impl->node = YAML::Node(YAML::NodeType::Map);
  if (!impl->node.IsMap()) throw ConfigError(origin + ": expected a mapping at the top level");
  return ConfigMap(impl);
}

bool ConfigMap::has(std::string_view key) const {
  return static_cast<bool>(impl_->node[std::string(key)]);
}

std::string ConfigMap::where(std::string_view key) const {
  if (!key.empty() && has(key)) return location(impl_->file, impl_->node[std::string(key)].Mark());
  return location(impl_->file, impl_->node.Mark());
}

const std::string& ConfigMap::path() const { return impl_->path; }

void ConfigMap::fail(std::string_view key, const std::string& message) const {
  throw ConfigError(where(key) + ": " + dotted(impl_->path, key) + ": " + message);
}

ConfigMap ConfigMap::section(std::string_view key) {
  auto impl = std::make_shared<Impl>();
  impl->file = impl_->file;
  impl->path = dotted(impl_->path, key);
  impl->log = impl_->log;
  impl_->used.insert(std::string(key));
  if (has(key)) {
    impl->node = impl_->node[std::string(key)];
    if (!impl->node.IsMap()) fail(key, "expected a mapping of keys");
  } else {
    impl->node = YAML::Node(YAML::NodeType::Map);
  }
  impl_->children.push_back(impl);
  return ConfigMap(impl);
}

namespace {

template <typename T>
T scalarAs(const ConfigMap& map, const YAML::Node& node, std::string_view key, const char* what) {
  if (!node.IsScalar()) map.fail(key, std::string("expected ") + what);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    map.fail(key, std::string("expected ") + what + " (got '" + node.Scalar() + "')");
  }
}

// Appends (key, value) to the file's log when the read ends, whether the key
// was present or not; a read that throws logs nothing.
template <typename T>
struct Logged {
  std::vector<std::pair<std::string, std::string>>& log;
  const std::string& path;
  std::string_view key;
  const T& value;
  ~Logged() {
    if (std::uncaught_exceptions() == 0) log.emplace_back(dotted(path, key), text(value));
  }
};
template <typename T>
Logged(std::vector<std::pair<std::string, std::string>>&, const std::string&, std::string_view, const T&) -> Logged<T>;

}  // namespace

std::vector<std::pair<std::string, std::string>> ConfigMap::resolved() const { return *impl_->log; }

void ConfigMap::read(std::string_view key, double& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<double>(*this, impl_->node[std::string(key)], key, "a number");
  // No key means anything by .nan or .inf; they would pass unchecked into the physics or the learner.
  if (!std::isfinite(value)) fail(key, "expected a finite number (got '" + impl_->node[std::string(key)].Scalar() + "')");
}

void ConfigMap::read(std::string_view key, int& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<int>(*this, impl_->node[std::string(key)], key, "an integer");
}

void ConfigMap::read(std::string_view key, std::uint64_t& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  const YAML::Node node = impl_->node[std::string(key)];
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '-')
    fail(key, "expected a non-negative integer (got '" + node.Scalar() + "')");
  value = scalarAs<std::uint64_t>(*this, node, key, "a non-negative integer");
}

void ConfigMap::read(std::string_view key, bool& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<bool>(*this, impl_->node[std::string(key)], key, "true or false");
}

void ConfigMap::read(std::string_view key, std::string& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<std::string>(*this, impl_->node[std::string(key)], key, "a string");
}

void ConfigMap::read(std::string_view key, std::vector<double>& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  const YAML::Node node = impl_->node[std::string(key)];
  if (!node.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : node) {
    out.push_back(scalarAs<double>(*this, item, key, "a list of numbers"));
    if (!std::isfinite(out.back())) fail(key, "expected a list of finite numbers (got '" + item.Scalar() + "')");
  }
  value = std::move(out);
}

void ConfigMap::read(std::string_view key, double& value, double lo, double hi) {
  read(key, value);
  if (!(value >= lo && value <= hi)) {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "] (got " << value << ")";
    fail(key, msg.str());
  }
}

void ConfigMap::read(std::string_view key, int& value, int lo, int hi) {
  read(key, value);
  if (value < lo || value > hi)
    fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "] (got " + std::to_string(value) + ")");
}

void ConfigMap::readChoice(std::string_view key, std::string& value,
                           const std::vector<std::string>& choices) {
  read(key, value);
  for (const auto& c : choices)
    if (c == value) return;
  std::string known;
  for (const auto& c : choices) known += (known.empty() ? "" : ", ") + c;
  fail(key, "expected one of " + known + " (got '" + value + "')");
}

void ConfigMap::finish() const {
  for (const auto& item : impl_->node) {
    const std::string key = item.first.as<std::string>();
    if (!impl_->used.count(key)) {
      std::string known;
      for (const auto& k : impl_->used) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(location(impl_->file, item.first.Mark()) + ": unknown key '" +
                        dotted(impl_->path, key) + "'" +
                        (known.empty() ? "" : " (known here: " + known + ")"));
    }
  }
  for (const auto& child : impl_->children) ConfigMap(child).finish();
}

}  // namespace skillseq
