// skillseq_replay: the C++ reference for the Python tests and overhead.py.
// Reads commands from stdin, one per line, and answers each with a JSON line:
//   reset SEED         -> {"reset": SEED, "observation": [...], "result_hash": "16 hex digits"}
//   step K X Y         -> the step's reward, stage, flags, hashes and wall time
//   oracle             -> a step with the oracle's action
// X and Y are read with strtod, so Python's repr() passes doubles exactly.
// Usage: skillseq_replay [TASK_FILE]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "learning/provenance.h"
#include "learning/task_environment.h"
#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace {

using namespace skillseq;

void printObservation(const learning::Observation& o) {
  std::printf("\"observation\": [");
  for (std::size_t i = 0; i < o.size(); ++i) std::printf("%s%.17g", i ? ", " : "", o[i]);
  std::printf("]");
}

int run(const std::string& task) {
  planning::silenceOmplLogs();
  learning::TaskEnvironment env(skills::TaskConfig::load(task));
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string cmd;
    in >> cmd;
    if (cmd.empty()) continue;
    if (cmd == "reset") {
      unsigned long long seed = 0;
      in >> seed;
      const learning::Observation o = env.reset(seed);
      std::printf("{\"reset\": %llu, ", seed);
      printObservation(o);
      std::printf(", \"result_hash\": \"%s\"}\n", learning::hashHex(env.taskEnv().resultHash()).c_str());
    } else if (cmd == "step" || cmd == "oracle") {
      skills::Action a;
      if (cmd == "oracle") {
        a = skills::oracleAction(env.taskEnv());
      } else {
        int k = 0;
        std::string x, y;
        in >> k >> x >> y;
        a = {k, std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr)};
      }
      const auto t0 = std::chrono::steady_clock::now();
      const learning::EnvStep s = env.step(a.skill, a.x, a.y);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::printf("{\"skill\": %d, \"x\": %.17g, \"y\": %.17g, \"reward\": %.17g, \"stage\": %d, \"new_stage\": %d, "
                  "\"done\": %s, \"invalid\": %s, \"collision\": %s, \"end_reason\": \"%s\", ",
                  static_cast<int>(a.skill), a.x, a.y, s.reward, s.stage, s.new_stage, s.done ? "true" : "false",
                  s.invalid ? "true" : "false", s.collision ? "true" : "false", s.end_reason.c_str());
      printObservation(s.observation);
      std::printf(", \"result_hash\": \"%s\", \"state_hash\": \"%s\", \"step_ms\": %.6f}\n",
                  learning::hashHex(env.taskEnv().resultHash()).c_str(),
                  learning::hashHex(env.taskEnv().world().stateHash()).c_str(), ms);
    } else {
      throw Error("unknown command '" + cmd + "'; known: reset SEED, step K X Y, oracle");
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc > 1 ? argv[1] : skills::defaultTaskPath());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skillseq_replay: error: %s\n", e.what());
    return 2;
  }
}
