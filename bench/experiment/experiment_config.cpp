// Loading and checking experiment configs (methods, variants, seeds, figures).
#include "bench/experiment/experiment_config.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "learning/learner_config.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"
#include "bench/report/yaml_checks.h"
#include "world/config_reader.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {
namespace {

template <typename T>
T scalar(const std::string& file, const YAML::Node& n, const std::string& key) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    failAt(file, n, key + ": bad value '" + (n.IsScalar() ? n.Scalar() : std::string("(not a scalar)")) + "'");
  }
}

void rejectDuplicateKeys(const std::string& file, const YAML::Node& node) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(non-scalar key)");
      if (!seen.insert(key).second) failAt(file, kv.first, "duplicate key '" + key + "'");
      rejectDuplicateKeys(file, kv.second);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(file, item);
  }
}

bool validName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

std::vector<std::uint64_t> seedList(const std::string& file, const YAML::Node& list, const std::string& key) {
  if (!list.IsSequence() || list.size() == 0) failAt(file, list, key + ": expected a non-empty list");
  std::vector<std::uint64_t> seeds;
  for (const auto& s : list) {
    const auto v = scalar<long long>(file, s, key);
    if (v < 0) failAt(file, s, key + ": must be >= 0");
    if (std::find(seeds.begin(), seeds.end(), static_cast<std::uint64_t>(v)) != seeds.end())
      failAt(file, s, key + ": duplicate " + std::to_string(v));
    seeds.push_back(static_cast<std::uint64_t>(v));
  }
  return seeds;
}

// A variant's own environment.task: relative to the experiment file (as
// compare writes it) or a shipped task's name; "" if it names none.
std::string variantTask(const Experiment& x, const Variant& v) {
  const YAML::Node& l = v.learner;
  if (!(l.IsMap() && l["environment"] && l["environment"].IsMap() && l["environment"]["task"])) return {};
  const YAML::Node& at = l["environment"]["task"];
  const std::string text = at.IsScalar() ? at.Scalar() : std::string();
  const std::string path = skills::taskPathFrom(fs::path(x.path).parent_path().string(), text);
  if (!at.IsScalar() || !fs::is_regular_file(path))
    failAt(x.path, at, "environment.task: no such task file or shipped task '" + text + "'");
  return path;
}

// The learner config a variant runs with, as layers: the base file, the
// experiment's eval:, the variant's learner: (errors name their lines in the
// experiment file), its method and task.
ConfigMap variantLearnerMap(const Experiment& x, const Variant* v) {
  ConfigMap map = ConfigMap::loadFile(x.learner);
  if (x.eval.IsMap()) {
    YAML::Node eval(YAML::NodeType::Map);
    eval["eval"] = x.eval;  // the values keep their lines in the experiment file
    map = ConfigMap::layered(map, ConfigMap::fromNode(eval, x.path));
  }
  if (!v) return map;
  if (v->learner.IsMap()) map = ConfigMap::layered(map, ConfigMap::fromNode(v->learner, x.path));
  std::vector<std::pair<std::string, std::string>> own = {{"method", v->method}};
  const std::string task = variantTask(x, *v);
  if (!task.empty()) own.emplace_back("environment.task", task);
  return ConfigMap::layered(map, ConfigMap::fromOverrides(own, x.path + " methods[] '" + v->name + "'"));
}

bool hasVariant(const Experiment& x, const std::string& name) {
  return std::any_of(x.variants.begin(), x.variants.end(), [&](const Variant& v) { return v.name == name; });
}

// tasks:, budget: and claims: of a family experiment.
void readFamily(const std::string& path, const YAML::Node& root, Experiment& x) {
  if (!root["tasks"]) {
    for (const char* k : {"budget", "claims"})
      if (root[k]) failAt(path, root[k], std::string(k) + ": only with tasks: (a family experiment)");
    return;
  }
  const YAML::Node t = root["tasks"];
  if (t.IsScalar() && t.Scalar() == "all") {
    x.tasks = skills::shippedTaskNames();
  } else {
    if (!t.IsSequence() || t.size() == 0) failAt(path, t, "tasks: expected 'all' or a non-empty list of task names");
    const std::vector<std::string> shipped = skills::shippedTaskNames();
    for (const auto& n : t) {
      const std::string name = scalar<std::string>(path, n, "tasks");
      if (std::find(shipped.begin(), shipped.end(), name) == shipped.end()) {
        std::string list;
        for (const auto& s : shipped) list += (list.empty() ? "" : ", ") + s;
        failAt(path, n, "tasks: unknown task '" + name + "'; shipped: " + list);
      }
      if (std::find(x.tasks.begin(), x.tasks.end(), name) != x.tasks.end()) failAt(path, n, "tasks: duplicate '" + name + "'");
      x.tasks.push_back(name);
    }
  }
  for (std::size_t i = 0; i < x.variants.size(); ++i)
    if (!variantTask(x, x.variants[i]).empty())
      failAt(path, root["methods"][i]["learner"]["environment"]["task"],
             "methods[] '" + x.variants[i].name + "': environment.task: a family experiment sets every variant's task");
  if (root["budget"]) {
    const YAML::Node b = root["budget"];
    checkKeys(path, b, "budget", {"steps_per_plan_skill", "evaluations"});
    if (root["steps"]) failAt(path, root["steps"], "steps: a family experiment with budget: sizes each task's runs");
    if (!b["steps_per_plan_skill"]) failAt(path, b, "budget.steps_per_plan_skill: missing (env steps per skill of the expert's sequence)");
    const auto per = scalar<long long>(path, b["steps_per_plan_skill"], "budget.steps_per_plan_skill");
    if (per <= 0) failAt(path, b["steps_per_plan_skill"], "budget.steps_per_plan_skill: must be > 0");
    const int evals = b["evaluations"] ? scalar<int>(path, b["evaluations"], "budget.evaluations") : 5;
    if (evals < 1 || evals > 100) failAt(path, b["evaluations"], "budget.evaluations: expected an integer in [1, 100]");
    if (x.eval.IsMap() && x.eval["every"]) failAt(path, x.eval["every"], "eval.every: budget.evaluations spaces them");
    x.budget = {static_cast<std::uint64_t>(per), evals};
  }
  if (root["claims"]) {
    const YAML::Node c = root["claims"];
    checkKeys(path, c, "claims", {"method", "traditional", "baselines"});
    const auto variant = [&](const YAML::Node& n, const std::string& key) {
      const std::string name = scalar<std::string>(path, n, "claims." + key);
      if (!hasVariant(x, name)) failAt(path, n, "claims." + key + ": unknown variant '" + name + "'");
      return name;
    };
    if (!c["method"]) failAt(path, c, "claims.method: missing (the variant whose claims are measured)");
    x.roles.method = variant(c["method"], "method");
    if (c["traditional"]) x.roles.traditional = variant(c["traditional"], "traditional");
    if (c["baselines"]) {
      if (!c["baselines"].IsSequence()) failAt(path, c["baselines"], "claims.baselines: expected a list of variant names");
      for (const auto& n : c["baselines"]) x.roles.baselines.push_back(variant(n, "baselines"));
    }
  }
}

}  // namespace

std::vector<std::uint64_t> Experiment::allSeeds() const {
  std::vector<std::uint64_t> all = seeds;
  for (const Variant& v : variants)
    for (std::uint64_t s : v.seeds)
      if (std::find(all.begin(), all.end(), s) == all.end()) all.push_back(s);
  return all;
}

Experiment loadExperiment(const std::string& path, const learning::AgentRegistry& agents) {
  Experiment x;
  x.path = fs::absolute(path).lexically_normal().string();
  const YAML::Node root = loadYamlFile(path, "cannot open");
  rejectDuplicateKeys(path, root);
  checkKeys(path, root, "", {"learner", "steps", "seeds", "eval", "methods", "figures", "jobs", "tasks", "budget", "claims"});
  const fs::path dir = fs::path(x.path).parent_path();
  x.learner = root["learner"] ? (dir / scalar<std::string>(path, root["learner"], "learner")).lexically_normal().string()
                              : learning::defaultLearnerConfigPath();
  if (root["learner"] && !fs::is_regular_file(x.learner))
    failAt(path, root["learner"], "learner: no such file '" + x.learner + "'");
  if (root["steps"]) {
    const auto s = scalar<long long>(path, root["steps"], "steps");
    if (s <= 0) failAt(path, root["steps"], "steps: must be > 0 (got " + std::to_string(s) + ")");
    x.steps = static_cast<std::uint64_t>(s);
  }
  if (!root["seeds"]) failAt(path, root, "seeds: missing (a list of run seeds)");
  x.seeds = seedList(path, root["seeds"], "seeds");
  if (root["eval"]) {
    checkKeys(path, root["eval"], "eval", {"every", "episodes", "seed_base"});
    x.eval = root["eval"];
  }
  if (root["jobs"]) {
    x.jobs = scalar<int>(path, root["jobs"], "jobs");
    if (x.jobs < 1) failAt(path, root["jobs"], "jobs: must be >= 1");
  }
  if (!root["methods"] || !root["methods"].IsSequence() || root["methods"].size() == 0)
    failAt(path, root["methods"] ? root["methods"] : root, "methods: expected a non-empty list");
  planning::PlannerRegistry planners;
  planning::addDefaultPlanners(planners);
  for (const auto& m : root["methods"]) {
    Variant v;
    if (m.IsScalar()) {
      v.name = v.method = m.as<std::string>();
    } else {
      checkKeys(path, m, "methods[]", {"name", "method", "learner", "planner", "seeds"});
      if (!m["name"] && !m["method"]) failAt(path, m, "methods[]: needs name or method");
      v.method = scalar<std::string>(path, m["method"] ? m["method"] : m["name"], "method");
      v.name = m["name"] ? scalar<std::string>(path, m["name"], "name") : v.method;
      if (m["learner"]) {
        if (!m["learner"].IsMap()) failAt(path, m["learner"], "learner: expected a mapping of learner-config overrides");
        if (m["learner"]["method"]) failAt(path, m["learner"]["method"], "learner.method: use the variant's method: key");
        v.learner = m["learner"];
      }
      if (m["seeds"]) v.seeds = seedList(path, m["seeds"], "methods[].seeds");
      if (m["planner"]) {
        v.planner = scalar<std::string>(path, m["planner"], "planner");
        if (!planners.contains(v.planner)) {
          std::string list;
          for (const auto& n : planners.names()) list += (list.empty() ? "" : ", ") + n;
          failAt(path, m["planner"], "unknown planner '" + v.planner + "'; known: " + list);
        }
      }
    }
    const YAML::Node at = m.IsMap() && m["method"] ? m["method"] : (m.IsMap() && m["name"] ? m["name"] : m);
    if (!agents.has(v.method)) {
      std::string list;
      for (const auto& n : agents.names()) list += (list.empty() ? "" : ", ") + n;
      failAt(path, at, "unknown method '" + v.method + "'; known: " + list);
    }
    if (!validName(v.name)) failAt(path, at, "name '" + v.name + "': use letters, digits, '-', '_', '.'");
    for (const auto& o : x.variants)
      if (o.name == v.name) failAt(path, at, "duplicate variant name '" + v.name + "'");
    x.variants.push_back(v);
    x.index.variants.emplace_back(v.name, v.method);
  }
  readFamily(path, root, x);
  if (root["figures"]) {
    checkKeys(path, root["figures"], "figures", {"samples", "undersampling", "planner"});
    for (const auto& kv : root["figures"]) {
      std::vector<std::string> names;
      if (!kv.second.IsSequence()) failAt(path, kv.second, "figures." + kv.first.as<std::string>() + ": expected a list of variant names");
      for (const auto& n : kv.second) {
        const std::string s = scalar<std::string>(path, n, "figures");
        if (std::none_of(x.variants.begin(), x.variants.end(), [&](const Variant& v) { return v.name == s; }))
          failAt(path, n, "figures: unknown variant '" + s + "'");
        names.push_back(s);
      }
      x.index.figures.emplace_back(kv.first.as<std::string>(), names);
    }
  }
  x.index.steps = x.steps;
  // The base learner config must load on its own, and with the eval: and each
  // method's learner: overrides merged in (what compare will write and run);
  // an error in an override is reported at the override in this file.
  learning::LearnerConfig::load(x.learner, agents.names());
  const auto check_merged = [&](const Variant* v) {
    const std::string context = v ? "methods[] '" + v->name + "': learner overrides" : std::string("eval overrides");
    try {
      ConfigMap map = variantLearnerMap(x, v);
      learning::LearnerConfig::read(map, fs::path(x.learner).parent_path().string(), agents.names());
      map.finish();
    } catch (const ConfigError& err) {
      // An error at an override names its line here; put the context after it.
      const std::string what = err.what();
      const std::size_t colon = what.rfind(x.path + ":", 0) == 0 ? what.find(": ", x.path.size()) : std::string::npos;
      if (colon == std::string::npos) throw ConfigError(what + " (" + context + " of " + x.path + ")");
      throw ConfigError(what.substr(0, colon) + ": " + context + ": " + what.substr(colon + 2));
    }
  };
  if (x.eval.IsMap()) check_merged(nullptr);
  for (const Variant& v : x.variants)
    if (v.learner.IsMap()) check_merged(&v);
  // One results directory aggregates one task's stages: variants on tasks with
  // different stage counts belong in experiments of their own (refused here,
  // before any run, rather than by aggregate after them).
  const learning::LearnerConfig base = learning::LearnerConfig::load(x.learner, agents.names());
  int stages = -1;
  std::string first;
  for (std::size_t i = 0; i < x.variants.size(); ++i) {
    std::string task = variantTask(x, x.variants[i]);
    if (task.empty()) task = base.taskPath();
    if (task.empty() || base.environment.kind != "task") continue;
    const int n = skills::TaskConfig::load(task).task.numStages();
    if (stages < 0) {
      stages = n;
      first = x.variants[i].name;
    } else if (n != stages) {
      failAt(path, root["methods"][i], "methods[] '" + x.variants[i].name + "': its task has " + std::to_string(n) +
                                           " stages, variant '" + first + "''s " + std::to_string(stages) +
                                           "; one experiment holds the variants of one task's stage count");
    }
  }
  return x;
}

YAML::Node mergedVariantLearner(const Experiment& x, const Variant* v, std::string* task) {
  YAML::Node y = YAML::LoadFile(x.learner);
  if (!y || y.IsNull()) y = YAML::Node(YAML::NodeType::Map);
  if (x.eval) {
    if (!y["eval"]) y["eval"] = YAML::Node(YAML::NodeType::Map);
    mergeYaml(y["eval"], x.eval);
  }
  if (v && v->learner.IsMap()) mergeYaml(y, v->learner);
  if (v) y["method"] = v->method;
  if (task) task->clear();
  // A method's environment.task is relative to this file (as compare writes
  // it), or a shipped task's name.
  const std::string resolved = v ? variantTask(x, *v) : std::string();
  if (!resolved.empty()) {
    y["environment"]["task"] = resolved;
    if (task) *task = resolved;
  }
  return y;
}

void mergeYaml(YAML::Node dst, const YAML::Node& src) {
  for (const auto& kv : src) {
    const std::string k = kv.first.as<std::string>();
    if (kv.second.IsMap() && dst[k] && dst[k].IsMap()) mergeYaml(dst[k], kv.second);
    else dst[k] = YAML::Clone(kv.second);
  }
}

bool isExperimentConfig(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && (root["methods"] || root["seeds"]);
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace skillseq::bench
