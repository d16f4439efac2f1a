// Config and command-line fuzzing: every shipped YAML file (data/**/*.yaml,
// found at test time) with every key mutated (deleted, wrong type, out of
// range, NaN, inf, huge, empty list, duplicated, an unknown sibling), loaded
// by the loader its kind uses (scene, task, learner, experiment; no training).
// Each case must either load or throw skillseq::Error naming the mutated
// file:line; anything else (another exception type, a message without the
// location, a crash) fails. Then every `skillseq` subcommand with missing,
// malformed and out-of-range arguments: a non-zero exit with a message, never
// a signal. The case counts are printed (BOOST_TEST_MESSAGE and stdout).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#define BOOST_TEST_MODULE config_fuzz_test
#include <boost/test/unit_test.hpp>

#include <yaml-cpp/yaml.h>

#include "bench/experiment/experiment_config.h"
#include "bench/report/claims_confirm.h"
#include "tests/test_support.h"
#include "learning/agent.h"
#include "learning/learner_config.h"
#include "skills/task_config.h"
#include "world/error.h"
#include "world/scene_config.h"

namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(SKILLSEQ_SOURCE_DIR) / "data";

using skillseq::test::slurp;

enum class Kind { kScene, kTask, kLearner, kExperiment, kPrereg };
const char* kindName(Kind k) {
  switch (k) {
    case Kind::kScene: return "scene";
    case Kind::kTask: return "task";
    case Kind::kLearner: return "learner";
    case Kind::kExperiment: return "experiment";
    case Kind::kPrereg: return "pre-registration";
  }
  return "?";
}

// Which loader reads a shipped file (decided from the original, not the mutant).
Kind kindOf(const fs::path& rel, const fs::path& abs) {
  if (rel.parent_path() == "scenes") return Kind::kScene;
  if (rel.parent_path() == "tasks") return Kind::kTask;  // tasks/*.yaml: objects, init, goal, skills
  if (rel.filename().string().rfind("task", 0) == 0) return Kind::kTask;  // task.yaml, claims/task_shifted.yaml
  if (rel.stem().string().size() > 7 && rel.stem().string().substr(rel.stem().string().size() - 7) == "_prereg")
    return Kind::kPrereg;  // claims/confirm_prereg.yaml
  return skillseq::bench::isExperimentConfig(abs.string()) ? Kind::kExperiment : Kind::kLearner;
}

void load(Kind kind, const std::string& path, const skillseq::learning::AgentRegistry& agents) {
  switch (kind) {
    case Kind::kScene: skillseq::world::SceneConfig::load(path); break;
    case Kind::kTask: skillseq::skills::TaskConfig::load(path); break;
    case Kind::kLearner: skillseq::learning::LearnerConfig::load(path, agents.names()); break;
    case Kind::kExperiment: skillseq::bench::loadExperiment(path, agents); break;
    case Kind::kPrereg: skillseq::bench::readPrereg(path); break;
  }
}

// A key's position in the document: map keys and sequence indices.
struct Step {
  std::string key;  // map key, or "" for a sequence index
  std::size_t index{0};
};
using KeyPath = std::vector<Step>;

std::string describe(const KeyPath& p) {
  std::string s;
  for (const Step& st : p) s += st.key.empty() ? "[" + std::to_string(st.index) + "]" : (s.empty() ? "" : ".") + st.key;
  return s;
}

void collect(const YAML::Node& n, KeyPath& at, std::vector<KeyPath>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      at.push_back({kv.first.as<std::string>(), 0});
      out.push_back(at);
      collect(kv.second, at, out);
      at.pop_back();
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      at.push_back({"", i});
      if (n[i].IsMap()) collect(n[i], at, out);
      at.pop_back();
    }
  }
}

// The node that holds the last step of `p` (yaml-cpp nodes are handles: edits go through).
YAML::Node parentOf(YAML::Node root, const KeyPath& p) {
  // Node::operator= assigns through the handle (it would overwrite the tree); reset() rebinds.
  YAML::Node n = root;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) n.reset(p[i].key.empty() ? n[p[i].index] : n[p[i].key]);
  return n;
}

std::string emit(const YAML::Node& root) {
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

constexpr const char* kPlaceholder = "FUZZ_PLACEHOLDER_VALUE";
constexpr const char* kDupKey = "FUZZ_DUPLICATE_KEY";

// Raw YAML texts put in place of a value.
const std::vector<std::pair<std::string, std::string>> kValues = {
    {"wrong type (string)", "not-a-number"},
    {"wrong type (map)", "{fuzz: 1}"},
    {"wrong type (list)", "[1, two]"},
    {"wrong type (bool)", "true"},
    {"out of range (negative)", "-1"},
    {"out of range (zero)", "0"},
    {"NaN", ".nan"},
    {"inf", ".inf"},
    {"-inf", "-.inf"},
    {"huge", "1.0e308"},
    {"huge integer", "123456789012345678901234567890"},
    {"empty list", "[]"},
    {"empty", "''"},
    {"null", "~"},
};

struct Counts {
  int cases{0}, loaded{0}, rejected{0}, bad{0};
};

}  // namespace

BOOST_AUTO_TEST_CASE(every_shipped_yaml_key_mutated) {
  skillseq::learning::AgentRegistry agents;
  skillseq::learning::addDefaultAgents(agents);
  // A private copy of data/ so relative paths (scene, robot, learner, task) resolve.
  const fs::path work = fs::temp_directory_path() / ("skillseq_config_fuzz_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work / "data");
  fs::copy(kData, work / "data", fs::copy_options::recursive);

  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kData))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(fs::relative(e.path(), kData));
  std::sort(files.begin(), files.end());
  BOOST_TEST_REQUIRE(files.size() >= 5u);

  std::map<std::string, Counts> per_kind;
  Counts total;
  int reported = 0;
  // SKILLSEQ_FUZZ_STRIDE=k (ctest sets 3 under the sanitizers, whose loads
  // are ~6x slower): every k-th case of each file, the first always; the
  // release run takes every case.
  const char* stride_env = std::getenv("SKILLSEQ_FUZZ_STRIDE");
  const long stride = stride_env ? std::max(1L, std::strtol(stride_env, nullptr, 10)) : 1L;
  for (const fs::path& rel : files) {
    const fs::path original = kData / rel;
    const fs::path target = work / "data" / rel;
    const Kind kind = kindOf(rel, original);
    const std::string text = slurp(original);
    const YAML::Node pristine = YAML::Load(text);
    // The emitted (unmutated) document must load like the original.
    {
      std::ofstream(target) << emit(YAML::Clone(pristine));
      BOOST_CHECK_NO_THROW(load(kind, target.string(), agents));
    }
    std::vector<KeyPath> keys;
    KeyPath at;
    collect(pristine, at, keys);
    const std::regex located(std::regex_replace(target.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                             ":[0-9]+");
    long case_index = 0;
    const auto run_case = [&](const std::string& what, const std::string& yaml) {
      if (case_index++ % stride != 0) return;
      std::ofstream(target, std::ios::trunc) << yaml;
      Counts& k = per_kind[kindName(kind)];
      ++k.cases;
      ++total.cases;
      std::string failure;
      try {
        load(kind, target.string(), agents);
        ++k.loaded;
        ++total.loaded;
        if (std::getenv("SKILLSEQ_FUZZ_VERBOSE")) std::printf("%s: %s: LOADED\n", rel.string().c_str(), what.c_str());
        return;
      } catch (const skillseq::Error& e) {
        if (std::regex_search(e.what(), located)) {
          ++k.rejected;
          ++total.rejected;
          if (std::getenv("SKILLSEQ_FUZZ_VERBOSE")) std::printf("%s: %s: %s\n", rel.string().c_str(), what.c_str(), e.what());
          return;
        }
        failure = std::string("error without ") + target.filename().string() + ":LINE: " + e.what();
      } catch (const std::exception& e) {
        failure = std::string("not a skillseq::Error: ") + e.what();
      }
      ++k.bad;
      ++total.bad;
      if (reported++ < 60) BOOST_ERROR(rel.string() << ": " << what << ": " << failure);
    };
    for (const KeyPath& key : keys) {
      const std::string name = describe(key);
      // delete
      {
        YAML::Node root = YAML::Clone(pristine);
        YAML::Node parent = parentOf(root, key);
        parent.remove(key.back().key);
        run_case(name + ": deleted", emit(root));
      }
      for (const auto& [label, raw] : kValues) {
        YAML::Node root = YAML::Clone(pristine);
        parentOf(root, key)[key.back().key] = kPlaceholder;
        std::string y = emit(root);
        replaceAll(y, kPlaceholder, raw);
        run_case(name + ": " + label, y);
      }
      // duplicate key (the same key twice in its mapping, the second with another value)
      {
        YAML::Node root = YAML::Clone(pristine);
        YAML::Node parent = parentOf(root, key);
        parent[kDupKey] = kPlaceholder;
        std::string y = emit(root);
        replaceAll(y, kDupKey, key.back().key);
        replaceAll(y, kPlaceholder, "7");
        run_case(name + ": duplicate key", y);
      }
      // unknown sibling
      {
        YAML::Node root = YAML::Clone(pristine);
        parentOf(root, key)["fuzz_unknown_key"] = 1;
        run_case(name + ": unknown sibling", emit(root));
      }
    }
    std::ofstream(target, std::ios::trunc) << text;
  }
  fs::remove_all(work);
  std::ostringstream summary;
  summary << "config fuzz: " << files.size() << " files, " << total.cases << " cases (every " << stride << "): " << total.loaded << " loaded, "
          << total.rejected << " rejected with file:line, " << total.bad << " bad";
  for (const auto& [kind, c] : per_kind)
    summary << "; " << kind << " " << c.cases << " (" << c.loaded << " loaded, " << c.rejected << " rejected)";
  BOOST_TEST_MESSAGE(summary.str());
  std::printf("%s\n", summary.str().c_str());
  BOOST_TEST(total.bad == 0);
  BOOST_TEST(total.rejected > total.cases / 2);
}

BOOST_AUTO_TEST_CASE(every_subcommand_with_bad_arguments) {
  const std::string cli = SKILLSEQ_CLI;
  const fs::path work = fs::temp_directory_path() / ("skillseq_cli_fuzz_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work / "empty_dir");
  std::ofstream(work / "bad.json") << "{\"format\":\"skillseq-episode\",\"version\":1,\"frames\":[{\"t\":\"x\"}]}";
  std::ofstream(work / "garbage.yaml") << "key: [unclosed\n";
  const std::string missing = (work / "no_such_file.yaml").string();
  const std::string smoke = (kData / "experiments/smoke.yaml").string();
  const std::string scene = (kData / "scenes/drawer.yaml").string();
  const std::string task = (kData / "task.yaml").string();
  const std::string out = (work / "out").string();
  const std::string garbage = (work / "garbage.yaml").string();
  const std::string empty_dir = (work / "empty_dir").string();

  // Every case is invalid: none may start a run, a benchmark or a simulation.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"", {}},
      {"", {"no-such-command"}},
      {"", {"--no-such-flag"}},
      {"compare", {}},
      {"compare", {"--config", missing}},
      {"compare", {"--config", garbage}},
      {"compare", {"--config", scene}},  // a scene file is not an experiment
      {"compare", {"--config", smoke, "-j", "0", "--out", out}},
      {"compare", {"--config", smoke, "-j", "two", "--out", out}},
      {"compare", {"--config", smoke, "-j", "-3", "--out", out}},
      {"compare", {"--config"}},
      {"compare", {"--config", smoke, "--bogus"}},
      {"sweep", {}},
      {"sweep", {"--config", smoke}},
      {"sweep", {"--config", missing, "--emit-jobs", "-"}},
      {"aggregate", {}},
      {"aggregate", {missing}},
      {"aggregate", {empty_dir}},
      {"aggregate", {empty_dir, "extra"}},
      {"claims", {}},
      {"claims", {missing}},
      {"claims", {empty_dir}},
      {"claims", {empty_dir, "--out", out}},
      {"claims", {"--out"}},
      {"train", {}},
      {"train", {"--out", out, "--steps", "0"}},
      {"train", {"--out", out, "--steps", "-5"}},
      {"train", {"--out", out, "--steps", "ten"}},
      {"train", {"--out", out, "--steps", "1e99"}},
      {"train", {"--out", out, "--config", missing}},
      {"train", {"--out", out, "--config", garbage}},
      {"train", {"--out", out, "--method", "no-such-method"}},
      {"train", {"--out", out, "--seed", "-1"}},
      {"train", {"--out", out, "--seed", "nan"}},
      {"train", {"--out", out, "--stop-after-episodes", "x"}},
      {"train", {"--out"}},
      {"eval", {}},
      {"eval", {missing}},
      {"eval", {empty_dir}},
      {"eval", {empty_dir, "--episodes", "0"}},
      {"eval", {empty_dir, "--episodes", "many"}},
      {"eval", {empty_dir, "--seed-base", "-1"}},
      {"inspect", {}},
      {"inspect", {missing}},
      {"inspect", {empty_dir, "--episodes", "0"}},
      {"perf", {"--repeats", "0"}},
      {"perf", {"--repeats", "abc"}},
      {"perf", {"--task", missing}},
      {"perf", {"--task", garbage}},
      {"plan-bench", {"--queries", "0"}},
      {"plan-bench", {"--queries", "-1"}},
      {"plan-bench", {"--planners", "NoSuchPlanner"}},
      {"plan-bench", {"--task", missing}},
      {"plan-bench", {"--max-checks", "lots"}},
      {"plan-bench", {"--seed", "x"}},
      {"plan-bench", {"--seed", "-1"}},
      {"oracle", {"--seed", "-1"}},
      {"tolerance", {"--seed", "-2"}},
      {"scene", {"--seed", "-1"}},
      {"sim", {"--seed", "-1"}},
      {"record", {"--policy", "sim", "--seed", "-1", "--out", out + ".json"}},
      {"train", {"--out", out, "--stop-after-episodes", "-1"}},
      {"inspect", {empty_dir, "--seed-base", "-5"}},
      {"record", {"--policy", "no-such-policy", "--out", out + ".json"}},
      {"record", {"--policy", "sim", "--scene", missing, "--out", out + ".json"}},
      {"record", {"--policy", "sim", "--rate", "0", "--out", out + ".json"}},
      {"record", {"--policy", "sim", "--rate", "-1", "--out", out + ".json"}},
      {"record", {"--policy", "sim", "--steps", "0", "--out", out + ".json"}},
      {"record", {"--policy", empty_dir, "--out", out + ".json"}},
      {"record", {"--policy", "oracle", "--task", garbage, "--out", out + ".json"}},
      {"viewer", {}},
      {"viewer", {missing}},
      {"viewer", {(work / "bad.json").string()}},
      {"viewer", {scene}},
      {"oracle", {"--episodes", "0"}},
      {"oracle", {"--episodes", "x"}},
      {"oracle", {"--task", missing}},
      {"oracle", {"--task", scene}},  // a scene is not a task file
      {"tolerance", {"--skill", "fly"}},
      {"tolerance", {"--episodes", "0"}},
      {"tolerance", {"--distances", "abc"}},
      {"tolerance", {"--task", missing}},
      {"scene", {"--scene", missing}},
      {"scene", {"--scene", garbage}},
      {"scene", {"--scene", task}},  // a task file is not a scene
      {"scene", {"--seed", "abc"}},
      {"sim", {"--steps", "0"}},
      {"sim", {"--steps", "-3"}},
      {"sim", {"--scene", missing}},
  };
  const auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::map<std::string, int> per_command;
  int total = 0, bad = 0;
  for (const auto& [command, args] : cases) {
    std::string cmd = "timeout 30 " + quote(cli);
    if (!command.empty()) cmd += " " + command;
    std::string shown = command;
    for (const auto& a : args) {
      cmd += " " + quote(a);
      shown += " " + a;
    }
    const std::string log = (work / "log").string();
    const int rc = std::system((cmd + " > " + quote(log) + " 2>&1 < /dev/null").c_str());
    const std::string output = slurp(log);
    ++total;
    ++per_command[command.empty() ? "(none)" : command];
    BOOST_TEST_CONTEXT("skillseq " << shown << "\n" << output.substr(0, 600)) {
      // system() runs sh -c: a child killed by a signal shows as exit 128 + signal.
      const bool exited = WIFEXITED(rc);
      const int code = exited ? WEXITSTATUS(rc) : -1;
      const bool ok = exited && code != 0 && code < 124 && !output.empty();
      if (!ok) ++bad;
      BOOST_TEST(exited);
      BOOST_TEST(code != 0);
      BOOST_TEST(code < 124, "timed out (124) or killed by a signal (128 + n)");
      BOOST_TEST(!output.empty(), "no message");
    }
  }
  fs::remove_all(work);
  std::ostringstream summary;
  summary << "cli fuzz: " << total << " cases over " << per_command.size() << " commands, " << bad << " bad:";
  for (const auto& [c, n] : per_command) summary << " " << c << " " << n;
  BOOST_TEST_MESSAGE(summary.str());
  std::printf("%s\n", summary.str().c_str());
}

BOOST_AUTO_TEST_CASE(bad_task_files_stop_every_command_before_any_physics) {
  // Issue 24's bad task files through the CLI: `oracle --task F` and `train`
  // on a learner whose environment.task is F each exit non-zero with one
  // "skillseq: error: F:LINE:COL: ..." line, and train leaves no run directory.
  const std::string cli = SKILLSEQ_CLI;
  const fs::path work = fs::temp_directory_path() / ("skillseq_task_fuzz_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string objects =  // lines 2-7
      "objects:\n  drawers:\n    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}\n  blocks:\n"
      "    - {name: red, colour: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n"
      "    - {name: blue, colour: blue, x: [0.58, 0.64], y: [-0.10, -0.02]}\n";
  const std::string goal = "goal:\n  - {name: red_in, when: [\"in(red, drawer)\"], reward: 50}\n";
  const std::string skills = "skills: [pull:drawer, grasp:red, put:drawer]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unknown_object", objects + "goal:\n  - {name: g, when: [\"in(green, drawer)\"], reward: 5}\n" + skills},
      {"unknown_predicate", objects + "goal:\n  - {name: g, when: [\"inside(red, drawer)\"], reward: 5}\n" + skills},
      {"wrong_kind", objects + "goal:\n  - {name: g, when: [holding(drawer)], reward: 5}\n" + skills},
      {"unreachable_goal", objects + goal + "  - {name: closed, when: [closed(drawer)], reward: 9}\n" + skills},
      {"overlapping_placements",
       "objects:\n  drawers:\n    - {name: drawer}\n  blocks:\n    - {name: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n"
       "    - {name: blue, x: [0.47, 0.53], y: [-0.20, -0.12]}\n" + goal + skills},
      {"two_in_one_place", objects + "init: [\"on(red, blue)\", \"in(red, drawer)\"]\n" + goal + skills},
      {"drawer_out_of_reach",
       "objects:\n  drawers:\n    - {name: drawer, front_x: [1.00, 1.05], y: [-0.56, -0.48]}\n  blocks:\n"
       "    - {name: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n" + goal + skills},
  };
  for (const auto& [name, body] : cases) {
    const fs::path task = work / (name + ".yaml");
    std::ofstream(task) << "base: " << (kData / "task.yaml").string() << "\n" << body;
    const fs::path learner = work / (name + "_learner.yaml");
    std::ofstream(learner) << "environment: {task: " << task.string() << "}\n";
    const fs::path out = work / (name + "_run");
    const std::vector<std::string> commands = {
        "oracle --task '" + task.string() + "' --episodes 1",
        "train --config '" + learner.string() + "' --method improved --seed 1 --steps 10 --out '" + out.string() + "'"};
    for (const std::string& command : commands) {
      const std::string log = (work / "log").string();
      const int rc = std::system(("timeout 30 '" + cli + "' " + command + " > '" + log + "' 2>&1 < /dev/null").c_str());
      const std::string output = slurp(log);
      BOOST_TEST_CONTEXT(name << ": skillseq " << command << "\n" << output) {
        BOOST_TEST(WIFEXITED(rc));
        BOOST_TEST(WEXITSTATUS(rc) != 0);
        BOOST_TEST(WEXITSTATUS(rc) < 124);
        BOOST_TEST(output.rfind("skillseq: error: " + task.string() + ":", 0) == 0u, "the file:line first");
        BOOST_TEST(std::count(output.begin(), output.end(), '\n') == 1, "one line");
        BOOST_TEST(!fs::exists(out), "nothing written");
      }
    }
  }
  fs::remove_all(work);
}
