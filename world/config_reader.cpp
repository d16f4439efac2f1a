#include "world/config_reader.h"

#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "world/error.h"

namespace skillseq {

struct ConfigMap::Impl {
  struct Layer {
    YAML::Node node;  // a mapping
    std::string file;
    bool positions{true};  // false: overrides, whose parsed values carry no file line
  };
  std::vector<Layer> layers;  // bottom to top; never empty
  std::string path;  // dotted
  std::set<std::string> used;
  std::vector<std::shared_ptr<Impl>> children;
  // Shared by a file's map and all its sections: (dotted key, value) per read.
  std::shared_ptr<std::vector<std::pair<std::string, std::string>>> log =
      std::make_shared<std::vector<std::pair<std::string, std::string>>>();

  // The topmost layer holding `key`, or null.
  const Layer* layerOf(std::string_view key) const {
    for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
      const YAML::Node& n = it->node;
      if (n[std::string(key)]) return &*it;
    }
    return nullptr;
  }
  YAML::Node value(std::string_view key) const {
    const Layer* l = layerOf(key);
    return l ? YAML::Node(l->node[std::string(key)]) : YAML::Node();
  }
  const Layer& top() const { return layers.back(); }
};

namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// Where in a layer: its file and line, or only its origin for overrides (each
// value was parsed on its own, so its line and column would always be 1:1).
std::string location(const ConfigMap::Impl::Layer& layer, const YAML::Mark& mark) {
  return layer.positions ? location(layer.file, mark) : layer.file;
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
std::string text(const std::vector<std::string>& v) {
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
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(location(origin, e.mark) + ": malformed YAML: " + e.msg);
  }
  rejectDuplicateKeys(node, origin);
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) throw ConfigError(origin + ": expected a mapping at the top level");
  impl->layers.push_back({node, origin});
  return ConfigMap(impl);
}

ConfigMap ConfigMap::fromOverrides(const std::vector<std::pair<std::string, std::string>>& overrides,
                                   const std::string& origin) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, value_text] : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      throw ConfigError(origin + " '" + key + "': bad value '" + value_text + "': " + e.msg);
    }
    std::vector<std::string> parts;
    std::string part;
    for (char c : key + '.') {
      if (c != '.') {
        part += c;
        continue;
      }
      if (part.empty()) throw ConfigError(origin + " '" + key + "': expected a dotted key such as planner.planner");
      parts.push_back(part);
      part.clear();
    }
    // Node::reset rebinds; `node = node[k]` would assign through the reference.
    YAML::Node node;
    node.reset(root);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = node[parts[i]];
      if (child.IsDefined() && !child.IsNull() && !child.IsMap())
        throw ConfigError(origin + " '" + key + "': '" + parts[i] + "' holds a value, not a section of keys");
      if (!child.IsDefined() || child.IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[i]]);
    }
    node[parts.back()] = value;
  }
  auto impl = std::make_shared<Impl>();
  impl->layers.push_back({root, origin, false});
  return ConfigMap(impl);
}

ConfigMap ConfigMap::fromNode(const YAML::Node& mapping, const std::string& file) {
  if (!mapping.IsMap()) throw ConfigError(location(file, mapping.Mark()) + ": expected a mapping of keys");
  rejectDuplicateKeys(mapping, file);
  auto impl = std::make_shared<Impl>();
  impl->layers.push_back({mapping, file});
  return ConfigMap(impl);
}

ConfigMap ConfigMap::layered(const ConfigMap& base, const ConfigMap& top) {
  auto impl = std::make_shared<Impl>();
  impl->layers = base.impl_->layers;
  impl->layers.insert(impl->layers.end(), top.impl_->layers.begin(), top.impl_->layers.end());
  return ConfigMap(impl);
}

bool ConfigMap::has(std::string_view key) const { return impl_->layerOf(key) != nullptr; }

std::vector<std::string> ConfigMap::keys() const {
  std::set<std::string> out;
  for (const Impl::Layer& l : impl_->layers)
    for (const auto& item : l.node) out.insert(item.first.as<std::string>());
  return {out.begin(), out.end()};
}

std::string ConfigMap::where(std::string_view key) const {
  if (!key.empty())
    if (const Impl::Layer* l = impl_->layerOf(key)) return location(*l, l->node[std::string(key)].Mark());
  return location(impl_->top(), impl_->top().node.Mark());
}

std::string ConfigMap::where(std::string_view key, std::size_t index) const {
  const YAML::Node list = impl_->value(key);
  if (list.IsSequence() && index < list.size()) return location(*impl_->layerOf(key), list[index].Mark());
  return where(key);
}

const std::string& ConfigMap::fileOf(std::string_view key) const {
  const Impl::Layer* l = impl_->layerOf(key);
  return l ? l->file : impl_->top().file;
}

const std::string& ConfigMap::path() const { return impl_->path; }

void ConfigMap::fail(std::string_view key, const std::string& message) const {
  throw ConfigError(where(key) + ": " + dotted(impl_->path, key) + ": " + message);
}

namespace {

// The mappings under `key`, layer by layer up to the topmost layer that holds
// the key (sections merge: the topmost's mapping stands over the ones below).
std::vector<ConfigMap::Impl::Layer> subLayers(const ConfigMap& map, const ConfigMap::Impl& impl, std::string_view key) {
  const ConfigMap::Impl::Layer* top = impl.layerOf(key);
  if (top && !top->node[std::string(key)].IsMap()) map.fail(key, "expected a mapping of keys");
  std::vector<ConfigMap::Impl::Layer> out;
  for (const ConfigMap::Impl::Layer& l : impl.layers) {
    const YAML::Node& n = l.node;
    const YAML::Node child = n[std::string(key)];
    if (child && child.IsMap()) out.push_back({child, l.file, l.positions});
    if (&l == top) break;
  }
  if (out.empty()) out.push_back({YAML::Node(YAML::NodeType::Map), impl.top().file});
  return out;
}

}  // namespace

ConfigMap ConfigMap::section(std::string_view key) {
  auto impl = std::make_shared<Impl>();
  impl->path = dotted(impl_->path, key);
  impl->log = impl_->log;
  impl_->used.insert(std::string(key));
  impl->layers = subLayers(*this, *impl_, key);
  impl_->children.push_back(impl);
  return ConfigMap(impl);
}

ConfigMap ConfigMap::detach(std::string_view key) {
  impl_->used.insert(std::string(key));
  auto impl = std::make_shared<Impl>();
  impl->path = dotted(impl_->path, key);
  impl->layers = subLayers(*this, *impl_, key);
  return ConfigMap(impl);
}

std::vector<ConfigMap> ConfigMap::list(std::string_view key) {
  impl_->used.insert(std::string(key));
  std::vector<ConfigMap> out;
  const Impl::Layer* l = impl_->layerOf(key);
  if (!l) return out;
  const YAML::Node node = l->node[std::string(key)];
  if (!node.IsSequence()) fail(key, "expected a list of mappings");
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsMap()) throw ConfigError(location(*l, node[i].Mark()) + ": " + dotted(impl_->path, key) +
                                            "[" + std::to_string(i) + "]: expected a mapping of keys");
    auto impl = std::make_shared<Impl>();
    impl->path = dotted(impl_->path, key) + "[" + std::to_string(i) + "]";
    impl->log = impl_->log;
    impl->layers.push_back({node[i], l->file, l->positions});
    impl_->children.push_back(impl);
    out.push_back(ConfigMap(impl));
  }
  return out;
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
  value = scalarAs<double>(*this, impl_->value(key), key, "a number");
  // No key means anything by .nan or .inf; they would pass unchecked into the physics or the learner.
  if (!std::isfinite(value)) fail(key, "expected a finite number (got '" + impl_->value(key).Scalar() + "')");
}

void ConfigMap::read(std::string_view key, int& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<int>(*this, impl_->value(key), key, "an integer");
}

void ConfigMap::read(std::string_view key, std::uint64_t& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  const YAML::Node node = impl_->value(key);
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '-')
    fail(key, "expected a non-negative integer (got '" + node.Scalar() + "')");
  value = scalarAs<std::uint64_t>(*this, node, key, "a non-negative integer");
}

void ConfigMap::read(std::string_view key, bool& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<bool>(*this, impl_->value(key), key, "true or false");
}

void ConfigMap::read(std::string_view key, std::string& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  value = scalarAs<std::string>(*this, impl_->value(key), key, "a string");
}

void ConfigMap::read(std::string_view key, std::vector<double>& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  const YAML::Node node = impl_->value(key);
  if (!node.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : node) {
    out.push_back(scalarAs<double>(*this, item, key, "a list of numbers"));
    if (!std::isfinite(out.back())) fail(key, "expected a list of finite numbers (got '" + item.Scalar() + "')");
  }
  value = std::move(out);
}

void ConfigMap::read(std::string_view key, std::vector<std::string>& value) {
  impl_->used.insert(std::string(key));
  Logged logged{*impl_->log, impl_->path, key, value};
  if (!has(key)) return;
  const YAML::Node node = impl_->value(key);
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(node.Scalar());
  } else {
    if (!node.IsSequence()) fail(key, "expected a list of strings");
    for (const auto& item : node) out.push_back(scalarAs<std::string>(*this, item, key, "a list of strings"));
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
  for (const Impl::Layer& l : impl_->layers)
    for (const auto& item : l.node) {
      const std::string key = item.first.as<std::string>();
      if (!impl_->used.count(key)) {
        std::string known;
        for (const auto& k : impl_->used) known += (known.empty() ? "" : ", ") + k;
        throw ConfigError(location(l, item.first.Mark()) + ": unknown key '" + dotted(impl_->path, key) + "'" +
                          (known.empty() ? "" : " (known here: " + known + ")"));
      }
    }
  for (const auto& child : impl_->children) ConfigMap(child).finish();
}

}  // namespace skillseq
