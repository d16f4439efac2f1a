// _skillseq: the pybind11 layer under the `skillseq` Python package. It stays
// thin: C++ types in, plain Python values and float64 arrays out. 64-bit hashes
// go out as 16 lower-case hex digits (learning::hashHex): as ints they pass
// 2^63, which Gymnasium's vector envs cannot stack into their int64 info arrays. The Gymnasium
// API, spaces, the vector env and run files are Python (python/skillseq/).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bench/record/episode_recorder.h"
#include "learning/agent.h"
#include "learning/evaluation.h"
#include "learning/learner_config.h"
#include "learning/provenance.h"
#include "learning/revision.h"
#include "learning/run_lock.h"
#include "learning/run_request.h"
#include "learning/task_environment.h"
#include "learning/trainer.h"
#include "planning/motion_planner.h"
#include "planning/planner_registry.h"
#include "skills/oracle.h"
#include "skills/task_env.h"
#include "task_overrides.h"
#include "world/error.h"
#include "world/scene_config.h"
#include "world/world.h"

namespace py = pybind11;

namespace skillseq::python {
namespace {

using Clock = std::chrono::steady_clock;
using skills::SkillId;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// ODE allows one stepping world per thread at a time (docs: deps.md, P3), and
// the GIL is released while C++ runs: every call that builds, resets or steps
// a world holds this lock, never while waiting for the GIL.
std::mutex& physicsMutex() {
  static std::mutex m;
  return m;
}

// Runs `f` without the GIL, under the physics lock.
template <typename F>
auto withoutGil(F&& f) {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(physicsMutex());
  return f();
}

py::array_t<double> array(const double* p, std::size_t n) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  std::copy(p, p + n, a.mutable_data());
  return a;
}
py::array_t<double> array(const Eigen::Vector3d& v) { return array(v.data(), 3); }
py::array_t<double> array(const world::Vector7d& v) { return array(v.data(), 7); }
py::array_t<double> array(const std::vector<double>& v) { return array(v.data(), v.size()); }

py::dict pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  py::dict d;
  d["position"] = array(Eigen::Vector3d(X.translation()));
  d["quaternion"] = array(wxyz, 4);  // w, x, y, z
  return d;
}

// The paper's stage flags of the first drawer and block (the drawer task's
// names), from the predicates; empty for a scene without a drawer or a block.
py::dict stagesDict(const world::World& w) {
  py::dict d;
  const world::WorldState s = w.state();
  const world::SceneConfig& c = w.config();
  const world::PartIds& ids = w.partIds();
  if (!ids.drawers.empty() && !ids.blocks.empty()) {
    const bool in = world::blockIn(s, c, ids, 0, 0);
    d["drawer_open"] = world::drawerOpen(s, c, 0);
    d["block_grasped"] = world::holding(s, c, ids, 0);
    d["block_in_drawer"] = in;
    d["task_done"] = in && world::drawerClosed(s, c, 0);
    d["block_off_table"] = world::blockOffTable(s, c, 0);
  }
  d["diverged"] = s.diverged;
  return d;
}

// Block, drawer, cabinet and arm state of a world, as nested dicts of arrays.
py::dict worldState(const world::World& w) {
  const world::WorldState s = w.state();
  py::dict block = pose(s.blocks[0].X_WB);
  block["velocity"] = array(s.blocks[0].velocity);
  py::dict drawer = pose(s.drawers[0].X_WDrawer);
  drawer["opening"] = s.drawers[0].opening;
  drawer["handle"] = array(s.drawers[0].handle);
  py::dict arm;
  arm["q"] = array(s.q);
  arm["qd"] = array(s.qd);
  arm["tool"] = pose(s.X_WT);
  arm["finger_left"] = s.finger_left;
  arm["finger_right"] = s.finger_right;
  arm["gripper_opening"] = world::gripperOpening(s);
  arm["grasp_attached"] = w.graspAttached();
  py::list touching;
  for (const auto& [a, b] : s.touching)
    touching.append(py::make_tuple(w.parts()[static_cast<std::size_t>(a)].name,
                                   w.parts()[static_cast<std::size_t>(b)].name));
  py::dict d;
  d["time"] = s.time;
  d["step"] = s.step;
  d["block"] = block;
  d["drawer"] = drawer;
  d["cabinet"] = pose(s.drawers[0].X_WCabinet);
  d["arm"] = arm;
  d["touching"] = touching;
  d["stages"] = stagesDict(w);
  d["diverged"] = s.diverged;
  d["solver_messages"] = s.solver_messages;
  d["state_hash"] = learning::hashHex(w.stateHash());
  d["seed"] = w.seed();
  return d;
}

/// A skill instance index of `spec`. @throws py::value_error naming the known ones.
learning::SkillIndex skillAt(const learning::EnvSpec& spec, int index) {
  if (index < 0 || index >= spec.num_skills) {
    std::string known;
    for (int i = 0; i < spec.num_skills; ++i) known += (i ? ", " : "") + std::to_string(i) + " " + spec.skillName(i);
    throw py::value_error("unknown skill index " + std::to_string(index) + "; known: " + known);
  }
  return index;
}

int skillIndex(const std::string& name) {
  try {
    return static_cast<int>(skills::skillFromString(name));
  } catch (const ConfigError& e) {
    throw py::value_error(e.what());
  }
}

void requireFinite(double v, const char* what) {
  if (!std::isfinite(v))
    throw py::value_error(std::string("action parameter ") + what + " must be finite (got " + std::to_string(v) + ")");
}

world::Vector7d vector7(const std::vector<double>& v, const char* what) {
  if (v.size() != 7)
    throw py::value_error(std::string(what) + " needs 7 values (s0 s1 e0 e1 w0 w1 w2), got " +
                          std::to_string(v.size()));
  world::Vector7d q;
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(v[static_cast<std::size_t>(i)])) throw py::value_error(std::string(what) + " must be finite");
    q[i] = v[static_cast<std::size_t>(i)];
  }
  return q;
}

/// The task environment (learning::TaskEnvironment over skills::TaskEnv), an
/// optional episode recording, and the last step's timing.
class TaskEnvBinding {
 public:
  TaskEnvBinding(const std::string& task, const std::vector<TaskOverride>& overrides) : task_(task) {
    config_ = loadTaskConfig(task, overrides);
    env_ = withoutGil([&] { return std::make_unique<learning::TaskEnvironment>(config_); });
  }

  py::array_t<double> reset(std::uint64_t seed) {
    finishRecording();
    const learning::Observation obs = withoutGil([&] { return env_->reset(seed); });
    return array(obs);
  }

  py::dict step(int skill_index, double x, double y) {
    const learning::SkillIndex skill = skillAt(env_->spec(), skill_index);
    requireFinite(x, "x");
    requireFinite(y, "y");
    double step_ms = 0.0;
    const skills::StepResult r = withoutGil([&] {
      if (recorder_) recorder_->beginSkill(env_->spec().skillName(skill), x, y);
      const Clock::time_point t0 = Clock::now();
      env_->step(skill, x, y);
      step_ms = msSince(t0);
      return env_->lastResult();
    });
    if (recorder_) {
      record_return_ += r.reward;
      std::string reason = r.outcome.reason;
      if (r.collision) reason += (reason.empty() ? "" : "; ") + std::string("collision ") + r.outcome.collision_pair;
      if (r.invalid && r.outcome.completed() && !r.collision) reason = "no stage reached";
      recorder_->endSkill(r.reward, r.stage, std::string(skills::toString(r.outcome.status)), reason);
      if (r.done) finishRecording();
    }
    py::dict d;
    d["observation"] = array(r.observation.data(), r.observation.size());
    d["reward"] = r.reward;
    d["done"] = r.done;
    d["stage"] = r.stage;
    d["new_stage"] = r.new_stage;
    d["invalid"] = r.invalid;
    d["collision"] = r.collision;
    d["end_reason"] = r.end_reason;
    d["status"] = std::string(skills::toString(r.outcome.status));
    d["reason"] = r.outcome.reason;
    d["collision_pair"] = r.outcome.collision_pair;
    d["sim_steps"] = r.outcome.sim_steps;
    d["ik_ms"] = r.outcome.ik_ms;
    d["plan_ms"] = r.outcome.plan_ms;
    d["physics_ms"] = r.outcome.physics_ms;
    d["step_ms"] = step_ms;  // the whole C++ call, for the binding's overhead
    d["result_hash"] = learning::hashHex(env_->taskEnv().resultHash());
    return d;
  }

  py::tuple expertAction() const {
    const skills::Action a = skills::oracleAction(env_->taskEnv());
    return py::make_tuple(static_cast<int>(a.skill), a.x, a.y);
  }
  py::tuple expertParameters(int skill_index) const {
    const skills::Action a = skills::oracleParameters(env_->taskEnv(), skillAt(env_->spec(), skill_index));
    return py::make_tuple(a.x, a.y);
  }

  py::dict state() const {
    py::dict d = worldState(env_->taskEnv().world());
    d["stage"] = env_->taskEnv().stage();
    d["steps"] = env_->taskEnv().steps();
    d["done"] = env_->taskEnv().done();
    d["result_hash"] = learning::hashHex(env_->taskEnv().resultHash());
    return d;
  }

  /// Records the episode just reset into an episode file for `skillseq viewer`;
  /// written when the episode ends, at the next reset, or by stopRecording().
  void record(const std::string& path, double rate_hz) {
    const skills::TaskEnv& e = env_->taskEnv();
    if (e.done() || e.steps() > 0)
      throw Error("record() starts at an episode's beginning: call it after reset() and before the first step");
    finishRecording();
    auto rec = std::make_unique<bench::EpisodeRecorder>(rate_hz);
    rec->setMeta("policy", "python");
    rec->setMetaInteger("seed", e.seed());
    rec->setMeta("task", task_);
    rec->setMetaInteger("stages", static_cast<std::uint64_t>(config_.task.numStages()));
    rec->attach(env_->taskEnv().world(), bench::stageOf(config_.task.conjunctions()));
    recorder_ = std::move(rec);
    record_path_ = path;
    record_return_ = 0.0;
  }
  /// Writes an open recording now; returns its path ("" if none was open).
  std::string stopRecording() {
    const std::string path = recorder_ ? record_path_ : std::string();
    finishRecording();
    return path;
  }
  bool recording() const { return recorder_ != nullptr; }

  py::dict spec() const {
    const learning::EnvSpec& s = env_->spec();
    py::list bounds;
    for (learning::SkillIndex k = 0; k < s.num_skills; ++k) {
      const skills::ParamBounds& b = s.boundsOf(k);
      bounds.append(py::make_tuple(py::make_tuple(b.x[0], b.x[1]), py::make_tuple(b.y[0], b.y[1])));
    }
    py::dict d;
    d["observation_low"] = array(s.observation_low);
    d["observation_high"] = array(s.observation_high);
    d["bounds"] = bounds;
    d["skill_names"] = s.skill_names;
    d["stage_names"] = s.stage_names;
    // Entries that are positions (3 per block, then 3 per drawer handle); any
    // after them are folded yaws (env.observe_block_yaw).
    d["position_entries"] = skills::observationSize(config_.scene.objects);
    d["max_steps"] = s.max_steps;
    d["table_x"] = py::make_tuple(config_.scene.table.x[0], config_.scene.table.x[1]);
    d["table_y"] = py::make_tuple(config_.scene.table.y[0], config_.scene.table.y[1]);
    d["table_top_z"] = config_.scene.table.top_z;
    d["planner"] = config_.planner.planner;
    d["task"] = task_;
    return d;
  }

  const skills::TaskEnv& taskEnv() const { return env_->taskEnv(); }

 private:
  void finishRecording() {
    if (!recorder_) return;
    std::unique_ptr<bench::EpisodeRecorder> rec = std::move(recorder_);
    rec->setMetaNumber("return", record_return_);
    rec->detach();
    rec->write(record_path_);
  }

  std::string task_;
  skills::TaskConfig config_;
  std::unique_ptr<learning::TaskEnvironment> env_;
  std::unique_ptr<bench::EpisodeRecorder> recorder_;
  std::string record_path_;
  double record_return_{0.0};
};

/// world::World for physics-level use.
class WorldBinding {
 public:
  explicit WorldBinding(const std::string& scene)
      : config_(world::SceneConfig::load(scene)),
        world_(withoutGil([&] { return std::make_unique<world::World>(config_); })) {}

  void reset(std::uint64_t seed) {
    withoutGil([&] { world_->reset(seed); });
  }
  void step(int n) {
    if (n < 0) throw py::value_error("step(n) needs n >= 0 (got " + std::to_string(n) + ")");
    withoutGil([&] { world_->step(n); });
  }
  void setArmTarget(const std::vector<double>& q, const std::optional<std::vector<double>>& qd) {
    world_->setArmTarget(vector7(q, "q"), qd ? vector7(*qd, "qd") : world::Vector7d::Zero());
  }
  void setGripperTarget(double finger_q) {
    if (!std::isfinite(finger_q)) throw py::value_error("the gripper target must be finite");
    world_->setGripperTarget(finger_q);
  }
  world::World& world() { return *world_; }
  const world::World& world() const { return *world_; }
  double dt() const { return config_.physics.dt; }

 private:
  world::SceneConfig config_;
  std::unique_ptr<world::World> world_;
};

py::dict evalDict(const learning::EvalResult& e) {
  py::dict d;
  d["episodes"] = e.episodes;
  d["stage_success"] = array(e.stage_success.data(), e.stage_success.size());
  d["mean_return"] = e.mean_return;
  d["mean_steps"] = e.mean_steps;
  return d;
}

// `skillseq train` (bench/cli/cmd_learning.cpp runTrain), for Python: the same
// lock and the same resolution of start / resume (learning/run_request.h).
py::dict train(const std::string& config_path, bool config_given, const std::string& method, std::uint64_t seed,
               bool seed_given, std::uint64_t steps, bool steps_given, const std::string& out, bool resume,
               bool overwrite, bool progress, bool wait) {
  learning::AgentRegistry registry;
  learning::addDefaultAgents(registry);
  py::dict d;
  d["out"] = out;
  std::optional<learning::DirLock> lock;
  try {
    // Waiting (wait=True) blocks in C++: release the GIL meanwhile.
    py::gil_scoped_release release;
    lock.emplace(out, learning::kRunLockName, wait, &std::cerr);
  } catch (const learning::RunTakenError& e) {
    std::cerr << "skillseq.train: skipped: " << e.what() << " (wait=True to wait for it)" << std::endl;
    d["skipped"] = std::string(e.what());
    d["finished"] = false;
    return d;
  }
  learning::RunRequest q;
  q.out = out;
  q.config = config_path;
  q.config_given = config_given;
  q.method = method;
  q.seed = seed;
  q.seed_given = seed_given;
  q.steps = steps;
  q.steps_given = steps_given;
  q.resume = resume;
  q.overwrite = overwrite;
  learning::ResolvedRun resolved = learning::resolveRun(q, registry, &std::cerr);
  const learning::LearnerConfig& config = resolved.config;
  learning::TrainOptions& o = resolved.options;
  o.progress = progress ? &std::cerr : nullptr;
  const learning::TrainResult r = withoutGil([&] {
    std::unique_ptr<learning::Environment> env = learning::makeEnvironment(config);
    return learning::train(config, o, *env, registry);
  });
  d["method"] = config.method;
  d["seed"] = o.seed;
  d["episodes"] = r.episodes;
  d["steps"] = r.steps;
  d["finished"] = r.finished;
  d["wall_seconds"] = r.wall_seconds;
  d["last_eval"] = r.last_eval ? py::object(evalDict(*r.last_eval)) : py::object(py::none());
  d["skipped"] = py::none();
  return d;
}

}  // namespace
}  // namespace skillseq::python

PYBIND11_MODULE(_skillseq, m) {
  using namespace skillseq;
  using namespace skillseq::python;
  m.doc() = "C++ core of the skillseq package (use `import skillseq`)";
  planning::silenceOmplLogs();  // OMPL's default handler prints to stdout

  // skillseq::Error -> skillseq.Error (a RuntimeError); ConfigError is also a
  // ValueError. pybind11 tries the later registration first.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<ConfigError> config_error(m, "ConfigError", py::make_tuple(error, py::handle(PyExc_ValueError)));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      config_error(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });

  m.attr("__version__") = SKILLSEQ_VERSION;
  m.attr("skill_names") = py::make_tuple("pull", "grasp", "push", "put");
  m.def("skill_index", &skillIndex, "Skill name -> index; ValueError naming the known ones.");
  m.def("shipped_tasks", &skills::shippedTaskNames, "Names of the shipped tasks (data/tasks/*.yaml), sorted.");
  m.def("resolve_task_path", &skills::resolveTaskPath,
        "A task file's path, or a shipped task's name -> its path; ConfigError naming the shipped ones.");
  m.def("planners", [] { return planning::defaultPlannerRegistry().names(); },
        "Names of the planner registry (task key planner.planner).");
  m.def("methods", [] {
    learning::AgentRegistry r;
    learning::addDefaultAgents(r);
    return r.names();
  }, "Training methods (agent registry names).");
  m.def("default_task_path", &skills::defaultTaskPath);
  m.def("task_max_steps", [](const std::string& path) { return skills::TaskConfig::load(path).env.max_steps; },
        "env.max_steps of a task file (for gymnasium's registration), without building a world.");
  m.def("default_scene_path", &world::defaultScenePath);
  m.def("default_learner_config_path", &learning::defaultLearnerConfigPath);
  m.def("data_dir", &world::dataDir);
  m.def("git_revision", &learning::gitRevision);

  py::class_<TaskEnvBinding>(m, "TaskEnvCore", "skills::TaskEnv with its learning adapter; see skillseq.TaskEnv")
      .def(py::init<const std::string&, const std::vector<TaskOverride>&>(), py::arg("task"),
           py::arg("overrides") = std::vector<TaskOverride>{})
      .def("reset", &TaskEnvBinding::reset, py::arg("seed"))
      .def("step", &TaskEnvBinding::step, py::arg("skill"), py::arg("x"), py::arg("y"),
           "Runs one skill (the GIL is released meanwhile); a dict of the step's result.")
      .def("expert_action", &TaskEnvBinding::expertAction)
      .def("expert_parameters", &TaskEnvBinding::expertParameters, py::arg("skill"))
      .def("state", &TaskEnvBinding::state)
      .def("spec", &TaskEnvBinding::spec)
      .def("record", &TaskEnvBinding::record, py::arg("path"),
           py::arg("rate_hz") = bench::EpisodeRecorder::kDefaultRateHz)
      .def("stop_recording", &TaskEnvBinding::stopRecording)
      .def_property_readonly("recording", &TaskEnvBinding::recording)
      .def_property_readonly("stage", [](const TaskEnvBinding& e) { return e.taskEnv().stage(); })
      .def_property_readonly("steps", [](const TaskEnvBinding& e) { return e.taskEnv().steps(); })
      .def_property_readonly("done", [](const TaskEnvBinding& e) { return e.taskEnv().done(); })
      .def_property_readonly("seed", [](const TaskEnvBinding& e) { return e.taskEnv().seed(); })
      .def_property_readonly("result_hash", [](const TaskEnvBinding& e) { return learning::hashHex(e.taskEnv().resultHash()); })
      .def_property_readonly("state_hash", [](const TaskEnvBinding& e) { return learning::hashHex(e.taskEnv().world().stateHash()); });

  py::class_<WorldBinding>(m, "WorldCore", "world::World; see skillseq.World")
      .def(py::init<const std::string&>(), py::arg("scene"))
      .def("reset", &WorldBinding::reset, py::arg("seed"))
      .def("step", &WorldBinding::step, py::arg("n") = 1)
      .def("state", [](const WorldBinding& w) { return worldState(w.world()); })
      .def("set_arm_target", &WorldBinding::setArmTarget, py::arg("q"), py::arg("qd") = py::none())
      .def("set_gripper_target", &WorldBinding::setGripperTarget, py::arg("finger_q"))
      .def("open_gripper", [](WorldBinding& w) { w.world().openGripper(); })
      .def("close_gripper", [](WorldBinding& w) { w.world().closeGripper(); })
      .def("joint_positions", [](const WorldBinding& w) { return array(w.world().jointPositions()); })
      .def("part_names", [](const WorldBinding& w) {
        std::vector<std::string> names;
        for (const world::Part& p : w.world().parts()) names.push_back(p.name);
        return names;
      })
      .def_property_readonly("state_hash", [](const WorldBinding& w) { return learning::hashHex(w.world().stateHash()); })
      .def_property_readonly("seed", [](const WorldBinding& w) { return w.world().seed(); })
      .def_property_readonly("dt", &WorldBinding::dt)
      .def_property_readonly("home", [](const WorldBinding& w) {
        const auto& h = w.world().config().control.home;
        return array(h.data(), h.size());
      });

  m.def("train", &train, py::arg("config"), py::arg("config_given"), py::arg("method"), py::arg("seed"),
        py::arg("seed_given"), py::arg("steps"), py::arg("steps_given"), py::arg("out"), py::arg("resume") = false,
        py::arg("overwrite") = false, py::arg("progress") = false, py::arg("wait") = false,
        "learning::train as `skillseq train` runs it; the GIL is released meanwhile.");
}
