#include "world/predicates.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "world/error.h"

namespace skillseq::world {
namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

std::string names(const SceneObjects& o) {
  std::string out;
  for (const auto& d : o.drawers) out += (out.empty() ? "" : ", ") + d.name;
  for (const auto& b : o.blocks) out += (out.empty() ? "" : ", ") + b.name;
  for (const auto& r : o.regions) out += (out.empty() ? "" : ", ") + r.name;
  return out.empty() ? "none" : out;
}

// What an object name stands for, for messages.
std::string kindOf(const SceneObjects& o, const std::string& name) {
  if (o.drawerIndex(name) >= 0) return "a drawer";
  if (o.blockIndex(name) >= 0) return "a block";
  if (o.regionIndex(name) >= 0) return "a region";
  return "";
}

int lookup(const SceneObjects& o, const std::string& name, const std::string& want, std::string_view text) {
  const int i = want == "drawer" ? o.drawerIndex(name) : want == "block" ? o.blockIndex(name) : o.regionIndex(name);
  if (i >= 0) return i;
  const std::string kind = kindOf(o, name);
  if (kind.empty())
    throw Error("'" + std::string(text) + "': unknown object '" + name + "' (objects: " + names(o) + ")");
  throw Error("'" + std::string(text) + "': '" + name + "' is " + kind + ", expected a " + want);
}

bool atRest(const BlockState& b, const SceneConfig& c) { return b.velocity.norm() < c.stages.rest_speed; }

bool fingerTouches(const WorldState& s, const PartIds& p, int part) {
  return touching(s, part, p.finger_left) || touching(s, part, p.finger_right);
}

// Lowest corner of a (possibly tilted) cube of edge `size`.
double bottomOf(const Eigen::Isometry3d& X, double size) {
  const Eigen::Matrix3d& R = X.linear();
  const double reach = size / 2 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
  return X.translation().z() - reach;
}

}  // namespace

std::string_view toString(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kOpen: return "open";
    case PredicateKind::kClosed: return "closed";
    case PredicateKind::kHolding: return "holding";
    case PredicateKind::kIn: return "in";
    case PredicateKind::kOn: return "on";
    case PredicateKind::kAt: return "at";
  }
  return "?";
}

std::string toString(const Predicate& p, const SceneObjects& o) {
  auto at = [](const auto& list, int i) { return i >= 0 && i < static_cast<int>(list.size()) ? list[static_cast<std::size_t>(i)].name : std::string("?"); };
  const std::string k(toString(p.kind));
  switch (p.kind) {
    case PredicateKind::kOpen:
    case PredicateKind::kClosed: return k + "(" + at(o.drawers, p.a) + ")";
    case PredicateKind::kHolding: return k + "(" + at(o.blocks, p.a) + ")";
    case PredicateKind::kIn: return k + "(" + at(o.blocks, p.a) + ", " + at(o.drawers, p.b) + ")";
    case PredicateKind::kOn: return k + "(" + at(o.blocks, p.a) + ", " + at(o.blocks, p.b) + ")";
    case PredicateKind::kAt: return k + "(" + at(o.blocks, p.a) + ", " + at(o.regions, p.b) + ")";
  }
  return k;
}

Predicate parsePredicate(std::string_view text, const SceneObjects& o) {
  const std::string t = trim(text);
  const auto open = t.find('(');
  if (open == std::string::npos || t.back() != ')')
    throw Error("'" + t + "': expected a predicate such as open(drawer) or in(block, drawer)");
  const std::string name = trim(std::string_view(t).substr(0, open));
  std::vector<std::string> args;
  std::string inner = t.substr(open + 1, t.size() - open - 2);
  std::size_t start = 0;
  for (;;) {
    const auto comma = inner.find(',', start);
    args.push_back(trim(std::string_view(inner).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  struct Signature {
    PredicateKind kind;
    const char* first;
    const char* second;
  };
  static const std::vector<std::pair<std::string, Signature>> kTable = {
      {"open", {PredicateKind::kOpen, "drawer", nullptr}},     {"closed", {PredicateKind::kClosed, "drawer", nullptr}},
      {"holding", {PredicateKind::kHolding, "block", nullptr}}, {"in", {PredicateKind::kIn, "block", "drawer"}},
      {"on", {PredicateKind::kOn, "block", "block"}},           {"at", {PredicateKind::kAt, "block", "region"}},
  };
  const auto it = std::find_if(kTable.begin(), kTable.end(), [&](const auto& e) { return e.first == name; });
  if (it == kTable.end())
    throw Error("'" + t + "': unknown predicate '" + name + "'; known: open, closed, holding, in, on, at");
  const Signature& sig = it->second;
  const std::size_t arity = sig.second ? 2 : 1;
  if (args.size() != arity || std::any_of(args.begin(), args.end(), [](const std::string& a) { return a.empty(); }))
    throw Error("'" + t + "': " + name + " takes " + (arity == 1 ? std::string("one ") + sig.first
                                                                 : std::string("a ") + sig.first + " and a " + sig.second));
  Predicate p;
  p.kind = sig.kind;
  p.a = lookup(o, args[0], sig.first, t);
  if (sig.second) p.b = lookup(o, args[1], sig.second, t);
  if (p.kind == PredicateKind::kOn && p.a == p.b) throw Error("'" + t + "': a block cannot be on itself");
  return p;
}

bool touching(const WorldState& s, int a, int b) {
  const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
  return std::binary_search(s.touching.begin(), s.touching.end(), key);
}

bool drawerOpen(const WorldState& s, const SceneConfig& c, int drawer) {
  return s.drawers[static_cast<std::size_t>(drawer)].opening >= c.stages.drawer_open;
}

bool drawerClosed(const WorldState& s, const SceneConfig& c, int drawer) {
  return s.drawers[static_cast<std::size_t>(drawer)].opening <= c.stages.drawer_closed;
}

double supportHeight(const WorldState& s, const SceneConfig& c, double x, double y, double z, int except) {
  // A surface counts if a block whose bottom is at z could rest on it: up to
  // support_tolerance above z (contacts sink a little).
  const double reach = z + c.stages.support_tolerance;
  double h = c.table.top_z;
  const DrawerConfig& d = c.drawer;
  for (const DrawerState& ds : s.drawers) {
    const Eigen::Vector3d v = ds.X_WDrawer.inverse() * Eigen::Vector3d(x, y, z);
    const double floor = ds.X_WDrawer.translation().z() - d.height / 2 + d.bottom;
    if (std::abs(v.x()) < d.depth / 2 - d.wall && std::abs(v.y()) < d.width / 2 - d.wall && floor <= reach)
      h = std::max(h, floor);
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    if (static_cast<int>(i) == except) continue;
    const double size = c.objects.blocks[i].size;
    const Eigen::Vector3d v = s.blocks[i].X_WB.inverse() * Eigen::Vector3d(x, y, s.blocks[i].X_WB.translation().z());
    const double top = s.blocks[i].X_WB.translation().z() + size / 2;
    if (std::abs(v.x()) < size / 2 && std::abs(v.y()) < size / 2 && top <= reach) h = std::max(h, top);
  }
  return h;
}

bool holding(const WorldState& s, const SceneConfig& c, const PartIds& p, int block) {
  const int part = p.blocks[static_cast<std::size_t>(block)];
  if (!touching(s, part, p.finger_left) || !touching(s, part, p.finger_right)) return false;
  const Eigen::Isometry3d& X = s.blocks[static_cast<std::size_t>(block)].X_WB;
  const Eigen::Vector3d centre = X.translation();
  const double bottom = bottomOf(X, c.objects.blocks[static_cast<std::size_t>(block)].size);
  const double base = c.stages.lift_from == "support" ? supportHeight(s, c, centre.x(), centre.y(), bottom, block)
                                                      : c.table.top_z;
  if (bottom < base + c.stages.lift_height) return false;
  // Between the fingers: the block centre sits near the tool point.
  return (centre - s.X_WT.translation()).norm() < 0.05;
}

bool blockIn(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int drawer) {
  if (fingerTouches(s, p, p.blocks[static_cast<std::size_t>(block)])) return false;
  const DrawerConfig& d = c.drawer;
  const BlockState& b = s.blocks[static_cast<std::size_t>(block)];
  const Eigen::Isometry3d X_DB = s.drawers[static_cast<std::size_t>(drawer)].X_WDrawer.inverse() * b.X_WB;
  const double half = c.objects.blocks[static_cast<std::size_t>(block)].size / 2;
  const double m = c.stages.inside_margin;
  const double floor_z = -d.height / 2 + d.bottom;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local(corner & 1 ? half : -half, corner & 2 ? half : -half, corner & 4 ? half : -half);
    const Eigen::Vector3d v = X_DB * local;
    if (std::abs(v.x()) > d.depth / 2 - d.wall - m) return false;
    if (std::abs(v.y()) > d.width / 2 - d.wall - m) return false;
    if (v.z() < floor_z - 0.005) return false;
    // Every corner below the wall tops (the rims): in the drawer, not on or above it.
    if (v.z() >= d.height / 2) return false;
  }
  // At rest: a block still falling, sliding or bouncing has not been put away yet.
  return atRest(b, c);
}

bool blockOn(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int below) {
  const int part = p.blocks[static_cast<std::size_t>(block)];
  if (!touching(s, part, p.blocks[static_cast<std::size_t>(below)]) || fingerTouches(s, p, part)) return false;
  const BlockState& b = s.blocks[static_cast<std::size_t>(block)];
  const BlockState& u = s.blocks[static_cast<std::size_t>(below)];
  const double below_size = c.objects.blocks[static_cast<std::size_t>(below)].size;
  const Eigen::Vector3d v = u.X_WB.inverse() * b.X_WB.translation();
  if (std::abs(v.x()) >= below_size / 2 || std::abs(v.y()) >= below_size / 2) return false;
  const double top = bottomOf(u.X_WB, below_size) + below_size;  // below's top face, level
  const double bottom = bottomOf(b.X_WB, c.objects.blocks[static_cast<std::size_t>(block)].size);
  return std::abs(bottom - top) <= c.stages.support_tolerance && atRest(b, c);
}

bool blockAt(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int region) {
  if (fingerTouches(s, p, p.blocks[static_cast<std::size_t>(block)])) return false;
  const BlockState& b = s.blocks[static_cast<std::size_t>(block)];
  const TableRegion& r = c.objects.regions[static_cast<std::size_t>(region)];
  const Eigen::Vector3d centre = b.X_WB.translation();
  if (centre.x() < r.x[0] || centre.x() > r.x[1] || centre.y() < r.y[0] || centre.y() > r.y[1]) return false;
  const double bottom = bottomOf(b.X_WB, c.objects.blocks[static_cast<std::size_t>(block)].size);
  return std::abs(bottom - c.table.top_z) <= c.stages.support_tolerance && atRest(b, c);
}

bool blockOffTable(const WorldState& s, const SceneConfig& c, int block) {
  return s.blocks[static_cast<std::size_t>(block)].X_WB.translation().z() < c.table.top_z - c.stages.off_table_drop;
}

bool anyBlockOffTable(const WorldState& s, const SceneConfig& c) {
  for (std::size_t i = 0; i < s.blocks.size(); ++i)
    if (blockOffTable(s, c, static_cast<int>(i))) return true;
  return false;
}

bool holds(const Predicate& p, const WorldState& s, const SceneConfig& c, const PartIds& ids) {
  switch (p.kind) {
    case PredicateKind::kOpen: return drawerOpen(s, c, p.a);
    case PredicateKind::kClosed: return drawerClosed(s, c, p.a);
    case PredicateKind::kHolding: return holding(s, c, ids, p.a);
    case PredicateKind::kIn: return blockIn(s, c, ids, p.a, p.b);
    case PredicateKind::kOn: return blockOn(s, c, ids, p.a, p.b);
    case PredicateKind::kAt: return blockAt(s, c, ids, p.a, p.b);
  }
  return false;
}

}  // namespace skillseq::world
