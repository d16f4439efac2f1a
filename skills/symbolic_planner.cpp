#include "skills/symbolic_planner.h"

#include <algorithm>
#include <deque>
#include <map>

#include "world/error.h"

namespace skillseq::skills {
namespace {

using Kind = BlockPlace::Kind;
using world::PredicateKind;

int heldBlock(const SymbolicState& s) {
  for (std::size_t i = 0; i < s.blocks.size(); ++i)
    if (s.blocks[i].kind == Kind::kHeld) return static_cast<int>(i);
  return -1;
}

// Nothing stands on block b.
bool clear(const SymbolicState& s, int b) {
  for (const BlockPlace& p : s.blocks)
    if (p.kind == Kind::kBlock && p.index == b) return false;
  return true;
}

// Whether block b can be reached from above: not in a closed drawer, nor on
// a block that is (a stack inherits its base's drawer).
bool exposed(const SymbolicState& s, int b) {
  for (std::size_t depth = 0; depth <= s.blocks.size(); ++depth) {
    const BlockPlace& p = s.blocks[static_cast<std::size_t>(b)];
    if (p.kind == Kind::kDrawer) return s.open[static_cast<std::size_t>(p.index)] != 0;
    if (p.kind != Kind::kBlock) return true;
    b = p.index;
  }
  return false;
}

// Advances `stage` while the next stage's conjunction holds.
int advance(const SymbolicState& s, int stage, const std::vector<Conjunction>& stages) {
  while (stage < static_cast<int>(stages.size())) {
    const Conjunction& c = stages[static_cast<std::size_t>(stage)];
    if (!std::all_of(c.begin(), c.end(), [&](const world::Predicate& p) { return holds(p, s); })) break;
    ++stage;
  }
  return stage;
}

}  // namespace

SymbolicState initialState(const world::SceneObjects& o) {
  SymbolicState s;
  for (const auto& d : o.drawers) s.open.push_back(d.open ? 1 : 0);
  for (const auto& b : o.blocks) {
    BlockPlace p;
    switch (b.support) {
      case world::BlockSupport::kTable: {
        p.kind = Kind::kTable;
        for (std::size_t r = 0; r < o.regions.size(); ++r) {
          const auto& g = o.regions[r];
          if (b.x[0] >= g.x[0] && b.x[1] <= g.x[1] && b.y[0] >= g.y[0] && b.y[1] <= g.y[1]) {
            p = {Kind::kRegion, static_cast<int>(r)};
            break;
          }
        }
        break;
      }
      case world::BlockSupport::kRegion: p = {Kind::kRegion, b.on}; break;
      case world::BlockSupport::kDrawer: p = {Kind::kDrawer, b.on}; break;
      case world::BlockSupport::kBlock: p = {Kind::kBlock, b.on}; break;
    }
    s.blocks.push_back(p);
  }
  return s;
}

SymbolicState abstractState(const world::WorldState& w, const world::SceneConfig& c, const world::PartIds& ids) {
  const world::SceneObjects& o = c.objects;
  SymbolicState s;
  for (std::size_t d = 0; d < o.drawers.size(); ++d) s.open.push_back(world::drawerOpen(w, c, static_cast<int>(d)) ? 1 : 0);
  for (std::size_t i = 0; i < o.blocks.size(); ++i) {
    const int b = static_cast<int>(i);
    BlockPlace p;
    if (world::holding(w, c, ids, b)) {
      p.kind = Kind::kHeld;
    } else {
      for (std::size_t d = 0; d < o.drawers.size() && p.kind == Kind::kTable; ++d)
        if (world::blockIn(w, c, ids, b, static_cast<int>(d))) p = {Kind::kDrawer, static_cast<int>(d)};
      for (std::size_t u = 0; u < o.blocks.size() && p.kind == Kind::kTable; ++u)
        if (u != i && world::blockOn(w, c, ids, b, static_cast<int>(u))) p = {Kind::kBlock, static_cast<int>(u)};
      for (std::size_t r = 0; r < o.regions.size() && p.kind == Kind::kTable; ++r)
        if (world::blockAt(w, c, ids, b, static_cast<int>(r))) p = {Kind::kRegion, static_cast<int>(r)};
    }
    s.blocks.push_back(p);
  }
  return s;
}

bool applicable(const SymbolicState& s, const SkillInstance& k) {
  const int held = heldBlock(s);
  switch (k.skill) {
    case SkillId::kPull: return held < 0 && !s.open[static_cast<std::size_t>(k.target)];
    case SkillId::kPush: return held < 0 && s.open[static_cast<std::size_t>(k.target)];
    case SkillId::kGrasp: return held < 0 && clear(s, k.target) && exposed(s, k.target);
    case SkillId::kPut:
      if (held < 0) return false;
      switch (k.target_kind) {
        case TargetKind::kDrawer: return s.open[static_cast<std::size_t>(k.target)] != 0;
        case TargetKind::kRegion: return true;
        case TargetKind::kBlock: {
          // Stacks stand on the table or in a region, never in a drawer or in the hand.
          const BlockPlace& below = s.blocks[static_cast<std::size_t>(k.target)];
          return k.target != held && clear(s, k.target) &&
                 (below.kind == Kind::kTable || below.kind == Kind::kRegion);
        }
      }
  }
  return false;
}

SymbolicState apply(const SymbolicState& s, const SkillInstance& k) {
  SKILLSEQ_DEMAND(applicable(s, k));
  SymbolicState n = s;
  switch (k.skill) {
    case SkillId::kPull: n.open[static_cast<std::size_t>(k.target)] = 1; break;
    case SkillId::kPush: n.open[static_cast<std::size_t>(k.target)] = 0; break;
    case SkillId::kGrasp: n.blocks[static_cast<std::size_t>(k.target)] = {Kind::kHeld, -1}; break;
    case SkillId::kPut: {
      BlockPlace& p = n.blocks[static_cast<std::size_t>(heldBlock(s))];
      p.index = k.target;
      p.kind = k.target_kind == TargetKind::kDrawer ? Kind::kDrawer
               : k.target_kind == TargetKind::kBlock ? Kind::kBlock
                                                     : Kind::kRegion;
      break;
    }
  }
  return n;
}

bool holds(const world::Predicate& p, const SymbolicState& s) {
  const auto block = [&](int i) { return s.blocks[static_cast<std::size_t>(i)]; };
  switch (p.kind) {
    case PredicateKind::kOpen: return s.open[static_cast<std::size_t>(p.a)] != 0;
    case PredicateKind::kClosed: return s.open[static_cast<std::size_t>(p.a)] == 0;
    case PredicateKind::kHolding: return block(p.a).kind == Kind::kHeld;
    case PredicateKind::kIn: return block(p.a) == BlockPlace{Kind::kDrawer, p.b};
    case PredicateKind::kOn: return block(p.a) == BlockPlace{Kind::kBlock, p.b};
    case PredicateKind::kAt: return block(p.a) == BlockPlace{Kind::kRegion, p.b};
  }
  return false;
}

SkillPlan planSkills(const SymbolicState& start, int stage, const std::vector<SkillInstance>& skills,
                     const std::vector<Conjunction>& stages, int max_length) {
  struct Node {
    SymbolicState state;
    int stage;
    int parent;
    int skill;
    int depth;
  };
  const int goal = static_cast<int>(stages.size());
  std::vector<Node> nodes;
  std::map<std::pair<SymbolicState, int>, int> seen;  // ordered: the search is the same every run
  std::deque<int> queue;
  SkillPlan plan;
  const int first = advance(start, stage, stages);
  nodes.push_back({start, first, -1, -1, 0});
  seen[{start, first}] = 0;
  queue.push_back(0);
  plan.stages = first;
  int found = first >= goal ? 0 : -1;
  while (found < 0 && !queue.empty()) {
    const int at = queue.front();
    queue.pop_front();
    if (nodes[static_cast<std::size_t>(at)].depth >= max_length) continue;
    for (std::size_t k = 0; k < skills.size() && found < 0; ++k) {
      const Node& from = nodes[static_cast<std::size_t>(at)];
      if (!applicable(from.state, skills[k])) continue;
      SymbolicState next = apply(from.state, skills[k]);
      const int next_stage = advance(next, from.stage, stages);
      if (!seen.emplace(std::make_pair(next, next_stage), static_cast<int>(nodes.size())).second) continue;
      plan.stages = std::max(plan.stages, next_stage);
      nodes.push_back({std::move(next), next_stage, at, static_cast<int>(k), from.depth + 1});
      if (next_stage >= goal) found = static_cast<int>(nodes.size()) - 1;
      queue.push_back(static_cast<int>(nodes.size()) - 1);
    }
  }
  if (found < 0) return plan;
  plan.found = true;
  for (int n = found; nodes[static_cast<std::size_t>(n)].parent >= 0; n = nodes[static_cast<std::size_t>(n)].parent)
    plan.skills.push_back(nodes[static_cast<std::size_t>(n)].skill);
  std::reverse(plan.skills.begin(), plan.skills.end());
  return plan;
}

}  // namespace skillseq::skills
