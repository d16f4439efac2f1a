#include "learning/provenance.h"

#include <cstdio>
#include <fstream>
#include <map>

#include "learning/revision.h"
#include "skills/task_config.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/fnv_hash.h"

namespace skillseq::learning {
namespace {

constexpr const char* kRoles[] = {"learner", "task", "scene", "urdf"};

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::uint64_t fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read (to hash it for the run's provenance)");
  FnvHash h;
  char buf[1 << 14];
  while (in) {
    in.read(buf, sizeof buf);
    h.addBytes(buf, static_cast<std::size_t>(in.gcount()));
  }
  return h.value();
}

std::string hashHex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Provenance currentProvenance(const LearnerConfig& config) {
  Provenance p;
  p.git_revision = gitRevision();
  p.git_dirty = gitDirty();
  const auto add = [&](const char* role, const std::string& path) { p.inputs.push_back({role, path, fileHash(path)}); };
  if (!config.source.empty()) add("learner", config.source);
  if (config.environment.kind == "task") {
    const std::string task = config.taskPath();
    const skills::TaskConfig t = skills::TaskConfig::load(task);
    add("task", task);
    add("scene", t.scene.source);
    add("urdf", t.scene.robot);
  }
  return p;
}

std::string provenanceYaml(const Provenance& p) {
  std::string y = "  git_dirty: " + std::string(p.git_dirty ? "true" : "false") + "\n";
  if (p.inputs.empty()) return y;
  y += "  inputs:\n";
  for (const InputFile& f : p.inputs)
    y += "    " + f.role + ": {path: " + quoted(f.path) + ", fnv1a: \"" + hashHex(f.fnv1a) + "\"}\n";
  return y;
}

Provenance readProvenance(ConfigMap& run) {
  Provenance p;
  run.read("git_revision", p.git_revision);
  run.read("git_dirty", p.git_dirty);
  ConfigMap inputs = run.section("inputs");
  for (const char* role : kRoles) {
    if (!inputs.has(role)) continue;
    ConfigMap f = inputs.section(role);
    InputFile in;
    in.role = role;
    std::string hex;
    f.read("path", in.path);
    f.read("fnv1a", hex);
    try {
      std::size_t used = 0;
      in.fnv1a = std::stoull(hex, &used, 16);
      if (used != hex.size() || hex.size() != 16) throw std::invalid_argument(hex);
    } catch (const std::exception&) {
      f.fail("fnv1a", "expected 16 hex digits (got '" + hex + "')");
    }
    p.inputs.push_back(in);
  }
  return p;
}

std::string provenanceDifference(const Provenance& recorded, const Provenance& now) {
  const auto rev = [](const Provenance& p) {
    if (p.git_revision.empty()) return std::string("(not recorded)");
    return p.git_revision + (p.git_dirty ? " (dirty tree)" : "");
  };
  if (recorded.git_revision != now.git_revision || recorded.git_dirty != now.git_dirty)
    return "git revision: " + rev(recorded) + " recorded, " + rev(now) + " now";
  std::map<std::string, const InputFile*> a, b;
  for (const InputFile& f : recorded.inputs) a[f.role] = &f;
  for (const InputFile& f : now.inputs) b[f.role] = &f;
  for (const char* role : kRoles) {
    const InputFile* x = a.count(role) ? a[role] : nullptr;
    const InputFile* y = b.count(role) ? b[role] : nullptr;
    if (!x && !y) continue;
    if (!x) return std::string(role) + " input " + y->path + ": not recorded (hash " + hashHex(y->fnv1a) + " now)";
    if (!y) return std::string(role) + " input " + x->path + ": recorded (hash " + hashHex(x->fnv1a) + ") but not read now";
    if (x->fnv1a != y->fnv1a)
      return std::string(role) + " input " + y->path + ": hash " + hashHex(x->fnv1a) + " recorded" +
             (x->path != y->path ? " (from " + x->path + ")" : "") + ", " + hashHex(y->fnv1a) + " now";
  }
  return "";
}

}  // namespace skillseq::learning
