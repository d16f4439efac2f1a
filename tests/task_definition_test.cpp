// Task files (data/tasks/*.yaml): the strict reader's errors, skill instances,
// the symbolic planner, and the shipped drawer_block task equal to the paper's
// task (data/task.yaml) bit for bit.
#define BOOST_TEST_MODULE task_definition_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/skill_instance.h"
#include "skills/symbolic_planner.h"
#include "skills/task_config.h"
#include "skills/task_definition.h"
#include "skills/task_env.h"
#include "world/error.h"
#include "world/scene_config.h"

namespace sk = skillseq::skills;
namespace sw = skillseq::world;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / "skillseq_task_definition_test";
  fs::create_directories(d);
  return d;
}

// Writes `body` under a first line `base: <data/task.yaml>` and returns the path.
std::string taskFile(const std::string& name, const std::string& body) {
  const fs::path p = tempDir() / (name + ".yaml");
  std::ofstream(p) << "base: " << sw::dataDir() << "/task.yaml\n" << body;
  return p.string();
}

// The message of the ConfigError that loading `path` throws ("(loaded)" if none).
std::string loadError(const std::string& path) {
  try {
    sk::TaskConfig::load(path);
  } catch (const skillseq::ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

// One drawer and two blocks, red and blue, on the table (line 2 on).
const char* kTwoBlocks =
    "objects:\n"                                                                          // 2
    "  drawers:\n"                                                                        // 3
    "    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}\n"                    // 4
    "  blocks:\n"                                                                         // 5
    "    - {name: red, colour: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n"                // 6
    "    - {name: blue, colour: blue, x: [0.58, 0.64], y: [-0.10, -0.02]}\n";             // 7

std::vector<std::string> names(const sk::TaskDefinition& t, const std::vector<int>& plan) {
  std::vector<std::string> out;
  for (int i : plan) out.push_back(t.skills[static_cast<std::size_t>(i)].name);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(drawer_block_file_is_the_paper_task) {
  skillseq::planning::silenceOmplLogs();
  const sk::TaskConfig paper = sk::TaskConfig::load(sk::defaultTaskPath());
  const sk::TaskConfig file = sk::TaskConfig::load(sk::resolveTaskPath("drawer_block"));
  BOOST_TEST(file.task.name == "drawer_block");
  BOOST_TEST(paper.task.name == "drawer_block");
  // The same goal, skills and plan.
  BOOST_REQUIRE(file.task.numStages() == paper.task.numStages());
  for (int k = 0; k < paper.task.numStages(); ++k) {
    const auto& a = paper.task.stages[static_cast<std::size_t>(k)];
    const auto& b = file.task.stages[static_cast<std::size_t>(k)];
    BOOST_TEST(a.name == b.name);
    BOOST_TEST(a.reward == b.reward);
    BOOST_TEST((a.when == b.when));
  }
  BOOST_REQUIRE(file.task.numSkills() == 4);
  for (int i = 0; i < 4; ++i) {
    BOOST_TEST(file.task.skills[static_cast<std::size_t>(i)].name == paper.task.skills[static_cast<std::size_t>(i)].name);
    const sk::ParamBounds a = paper.instanceBounds(i), b = file.instanceBounds(i);
    BOOST_TEST(a.x == b.x, boost::test_tools::per_element());
    BOOST_TEST(a.y == b.y, boost::test_tools::per_element());
    const sk::ParamBounds ra = paper.instanceRelativeBounds(i), rb = file.instanceRelativeBounds(i);
    BOOST_TEST(ra.x == rb.x, boost::test_tools::per_element());
    BOOST_TEST(ra.y == rb.y, boost::test_tools::per_element());
  }
  BOOST_TEST((file.task.plan == std::vector<int>{0, 1, 3, 2}));  // pull, grasp, put, push
  BOOST_TEST((paper.task.plan == file.task.plan));
  // The same objects.
  BOOST_REQUIRE(file.scene.objects.drawers.size() == 1u);
  BOOST_REQUIRE(file.scene.objects.blocks.size() == 1u);
  const sw::BlockObject& pb = paper.scene.objects.blocks[0];
  const sw::BlockObject& fb = file.scene.objects.blocks[0];
  BOOST_TEST(fb.name == pb.name);
  BOOST_TEST(fb.x == pb.x, boost::test_tools::per_element());
  BOOST_TEST(fb.y == pb.y, boost::test_tools::per_element());
  BOOST_TEST(fb.yaw == pb.yaw, boost::test_tools::per_element());
  BOOST_TEST(fb.colour == pb.colour, boost::test_tools::per_element());
  BOOST_TEST(fb.size == pb.size);
  BOOST_TEST(fb.mass == pb.mass);
  BOOST_TEST(file.scene.objects.drawers[0].front_x == paper.scene.objects.drawers[0].front_x,
             boost::test_tools::per_element());
  BOOST_TEST(file.scene.objects.drawers[0].y == paper.scene.objects.drawers[0].y, boost::test_tools::per_element());

  // The oracle's episodes on both: the same result hash, step for step.
  sk::TaskEnv a(paper), b(file);
  for (std::uint64_t seed : {1u, 4u}) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      a.reset(seed);
      b.reset(seed);
      BOOST_TEST(a.resultHash() == b.resultHash());
      while (!a.done()) {
        const sk::Action x = sk::oracleAction(a), y = sk::oracleAction(b);
        BOOST_TEST_REQUIRE(x.skill == y.skill);
        BOOST_TEST_REQUIRE(x.x == y.x);
        BOOST_TEST_REQUIRE(x.y == y.y);
        a.step(x.skill, x.x, x.y);
        b.step(y.skill, y.x, y.y);
        BOOST_TEST_REQUIRE(a.resultHash() == b.resultHash());
      }
      BOOST_TEST(b.done());
      BOOST_TEST(a.stage() == 4);
    }
  }
}

BOOST_AUTO_TEST_CASE(skill_instances_parse_over_the_objects) {
  sw::SceneObjects o;
  o.drawers = {sw::DrawerObject{"top"}};
  o.blocks = {sw::BlockObject{"red"}, sw::BlockObject{"blue"}};
  o.regions = {sw::TableRegion{"left", {0.4, 0.5}, {0.0, 0.1}}};
  const sk::SkillInstance pull = sk::parseSkillInstance("pull:top", o);
  BOOST_TEST((pull.skill == sk::SkillId::kPull && pull.target_kind == sk::TargetKind::kDrawer && pull.target == 0));
  const sk::SkillInstance grasp = sk::parseSkillInstance("grasp:blue", o);
  BOOST_TEST((grasp.skill == sk::SkillId::kGrasp && grasp.target_kind == sk::TargetKind::kBlock && grasp.target == 1));
  const sk::SkillInstance on = sk::parseSkillInstance("put:on:red", o);
  BOOST_TEST((on.skill == sk::SkillId::kPut && on.target_kind == sk::TargetKind::kBlock && on.target == 0));
  const sk::SkillInstance region = sk::parseSkillInstance("put:left", o);
  BOOST_TEST((region.target_kind == sk::TargetKind::kRegion && region.target == 0));
  BOOST_TEST((sk::parseSkillInstance("put:top", o).target_kind == sk::TargetKind::kDrawer));
  BOOST_TEST(region.name == "put:left");
  const auto message = [&](const std::string& text) -> std::string {
    try {
      sk::parseSkillInstance(text, o);
    } catch (const skillseq::Error& e) {
      return e.what();
    }
    return "(parsed)";
  };
  BOOST_TEST(message("pul:top").find("pul") != std::string::npos, message("pul:top"));
  BOOST_TEST(message("grasp:top").find("a block") != std::string::npos, message("grasp:top"));
  BOOST_TEST(message("pull:red").find("drawer") != std::string::npos, message("pull:red"));
  BOOST_TEST(message("put:nowhere").find("nowhere") != std::string::npos, message("put:nowhere"));
  BOOST_TEST(message("push").find("push") != std::string::npos, message("push"));
}

BOOST_AUTO_TEST_CASE(the_planner_finds_the_shortest_sequence_through_the_stages_in_order) {
  sw::SceneObjects o;
  o.drawers = {sw::DrawerObject{"drawer"}};
  o.blocks = {sw::BlockObject{"red"}, sw::BlockObject{"blue"}};
  const std::vector<std::string> allowed{"pull:drawer", "push:drawer", "grasp:red",   "grasp:blue",
                                         "put:drawer",  "put:on:red",  "put:on:blue"};
  std::vector<sk::SkillInstance> skills;
  for (const std::string& s : allowed) skills.push_back(sk::parseSkillInstance(s, o));
  const auto p = [&](const std::string& text) { return sw::parsePredicate(text, o); };
  const auto plan = [&](const std::vector<sk::Conjunction>& stages, int max_length = 16) {
    const sk::SkillPlan r = sk::planSkills(sk::initialState(o), 0, skills, stages, max_length);
    std::vector<std::string> out;
    for (int i : r.skills) out.push_back(allowed[static_cast<std::size_t>(i)]);
    return std::make_pair(r, out);
  };
  // Both blocks into the drawer, then closed: 6 skills, red first (stage order).
  {
    const auto [r, seq] = plan({{p("in(red, drawer)")}, {p("in(blue, drawer)")}, {p("in(red, drawer)"), p("in(blue, drawer)"), p("closed(drawer)")}});
    BOOST_TEST(r.found);
    BOOST_TEST(r.stages == 3);
    BOOST_TEST((seq == std::vector<std::string>{"pull:drawer", "grasp:red", "put:drawer", "grasp:blue", "put:drawer",
                                                "push:drawer"}));
  }
  // The same skill set, two orders: red on blue, or blue on red.
  {
    const auto [r, seq] = plan({{p("on(red, blue)")}});
    BOOST_TEST((seq == std::vector<std::string>{"grasp:red", "put:on:blue"}));
    const auto [r2, seq2] = plan({{p("on(blue, red)")}});
    BOOST_TEST((seq2 == std::vector<std::string>{"grasp:blue", "put:on:red"}));
  }
  // Unreachable: with red in the drawer nothing can put it back on the table
  // (no region, no put on the table), so blue never stands on it; the stages
  // reached so far are reported.
  {
    const auto [r, seq] = plan({{p("in(red, drawer)")}, {p("on(blue, red)")}});
    BOOST_TEST(!r.found);
    BOOST_TEST(r.stages == 1);
    BOOST_TEST(seq.empty());
  }
  // A budget too short for the goal finds nothing.
  {
    const auto [r, seq] = plan({{p("in(red, drawer)"), p("closed(drawer)")}}, 3);
    BOOST_TEST(!r.found);
    const auto [r4, seq4] = plan({{p("in(red, drawer)"), p("closed(drawer)")}}, 4);
    BOOST_TEST(r4.found);
    BOOST_TEST(seq4.size() == 4u);
  }
  // A stage that already holds at the start counts at once (a closed drawer).
  {
    const auto [r, seq] = plan({{p("closed(drawer)")}});
    BOOST_TEST(r.found);
    BOOST_TEST(seq.empty());
  }
}

BOOST_AUTO_TEST_CASE(a_two_block_task_file_loads_and_plans) {
  const std::string path = taskFile("two_blocks", std::string(kTwoBlocks) +
                                                      "goal:\n"
                                                      "  - {name: red_in, when: [\"in(red, drawer)\"], reward: 50}\n"
                                                      "  - {name: blue_in, when: [\"in(blue, drawer)\"], reward: 50}\n"
                                                      "  - {name: closed, when: [closed(drawer)], reward: 100}\n"
                                                      "skills: [pull:drawer, grasp:red, grasp:blue, put:drawer, push:drawer]\n");
  const sk::TaskConfig t = sk::TaskConfig::load(path);
  BOOST_TEST(t.task.name == "two_blocks");
  BOOST_TEST(t.task.numStages() == 3);
  BOOST_TEST(t.scene.objects.blocks.size() == 2u);
  BOOST_TEST((names(t.task, t.task.plan) ==
              std::vector<std::string>{"pull:drawer", "grasp:red", "put:drawer", "grasp:blue", "put:drawer", "push:drawer"}));
}

BOOST_AUTO_TEST_CASE(bad_task_files_get_one_error_with_file_line_and_key) {
  struct Case {
    std::string name, body;
    std::vector<std::string> expect;  ///< Each in the message.
  };
  const std::string goal1 = "goal:\n  - {name: red_in, when: [\"in(red, drawer)\"], reward: 50}\n";  // lines 8-9
  const std::string skills1 = "skills: [pull:drawer, grasp:red, put:drawer]\n";                      // line 10
  const std::vector<Case> cases = {
      {"unknown_goal_key", std::string(kTwoBlocks) + "goal:\n  - {name: red_in, when: [\"in(red, drawer)\"], reward: 50, rewrd: 5}\n" + skills1,
       {":9:", "unknown key 'goal[0].rewrd'"}},
      {"unknown_predicate", std::string(kTwoBlocks) + "goal:\n  - {name: g, when: [\"inside(red, drawer)\"], reward: 5}\n" + skills1,
       {"inside"}},
      {"unknown_object", std::string(kTwoBlocks) + "goal:\n  - {name: g, when: [\"in(green, drawer)\"], reward: 5}\n" + skills1,
       {"green"}},
      {"wrong_kind", std::string(kTwoBlocks) + "goal:\n  - {name: g, when: [holding(drawer)], reward: 5}\n" + skills1,
       {"holding"}},
      {"unknown_skill", std::string(kTwoBlocks) + goal1 + "skills: [pull:drawer, grab:red, put:drawer]\n", {"grab"}},
      {"skill_wrong_target", std::string(kTwoBlocks) + goal1 + "skills: [pull:drawer, grasp:drawer, put:drawer]\n",
       {"grasp:drawer"}},
      {"unreachable", std::string(kTwoBlocks) + goal1 + "  - {name: closed, when: [closed(drawer)], reward: 9}\n" + skills1,
       {":10:", "goal stage 2 ('closed') cannot be reached"}},
      {"too_long", std::string(kTwoBlocks) + goal1 + skills1 + "env: {max_steps: 2}\n",
       {"the goal needs 3 skills, more than env.max_steps (2)"}},
      {"out_of_reach",
       "objects:\n  drawers:\n    - {name: drawer, front_x: [1.00, 1.05], y: [-0.56, -0.48]}\n  blocks:\n"
       "    - {name: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n" + goal1 + skills1,
       {":4:", "objects.drawers[0].front_x: the arm cannot reach this drawer"}},
      {"overlap",
       "objects:\n  drawers:\n    - {name: drawer}\n  blocks:\n    - {name: red, x: [0.46, 0.52], y: [-0.22, -0.14]}\n"
       "    - {name: blue, x: [0.47, 0.53], y: [-0.20, -0.12]}\n" + goal1 + skills1,
       {"overlapping initial placements: blocks 'red' and 'blue'"}},
      {"two_in_one_place",
       std::string(kTwoBlocks) + "init: [\"on(red, blue)\", \"in(red, drawer)\"]\n" + goal1 + skills1,
       {"two objects in one place"}},
      {"duplicate_name",
       "objects:\n  drawers:\n    - {name: drawer}\n  blocks:\n    - {name: drawer}\n" + goal1 + skills1,
       {":6:", "objects.blocks[0].name: two objects are named 'drawer'"}},
      {"no_skills", std::string(kTwoBlocks) + goal1, {"a task with its own objects needs skills:"}},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.name) {
      const std::string path = taskFile(c.name, c.body);
      const std::string m = loadError(path);
      BOOST_TEST(m.find(path) == 0u, m);  // the file first
      for (const std::string& e : c.expect) BOOST_TEST(m.find(e) != std::string::npos, e << " in: " << m);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_base_files_error_names_the_base_file) {
  const fs::path dir = tempDir();
  const fs::path base = dir / "base_with_typo.yaml";
  std::ofstream(base) << "base: " << sw::dataDir() << "/task.yaml\nplanner:\n  plannr: PRM\n";
  const fs::path top = dir / "over_base.yaml";
  std::ofstream(top) << "base: base_with_typo.yaml\nenv: {max_steps: 9}\n";
  const std::string m = loadError(top.string());
  BOOST_TEST(m.find(base.string() + ":3:") == 0u, m);  // file:line:column
  BOOST_TEST(m.find("unknown key 'planner.plannr'") != std::string::npos, m);
  // A key of the top file stands over the base's; the base's others still count.
  std::ofstream(base) << "base: " << sw::dataDir() << "/task.yaml\nenv: {max_steps: 7}\nplanner: {goal_bias: 0.2}\n";
  const sk::TaskConfig t = sk::TaskConfig::load(top.string());
  BOOST_TEST(t.env.max_steps == 9);
  BOOST_TEST(t.planner.goal_bias == 0.2);
  // A cycle of base: files is an error, not a hang.
  std::ofstream(base) << "base: over_base.yaml\n";
  BOOST_TEST(loadError(top.string()).find("cycle") != std::string::npos, loadError(top.string()));
}

BOOST_AUTO_TEST_CASE(the_two_block_task_runs_in_physics_with_the_expert) {
  // data/tasks/two_blocks.yaml: the real skills and ODE, no teleports; the
  // oracle replans from the abstracted world state before every step.
  // `skillseq oracle --task two_blocks --episodes 100`: 100/100 reach stage 6.
  skillseq::planning::silenceOmplLogs();
  const sk::TaskConfig t = sk::TaskConfig::load(sk::resolveTaskPath("two_blocks"));
  BOOST_TEST(t.task.numStages() == 6);
  sk::TaskEnv env(t);
  for (std::uint64_t seed : {1u, 2u}) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      env.reset(seed);
      std::vector<int> ran;
      while (!env.done()) {
        const sk::Action a = sk::oracleAction(env);
        ran.push_back(a.skill);
        const sk::StepResult r = env.step(a.skill, a.x, a.y);
        BOOST_TEST(r.new_stage > 0, t.task.skills[static_cast<std::size_t>(a.skill)].name << ": " << r.outcome.reason);
      }
      BOOST_TEST(env.stage() == 6);
      BOOST_TEST((names(t.task, ran) == names(t.task, t.task.plan)));
    }
  }
}
