#include "skills/task_definition.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::skills {
namespace {

using world::BlockObject;
using world::BlockSupport;
using world::DrawerObject;
using world::TableRegion;

// An axis-aligned rectangle of the table top [m].
struct Rect {
  double x0, x1, y0, y1;
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const Rect& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
  Rect grown(double m) const { return {x0 - m, x1 + m, y0 - m, y1 + m}; }
};

std::string text(const Rect& r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "x [%.3f, %.3f], y [%.3f, %.3f]", r.x0, r.x1, r.y0, r.y1);
  return buf;
}

const std::map<std::string, std::array<double, 3>>& namedColours() {
  static const std::map<std::string, std::array<double, 3>> kColours = {
      {"red", {0.85, 0.25, 0.2}},   {"green", {0.12, 0.72, 0.28}},  {"blue", {0.2, 0.4, 0.85}},
      {"yellow", {0.95, 0.8, 0.2}}, {"orange", {0.95, 0.55, 0.15}}, {"purple", {0.6, 0.3, 0.75}},
      {"cyan", {0.2, 0.75, 0.8}},   {"white", {0.92, 0.92, 0.92}}, {"grey", {0.55, 0.55, 0.55}},
      {"black", {0.15, 0.15, 0.15}},
  };
  return kColours;
}

void readRange(ConfigMap& map, std::string_view key, std::array<double, 2>& range) {
  map.read(key, range);
  if (!(range[0] <= range[1])) map.fail(key, "expected [low, high] with low <= high");
}

void readName(ConfigMap& map, std::string& name, std::set<std::string>& taken) {
  if (!map.has("name")) map.fail("name", "every object needs a name");
  map.read("name", name);
  const bool ok = !name.empty() && std::islower(static_cast<unsigned char>(name[0])) &&
                  std::all_of(name.begin(), name.end(), [](char c) {
                    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
                  });
  if (!ok) map.fail("name", "expected a lower-case name of letters, digits and '_' (got '" + name + "')");
  if (name == "table" || name == "floor" || name == "on") map.fail("name", "'" + name + "' is reserved");
  if (!taken.insert(name).second) map.fail("name", "two objects are named '" + name + "'");
}

void readColour(ConfigMap& map, std::array<double, 3>& colour) {
  if (!map.has("colour")) return;
  std::string name;
  try {
    map.read("colour", name);
  } catch (const ConfigError&) {
    map.read("colour", colour);
    for (double v : colour)
      if (v < 0.0 || v > 1.0) map.fail("colour", "expected a colour name or [r, g, b] in [0, 1]");
    return;
  }
  const auto it = namedColours().find(name);
  if (it == namedColours().end()) {
    std::string known;
    for (const auto& [n, c] : namedColours()) known += (known.empty() ? "" : ", ") + n;
    map.fail("colour", "unknown colour '" + name + "'; known: " + known + ", or [r, g, b]");
  }
  colour = it->second;
}

// The table-top area a cabinet can occupy over its sampled range, its drawer
// opened as far as it goes (handle included): nothing else may start there.
Rect cabinetSweep(const DrawerObject& d, const world::SceneConfig& c) {
  const double front = d.front_x[0] - c.drawer.travel - c.handle.offset - c.handle.radius;
  return {front, d.front_x[1] + c.cabinet.depth, d.y[0] - c.cabinet.width / 2, d.y[1] + c.cabinet.width / 2};
}

Rect tableRect(const world::SceneConfig& c) { return {c.table.x[0], c.table.x[1], c.table.y[0], c.table.y[1]}; }

}  // namespace

int TaskDefinition::skillIndex(const std::string& name) const {
  for (std::size_t i = 0; i < skills.size(); ++i)
    if (skills[i].name == name) return static_cast<int>(i);
  return -1;
}

int TaskDefinition::uniqueInstanceOf(SkillId skill) const {
  int found = -1;
  for (std::size_t i = 0; i < skills.size(); ++i) {
    if (skills[i].skill != skill) continue;
    if (found >= 0) return -1;
    found = static_cast<int>(i);
  }
  return found;
}

std::vector<Conjunction> TaskDefinition::conjunctions() const {
  std::vector<Conjunction> out;
  for (const GoalStage& s : stages) out.push_back(s.when);
  return out;
}

TaskDefinition defaultTaskDefinition(const std::array<double, 4>& rewards) {
  using world::Predicate;
  using world::PredicateKind;
  TaskDefinition t;
  t.description = "open the drawer, put the block into it and close it (the paper's task)";
  t.stages = {
      {"drawer_open", {Predicate{PredicateKind::kOpen, 0, -1}}, rewards[0]},
      {"block_grasped", {Predicate{PredicateKind::kHolding, 0, -1}}, rewards[1]},
      {"block_in_drawer", {Predicate{PredicateKind::kIn, 0, 0}}, rewards[2]},
      {"drawer_closed", {Predicate{PredicateKind::kIn, 0, 0}, Predicate{PredicateKind::kClosed, 0, -1}}, rewards[3]},
  };
  t.skills = defaultSkillInstances();
  t.plan = {0, 1, 3, 2};
  return t;
}

void readSceneObjects(ConfigMap& top, world::SceneConfig& scene) {
  const bool explicit_objects = top.has("objects");
  ConfigMap objects = top.section("objects");
  world::SceneObjects& o = scene.objects;
  // Which blocks gave their own ranges (the defaults depend on where they start).
  std::vector<std::array<bool, 3>> given;
  if (explicit_objects) {
    o = world::SceneObjects{};
    std::set<std::string> taken;
    for (ConfigMap& m : objects.list("drawers")) {
      DrawerObject d;
      readName(m, d.name, taken);
      d.front_x = scene.randomization.cabinet_front_x;
      d.y = scene.randomization.cabinet_y;
      readRange(m, "front_x", d.front_x);
      readRange(m, "y", d.y);
      // The handle line's measured reach (scene reach:, shared/facts/workspace.md 6.2).
      const auto& r = scene.reach;
      if (d.front_x[0] < r.cabinet_front_x[0] || d.front_x[1] > r.cabinet_front_x[1])
        m.fail("front_x", "the arm cannot reach this drawer: its front must stay within the scene's reach.cabinet_front_x [" +
                              std::to_string(r.cabinet_front_x[0]) + ", " + std::to_string(r.cabinet_front_x[1]) + "]");
      if (d.y[0] < r.cabinet_y[0] || d.y[1] > r.cabinet_y[1])
        m.fail("y", "the arm cannot reach this drawer: its centre must stay within the scene's reach.cabinet_y [" +
                        std::to_string(r.cabinet_y[0]) + ", " + std::to_string(r.cabinet_y[1]) + "]");
      o.drawers.push_back(d);
    }
    for (ConfigMap& m : objects.list("blocks")) {
      BlockObject b;
      readName(m, b.name, taken);
      readColour(m, b.colour);
      b.size = scene.block.size;
      b.mass = scene.block.mass;
      m.read("size", b.size, 0.01, 0.06);
      m.read("mass", b.mass, 0.01, 1.0);
      given.push_back({m.has("x"), m.has("y"), m.has("yaw")});
      readRange(m, "x", b.x);
      readRange(m, "y", b.y);
      readRange(m, "yaw", b.yaw);
      o.blocks.push_back(b);
    }
    for (ConfigMap& m : objects.list("regions")) {
      TableRegion r;
      readName(m, r.name, taken);
      if (!m.has("x") || !m.has("y")) m.fail(m.has("x") ? "y" : "x", "a region needs x and y ranges");
      readRange(m, "x", r.x);
      readRange(m, "y", r.y);
      o.regions.push_back(r);
    }
    if (o.drawers.empty() && o.blocks.empty()) objects.fail("", "a task needs at least one drawer or block");
  } else {
    given.assign(o.blocks.size(), {true, true, true});
  }

  // init: the conditions that hold at reset (closed drawers and blocks on the table otherwise).
  std::vector<std::string> init;
  top.read("init", init);
  std::vector<std::string> placed(o.blocks.size()), set_drawer(o.drawers.size());
  for (std::size_t i = 0; i < init.size(); ++i) {
    world::Predicate p;
    try {
      p = world::parsePredicate(init[i], o);
    } catch (const Error& e) {
      throw ConfigError(top.where("init", i) + ": init: " + e.what());
    }
    const auto fail = [&](const std::string& why) { throw ConfigError(top.where("init", i) + ": init: '" + init[i] + "': " + why); };
    using world::PredicateKind;
    if (p.kind == PredicateKind::kHolding) fail("every episode starts with an empty gripper");
    if (p.kind == PredicateKind::kOpen || p.kind == PredicateKind::kClosed) {
      std::string& prev = set_drawer[static_cast<std::size_t>(p.a)];
      if (!prev.empty()) fail("the drawer's state is already set by '" + prev + "'");
      prev = init[i];
      o.drawers[static_cast<std::size_t>(p.a)].open = p.kind == PredicateKind::kOpen;
      continue;
    }
    std::string& prev = placed[static_cast<std::size_t>(p.a)];
    if (!prev.empty()) fail("two objects in one place: the block is already placed by '" + prev + "'");
    prev = init[i];
    BlockObject& b = o.blocks[static_cast<std::size_t>(p.a)];
    b.on = p.b;
    b.support = p.kind == PredicateKind::kIn ? BlockSupport::kDrawer
                : p.kind == PredicateKind::kOn ? BlockSupport::kBlock
                                               : BlockSupport::kRegion;
    if (p.kind == PredicateKind::kOn)
      for (std::size_t j = 0; j < o.blocks.size(); ++j)
        if (j != static_cast<std::size_t>(p.a) && o.blocks[j].support == BlockSupport::kBlock && o.blocks[j].on == p.b &&
            !placed[j].empty())
          fail("two objects in one place: '" + placed[j] + "' already stands on " + o.blocks[static_cast<std::size_t>(p.b)].name);
  }
  // A stack must end on something that is not a block.
  for (std::size_t i = 0; i < o.blocks.size(); ++i) {
    std::size_t b = i, hops = 0;
    while (o.blocks[b].support == BlockSupport::kBlock && hops <= o.blocks.size()) {
      b = static_cast<std::size_t>(o.blocks[b].on);
      ++hops;
    }
    if (hops > o.blocks.size()) top.fail("init", "the blocks stand on each other in a cycle (" + placed[i] + ")");
  }

  // Range defaults by support, then the placement checks.
  const world::RandomizationConfig& rz = scene.randomization;
  const Rect table = tableRect(scene);
  std::vector<Rect> occupied;  // table-top rects of blocks on the table, for the overlap check
  std::vector<std::string> occupant;
  for (std::size_t i = 0; i < o.blocks.size(); ++i) {
    BlockObject& b = o.blocks[i];
    const double half_diag = b.size * std::sqrt(0.5);
    const auto where = [&](const char* key) {
      return explicit_objects ? objects.where("blocks", i) : top.where(key);
    };
    switch (b.support) {
      case BlockSupport::kTable:
        if (!given[i][0]) b.x = rz.block_x;
        if (!given[i][1]) b.y = rz.block_y;
        break;
      case BlockSupport::kRegion: {
        const TableRegion& r = o.regions[static_cast<std::size_t>(b.on)];
        if (!given[i][0]) b.x = {r.x[0] + half_diag, r.x[1] - half_diag};
        if (!given[i][1]) b.y = {r.y[0] + half_diag, r.y[1] - half_diag};
        if (!(Rect{b.x[0], b.x[1], b.y[0], b.y[1]}.inside(Rect{r.x[0], r.x[1], r.y[0], r.y[1]})) || b.x[0] > b.x[1] ||
            b.y[0] > b.y[1])
          throw ConfigError(where("objects") + ": block '" + b.name + "' does not fit in region '" + r.name + "'");
        break;
      }
      case BlockSupport::kDrawer: {
        // x, y relative to the drawer box centre, inside its inner walls.
        if (!given[i][0]) b.x = {-0.03, 0.03};
        if (!given[i][1]) b.y = {-0.05, 0.05};
        const double ix = scene.drawer.depth / 2 - scene.drawer.wall - half_diag;
        const double iy = scene.drawer.width / 2 - scene.drawer.wall - half_diag;
        if (b.x[0] < -ix || b.x[1] > ix || b.y[0] < -iy || b.y[1] > iy)
          throw ConfigError(where("objects") + ": block '" + b.name + "': its x, y ranges (relative to the drawer centre) leave the drawer's inner walls (|x| <= " +
                            std::to_string(ix) + ", |y| <= " + std::to_string(iy) + ")");
        for (std::size_t j = 0; j < i; ++j) {
          const BlockObject& a = o.blocks[j];
          if (a.support != BlockSupport::kDrawer || a.on != b.on) continue;
          const double m = (a.size + b.size) * std::sqrt(0.5) / 2;
          if (Rect{a.x[0], a.x[1], a.y[0], a.y[1]}.grown(m).overlaps(Rect{b.x[0], b.x[1], b.y[0], b.y[1]}.grown(m)))
            throw ConfigError(where("objects") + ": overlapping initial placements: blocks '" + a.name + "' and '" + b.name +
                              "' can start in the same spot of drawer '" + o.drawers[static_cast<std::size_t>(b.on)].name + "'");
        }
        break;
      }
      case BlockSupport::kBlock:
        // x, y, yaw relative to the block below: centred on it.
        if (!given[i][0]) b.x = {-0.003, 0.003};
        if (!given[i][1]) b.y = {-0.003, 0.003};
        if (!given[i][2]) b.yaw = {-0.05, 0.05};
        break;
    }
    if (b.support == BlockSupport::kTable || b.support == BlockSupport::kRegion) {
      const Rect r = Rect{b.x[0], b.x[1], b.y[0], b.y[1]}.grown(half_diag);
      if (!r.inside(table))
        throw ConfigError(where("objects") + ": block '" + b.name + "' can start off the table (" + text(r) +
                          "; table " + text(table) + ")");
      for (std::size_t j = 0; j < occupied.size(); ++j)
        if (occupied[j].overlaps(r))
          throw ConfigError(where("objects") + ": overlapping initial placements: blocks '" + occupant[j] + "' and '" +
                            b.name + "' can start in one place (" + text(occupied[j]) + " and " + text(r) + ")");
      for (const DrawerObject& d : o.drawers)
        if (cabinetSweep(d, scene).overlaps(r))
          throw ConfigError(where("objects") + ": two objects in one place: block '" + b.name + "' can start where drawer '" +
                            d.name + "' or its cabinet stands (" + text(cabinetSweep(d, scene)) + ")");
      occupied.push_back(r);
      occupant.push_back(b.name);
    }
  }
  for (std::size_t k = 0; k < o.drawers.size(); ++k) {
    const Rect a = cabinetSweep(o.drawers[k], scene);
    if (!Rect{o.drawers[k].front_x[0], o.drawers[k].front_x[1] + scene.cabinet.depth, a.y0, a.y1}.inside(table))
      throw ConfigError(objects.where("drawers", k) + ": drawer '" + o.drawers[k].name + "': its cabinet can stand off the table");
    for (std::size_t j = 0; j < k; ++j)
      if (cabinetSweep(o.drawers[j], scene).overlaps(a))
        throw ConfigError(objects.where("drawers", k) + ": two objects in one place: the cabinets of '" + o.drawers[j].name +
                          "' and '" + o.drawers[k].name + "' can overlap (" + text(cabinetSweep(o.drawers[j], scene)) +
                          " and " + text(a) + ")");
  }
  for (std::size_t r = 0; r < o.regions.size(); ++r) {
    const TableRegion& g = o.regions[r];
    const Rect rr{g.x[0], g.x[1], g.y[0], g.y[1]};
    if (!rr.inside(table))
      throw ConfigError(objects.where("regions", r) + ": region '" + g.name + "' leaves the table (" + text(table) + ")");
    for (const DrawerObject& d : o.drawers)
      if (cabinetSweep(d, scene).overlaps(rr))
        throw ConfigError(objects.where("regions", r) + ": two objects in one place: region '" + g.name +
                          "' lies where drawer '" + d.name + "' or its cabinet stands");
    for (std::size_t q = 0; q < r; ++q) {
      const TableRegion& h = o.regions[q];
      if (rr.overlaps(Rect{h.x[0], h.x[1], h.y[0], h.y[1]}))
        throw ConfigError(objects.where("regions", r) + ": regions '" + h.name + "' and '" + g.name + "' overlap");
    }
  }
}

TaskDefinition readTaskDefinition(ConfigMap& top, const world::SceneObjects& objects, const TaskDefinition& fallback) {
  TaskDefinition t = fallback;
  top.read("name", t.name);
  top.read("description", t.description);
  if (top.has("goal")) {
    t.stages.clear();
    std::set<std::string> names;
    for (ConfigMap& m : top.list("goal")) {
      GoalStage g;
      if (!m.has("name")) m.fail("name", "every goal stage needs a name");
      m.read("name", g.name);
      if (!names.insert(g.name).second) m.fail("name", "two goal stages are named '" + g.name + "'");
      std::vector<std::string> when;
      if (!m.has("when")) m.fail("when", "expected the stage's predicates, e.g. when: [open(drawer)]");
      m.read("when", when);
      if (when.empty()) m.fail("when", "a stage needs at least one predicate");
      for (std::size_t i = 0; i < when.size(); ++i) {
        try {
          g.when.push_back(world::parsePredicate(when[i], objects));
        } catch (const Error& e) {
          throw ConfigError(m.where("when", i) + ": " + m.path() + ".when: " + e.what());
        }
      }
      if (!m.has("reward")) m.fail("reward", "every goal stage needs a reward");
      m.read("reward", g.reward, -1e6, 1e6);
      t.stages.push_back(std::move(g));
    }
    if (t.stages.empty()) top.fail("goal", "a task needs at least one goal stage");
  } else if (top.has("objects")) {
    top.fail("objects", "a task with its own objects needs a goal:");
  }
  if (top.has("skills")) {
    std::vector<std::string> names;
    top.read("skills", names);
    t.skills.clear();
    for (std::size_t i = 0; i < names.size(); ++i) {
      try {
        t.skills.push_back(parseSkillInstance(names[i], objects));
      } catch (const Error& e) {
        throw ConfigError(top.where("skills", i) + ": skills: " + e.what());
      }
      for (std::size_t j = 0; j < i; ++j)
        if (t.skills[j].name == t.skills[i].name)
          throw ConfigError(top.where("skills", i) + ": skills: '" + names[i] + "' is listed twice");
    }
    if (t.skills.empty()) top.fail("skills", "a task needs at least one skill");
    if (2 * t.skills.size() > 78) top.fail("skills", "at most 39 skill instances (histories store one character each)");
  } else if (top.has("objects")) {
    top.fail("objects", "a task with its own objects needs skills:");
  }
  return t;
}

void checkReachable(ConfigMap& top, TaskDefinition& task, const world::SceneObjects& objects, int max_steps) {
  const SymbolicState start = initialState(objects);
  const std::vector<Conjunction> stages = task.conjunctions();
  const SkillPlan plan = planSkills(start, 0, task.skills, stages, 64);
  if (!plan.found) {
    const GoalStage& g = task.stages[static_cast<std::size_t>(plan.stages)];
    throw ConfigError(top.where("goal", static_cast<std::size_t>(plan.stages)) + ": goal stage " +
                      std::to_string(plan.stages + 1) + " ('" + g.name +
                      "') cannot be reached from the initial state with the task's skills");
  }
  // The paper's task without a goal: of its own keeps any step limit (as
  // before task files: short limits are how step-limit behaviour is tested).
  if (top.has("goal") && static_cast<int>(plan.skills.size()) > max_steps)
    throw ConfigError(top.where("goal") + ": the goal needs " + std::to_string(plan.skills.size()) +
                      " skills, more than env.max_steps (" + std::to_string(max_steps) + ")");
  task.plan = plan.skills;
}

}  // namespace skillseq::skills
