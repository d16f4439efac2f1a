#include "planning/collision_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "planning/kinematics.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/world.h"

namespace skillseq::planning {
namespace {

using world::JointType;
using world::Shape;

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const Shape& s, double pad) {
  switch (s.type) {
    case Shape::Type::kBox:
      return std::make_shared<fcl::Boxd>(s.size.x() + 2 * pad, s.size.y() + 2 * pad,
                                         s.size.z() + 2 * pad);
    case Shape::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x() + pad, s.size.y() + 2 * pad);
    case Shape::Type::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.size.x() + pad, s.size.y());
    case Shape::Type::kSphere:
      return std::make_shared<fcl::Sphered>(s.size.x() + pad);
  }
  SKILLSEQ_DEMAND(false);
  return nullptr;
}

std::unique_ptr<fcl::CollisionObjectd> makeObject(const Shape& s, double pad) {
  return std::make_unique<fcl::CollisionObjectd>(makeGeometry(s, pad));
}

// One collision primitive that moves with a robot link or the attached object.
// `env` is checked against the scene and the static robot body (padded);
// `self` against other moving primitives (unpadded; aliases env if padding is 0).
struct MovingPrim {
  int link{-1};  // robot link index, or -1 for the attached object
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()};  // in the link (or tool) frame
  Shape shape;   // unpadded
  std::unique_ptr<fcl::CollisionObjectd> env_owned, self_owned;
  fcl::CollisionObjectd* env{nullptr};
  fcl::CollisionObjectd* self{nullptr};
  // Pose of the last placement; FCL's objects get it only when a pair needs
  // the narrow phase (placement generation fcl_gen).
  mutable Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  mutable std::uint64_t fcl_gen{~std::uint64_t{0}};
};

struct StaticPrim {
  int link{-1};
  std::unique_ptr<fcl::CollisionObjectd> obj;
};

struct ScenePrim {
  int part{-1};
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  Shape shape;
  std::unique_ptr<fcl::CollisionObjectd> obj;
};

// A primitive pair checked on every query: a moving primitive against another
// moving primitive (unpadded) or against a static one (padded moving side).
struct PrimPair {
  int a{-1};          // index into moving_ (or attached_ if a_attached)
  int b{-1};          // index into moving_ or statics_
  bool a_attached{false};
  bool b_static{false};
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\n\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\n\r");
  return s.substr(first, last - first + 1);
}

// Link pairs that are not checked. Found by checking every other pair on
// 200 000 uniform joint samples (fingers uniform too), in % of samples:
//  - right_lower_shoulder vs right_lower_elbow (100 %) and right_lower_elbow vs
//    right_lower_forearm (100 %): the merged upper-arm and forearm tubes reach
//    into the next joint's cylinder. Their tube-vs-tube check goes with them;
//    with the joint cylinders removed the two tubes never met in 200 000 samples.
//  - right_upper_shoulder vs right_upper_elbow (73 %): the e0 cylinder's base
//    disc sits 4 mm from the s0 cylinder and cuts into it whenever s1 leaves 0.
//  - right_lower_elbow vs right_wrist (54 %, home included): the forearm tube
//    ends 14 mm before the w1 axis, so the wrist cylinder enters it for
//    |w1| > ~0.9 rad, well inside the real wrist's range.
//  - torso and pedestal vs the two shoulder links: the torso box is a guess that
//    meets the lower shoulder for s0 > 0.5 (workspace.md §1), so the static body
//    is an obstacle from the upper elbow outward only.
//  - right_upper_forearm vs right_lower_shoulder (26 %): the w0 joint cylinder
//    meets the end of the upper-arm tube for any e1 > 1.97 rad, whatever the
//    other joints, so checking it would give up e1 in (1.97, 2.618] that the
//    real elbow reaches (its limit is what stops the fold). The oracle's
//    pre-grasps near the body and the post-pull poses need e1 ~ 2.0-2.3.
const std::vector<std::pair<std::string, std::string>> kDefaultAllowed = {
    {"right_lower_shoulder", "right_lower_elbow"},
    {"right_lower_elbow", "right_lower_forearm"},
    {"right_upper_shoulder", "right_upper_elbow"},
    {"right_lower_elbow", "right_wrist"},
    {"right_upper_forearm", "right_lower_shoulder"},
    {"torso", "right_upper_shoulder"},
    {"torso", "right_lower_shoulder"},
    {"pedestal", "right_upper_shoulder"},
    {"pedestal", "right_lower_shoulder"},
};

// An AABB as six numbers: FCL's overlap test inlined, since it runs for every
// primitive pair on every check (through FCL's objects it was a tenth of a
// training run's time).
struct Box {
  double lo[3], hi[3];
};

// fcl::AABB::overlap: touching boxes overlap.
inline bool overlap(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] > b.hi[k] || a.hi[k] < b.lo[k]) return false;
  return true;
}

inline void grow(Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k) {
    a.lo[k] = std::min(a.lo[k], b.lo[k]);
    a.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
}

// Growth of every tight box [m]: far above FCL's GJK tolerance (1e-6), so a
// pair whose boxes are apart is apart for FCL's narrow phase too.
constexpr double kBoxMargin = 1e-5;

// The tight AABB of `s` padded by `pad` as makeGeometry() pads it, at pose X,
// grown by kBoxMargin. FCL's CollisionObject::computeAABB takes the cube
// around a rotated shape's bounding sphere, several times a limb cylinder's
// box, and let most pairs through to the narrow phase for nothing.
Box tightBox(const Shape& s, double pad, const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  Eigen::Vector3d e;
  switch (s.type) {
    case Shape::Type::kBox:
      e = R.cwiseAbs() * (0.5 * s.size + Eigen::Vector3d::Constant(pad));
      break;
    case Shape::Type::kCylinder: {  // axis along local z
      const double r = s.size.x() + pad, half = 0.5 * s.size.y() + pad;
      for (int k = 0; k < 3; ++k) {
        const double a = R(k, 2);
        e[k] = r * std::sqrt(std::max(0.0, 1.0 - a * a)) + half * std::abs(a);
      }
      break;
    }
    case Shape::Type::kCapsule: {
      const double r = s.size.x() + pad, half = 0.5 * s.size.y();
      for (int k = 0; k < 3; ++k) e[k] = r + half * std::abs(R(k, 2));
      break;
    }
    case Shape::Type::kSphere:
      e.setConstant(s.size.x() + pad);
      break;
  }
  e.array() += kBoxMargin;
  const Eigen::Vector3d c = X.translation();
  return Box{{c.x() - e.x(), c.y() - e.y(), c.z() - e.z()}, {c.x() + e.x(), c.y() + e.y(), c.z() + e.z()}};
}

// Collision of two objects; depth (if wanted) is the deepest contact.
bool collidePair(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b, double* depth) {
  fcl::CollisionRequestd request(depth ? 4 : 1, depth != nullptr);
  fcl::CollisionResultd result;
  if (fcl::collide(a, b, request, result) == 0) return false;
  if (depth) {
    *depth = 0.0;
    for (std::size_t i = 0; i < result.numContacts(); ++i)
      *depth = std::max(*depth, result.getContact(i).penetration_depth);
  }
  return true;
}

double signedDistance(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
  // GST_LIBCCD: GST_INDEP aborts on penetrating pairs in Debian's build (deps.md P4).
  fcl::DistanceRequestd request(false, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  return fcl::distance(a, b, request, result);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> defaultAllowedSelfPairs() { return kDefaultAllowed; }

std::vector<std::string> fingerLinks(const world::RobotModel& robot) {
  return {robot.link(robot.arm().finger_left).name, robot.link(robot.arm().finger_right).name};
}

void CollisionConfig::validate() const {
  requireThat(std::isfinite(padding) && padding >= 0.0 && padding <= 0.05, "collision.padding",
              padding, "must be in [0, 0.05] m");
  for (const auto& [a, b] : allowed_self_pairs) {
    requireThat(!a.empty() && !b.empty(), "collision.allowed_self_pairs", a + " " + b,
                "needs two link names per pair");
    requireThat(a != b, "collision.allowed_self_pairs", a + " " + b, "pairs a link with itself");
  }
}

CollisionConfig CollisionConfig::read(ConfigMap& map) { return read(map, CollisionConfig{}); }

CollisionConfig CollisionConfig::read(ConfigMap& map, const CollisionConfig& defaults) {
  CollisionConfig c = defaults;
  map.read("padding", c.padding, 0.0, 0.05);
  if (map.has("allowed_self_pairs")) {
    std::string text;
    map.read("allowed_self_pairs", text);
    c.allowed_self_pairs.clear();
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, ';')) {
      item = trim(item);
      if (item.empty()) continue;
      std::stringstream words(item);
      std::string a, b, extra;
      words >> a >> b;
      if (a.empty() || b.empty() || (words >> extra))
        map.fail("allowed_self_pairs",
                 "expected 'link_a link_b; link_c link_d; ...', got '" + item + "'");
      c.allowed_self_pairs.emplace_back(a, b);
    }
  }
  try {
    c.validate();
  } catch (const ConfigError& e) {
    map.fail("allowed_self_pairs", e.what());
  }
  return c;
}

struct CollisionModel::Impl {
  std::shared_ptr<const world::RobotModel> robot;
  CollisionConfig config;

  Kinematics kinematics;
  mutable std::vector<Eigen::Isometry3d> X_WL;  // link poses of the last query
  double finger_lower{0.0}, finger_upper{0.0};

  std::vector<int> body;         // rigid body (first link) of each link
  std::vector<bool> is_static;   // link fixed to the root
  std::vector<MovingPrim> moving;  // robot primitives, in the order they are queried
  std::vector<StaticPrim> statics;
  std::vector<PrimPair> robot_pairs;  // static-vs-moving first, then moving-vs-moving
  // robot_pairs by link pair (a moving link's primitives against a moving
  // link's or one static primitive), each pretested on the links' union boxes.
  struct PairGroup {
    int a{-1}, b{-1};  // link groups (b: static primitive index if b_static)
    bool b_static{false};
    std::vector<PrimPair> pairs;
  };
  std::vector<PairGroup> pair_groups;
  std::vector<int> group_of;           // per moving primitive: its link group
  std::size_t link_groups{0};
  mutable std::vector<Box> group_box;  // per link group, at the last placement
  std::set<std::pair<int, int>> checked_link_pairs;

  // Scene: the primitives checked (all but the attached part's), with their boxes.
  std::vector<ScenePrim> scene;
  std::vector<std::string> part_names;
  std::vector<const ScenePrim*> scene_active;
  std::vector<Box> scene_box;
  Box scene_union{};  // of scene_box (valid when scene_active is not empty)

  // Boxes of the moving (padded env objects) and attached primitives at the
  // last placement, and of the static ones.
  mutable std::vector<Box> moving_box, attached_box;
  std::vector<Box> static_box;

  // Attached object.
  int attached_part{-1};
  std::vector<MovingPrim> attached;  // X_LS = shape in the tool frame
  std::vector<PrimPair> attached_pairs;

  // Allowed contacts: flat table [(link or attached slot) * stride + part].
  std::vector<AllowedContact> allowed;
  std::vector<std::uint8_t> allowed_table;
  int allowed_stride{0};

  mutable std::uint64_t checks{0};
  mutable std::uint64_t place_gen{0};

  int attachedSlot() const { return static_cast<int>(robot->links().size()); }

  Impl(std::shared_ptr<const world::RobotModel> r, const CollisionConfig& c)
      : robot(std::move(r)), config(c), kinematics(robot) {
    config.validate();
    const auto& links = robot->links();
    const world::ArmChain& arm = robot->arm();
    const std::size_t n = links.size();
    X_WL.assign(n, Eigen::Isometry3d::Identity());
    body.assign(n, 0);
    is_static.assign(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      const world::Link& l = links[i];
      SKILLSEQ_DEMAND(l.parent < static_cast<int>(i));  // tree order
      const bool rigid = l.parent < 0 || l.joint_type == JointType::kFixed;
      body[i] = l.parent >= 0 && rigid ? body[static_cast<std::size_t>(l.parent)] : static_cast<int>(i);
      is_static[i] = l.parent < 0 || (rigid && is_static[static_cast<std::size_t>(l.parent)]);
    }
    const world::Link& fl = robot->link(arm.finger_left);
    finger_lower = fl.lower;
    finger_upper = fl.upper;

    // Allowed self pairs by link index.
    std::set<std::pair<int, int>> allowed_links;
    for (const auto& [a, b] : config.allowed_self_pairs) {
      const int ia = linkOrThrow(a), ib = linkOrThrow(b);
      allowed_links.insert(std::minmax(ia, ib));
    }

    // Primitives. Static ones are placed once; moving ones are queried
    // distal-first, as the hand and fingers are the likeliest to touch.
    const Vector7d zero = Vector7d::Zero();
    const std::vector<Eigen::Isometry3d> X0 = robot->linkPoses(zero, 0.0);
    for (std::size_t ri = n; ri-- > 0;) {
      const world::Link& l = links[ri];
      for (const Shape& s : l.collisions) {
        if (is_static[ri]) {
          StaticPrim p;
          p.link = static_cast<int>(ri);
          p.obj = makeObject(s, 0.0);
          p.obj->setTransform(X0[ri] * s.X_LS);
          p.obj->computeAABB();
          static_box.push_back(tightBox(s, 0.0, X0[ri] * s.X_LS));
          statics.push_back(std::move(p));
        } else {
          moving.push_back(makeMoving(static_cast<int>(ri), s, s.X_LS));
        }
      }
    }

    // Link pairs to check: not on one body, not adjacent, not allowed, not both static.
    auto parentBody = [&](int link) {
      const int b = body[static_cast<std::size_t>(link)];
      const int p = links[static_cast<std::size_t>(b)].parent;
      return p < 0 ? -1 : body[static_cast<std::size_t>(p)];
    };
    auto needsCheck = [&](int i, int j) {
      if (is_static[static_cast<std::size_t>(i)] && is_static[static_cast<std::size_t>(j)]) return false;
      const int bi = body[static_cast<std::size_t>(i)], bj = body[static_cast<std::size_t>(j)];
      if (bi == bj || parentBody(i) == bj || parentBody(j) == bi) return false;
      return allowed_links.count(std::minmax(i, j)) == 0;
    };
    for (std::size_t b = 0; b < statics.size(); ++b)
      for (std::size_t a = 0; a < moving.size(); ++a)
        if (needsCheck(moving[a].link, statics[b].link)) {
          robot_pairs.push_back({static_cast<int>(a), static_cast<int>(b), false, true});
          checked_link_pairs.insert(std::minmax(moving[a].link, statics[b].link));
        }
    for (std::size_t a = 0; a < moving.size(); ++a)
      for (std::size_t b = a + 1; b < moving.size(); ++b)
        if (moving[a].link != moving[b].link && needsCheck(moving[a].link, moving[b].link)) {
          robot_pairs.push_back({static_cast<int>(a), static_cast<int>(b), false, false});
          checked_link_pairs.insert(std::minmax(moving[a].link, moving[b].link));
        }
    groupPairs();
    rebuildAllowed();
  }

  void groupPairs() {
    std::map<int, int> group_of_link;
    for (const MovingPrim& p : moving) {
      const auto [it, fresh] = group_of_link.emplace(p.link, static_cast<int>(group_of_link.size()));
      group_of.push_back(it->second);
    }
    link_groups = group_of_link.size();
    std::map<std::pair<int, int>, std::size_t> index;  // (a, b or -1 - static) -> group, first-seen order
    for (const PrimPair& p : robot_pairs) {
      const int a = group_of[static_cast<std::size_t>(p.a)];
      const int b = p.b_static ? p.b : group_of[static_cast<std::size_t>(p.b)];
      const auto [it, fresh] = index.emplace(std::make_pair(a, p.b_static ? -1 - b : b), pair_groups.size());
      if (fresh) pair_groups.push_back(PairGroup{a, b, p.b_static, {}});
      pair_groups[it->second].pairs.push_back(p);
    }
  }

  int linkOrThrow(const std::string& name) const {
    for (std::size_t i = 0; i < robot->links().size(); ++i)
      if (robot->links()[i].name == name) return static_cast<int>(i);
    std::string known;
    for (const auto& l : robot->links()) known += (known.empty() ? "" : ", ") + l.name;
    throw ConfigError("collision.allowed_self_pairs: unknown link '" + name + "'; known: " + known);
  }

  MovingPrim makeMoving(int link, const Shape& s, const Eigen::Isometry3d& X_LS) const {
    MovingPrim p;
    p.link = link;
    p.X_LS = X_LS;
    p.shape = s;
    p.env_owned = makeObject(s, config.padding);
    p.env = p.env_owned.get();
    if (config.padding > 0.0) {
      p.self_owned = makeObject(s, 0.0);
      p.self = p.self_owned.get();
    } else {
      p.self = p.env;
    }
    return p;
  }

  // ---- allowed contacts ----

  void rebuildAllowed() {
    int max_part = static_cast<int>(part_names.size());
    for (const AllowedContact& a : allowed) max_part = std::max(max_part, a.part + 1);
    allowed_stride = max_part;
    allowed_table.assign(static_cast<std::size_t>((attachedSlot() + 1) * allowed_stride), 0);
    for (const AllowedContact& a : allowed) {
      for (const std::string& name : a.links) {
        const int slot = name == kAttachedName ? attachedSlot() : robot->linkIndex(name);
        allowed_table[static_cast<std::size_t>(slot * allowed_stride + a.part)] = 1;
      }
    }
  }

  bool isAllowed(int slot, int part) const {
    return part < allowed_stride &&
           allowed_table[static_cast<std::size_t>(slot * allowed_stride + part)] != 0;
  }

  // ---- scene ----

  void rebuildSceneIndex() {
    scene_active.clear();
    scene_box.clear();
    for (const ScenePrim& s : scene)
      if (s.part != attached_part) {
        scene_active.push_back(&s);
        scene_box.push_back(tightBox(s.shape, 0.0, s.X_WS));
        if (scene_box.size() == 1) scene_union = scene_box.back();
        grow(scene_union, scene_box.back());
      }
  }

  std::string partName(int part) const {
    if (part >= 0 && part < static_cast<int>(part_names.size()))
      return part_names[static_cast<std::size_t>(part)];
    return "part " + std::to_string(part);
  }

  std::string slotName(int link) const {
    return link < 0 ? std::string(kAttachedName) : robot->link(link).name;
  }

  // ---- kinematics and placement ----

  // Poses and tight (padded) boxes of every moving primitive; FCL's objects
  // are moved lazily by placed(), only for the pairs the boxes let through.
  void place(const Vector7d& q, double finger_q) const {
    kinematics.linkPoses(q, std::clamp(finger_q, finger_lower, finger_upper), X_WL);
    ++place_gen;
    moving_box.resize(moving.size());
    group_box.resize(link_groups);
    for (std::size_t i = 0; i < moving.size(); ++i) {
      const MovingPrim& p = moving[i];
      p.X_WS = X_WL[static_cast<std::size_t>(p.link)] * p.X_LS;
      moving_box[i] = tightBox(p.shape, config.padding, p.X_WS);
      Box& g = group_box[static_cast<std::size_t>(group_of[i])];
      if (i == 0 || group_of[i] != group_of[i - 1]) g = moving_box[i];  // a link's primitives are adjacent
      grow(g, moving_box[i]);
    }
    attached_box.resize(attached.size());
    if (!attached.empty()) {
      const Eigen::Isometry3d& X_WT = X_WL[static_cast<std::size_t>(robot->arm().tcp)];
      for (std::size_t i = 0; i < attached.size(); ++i) {
        const MovingPrim& p = attached[i];
        p.X_WS = X_WT * p.X_LS;
        attached_box[i] = tightBox(p.shape, config.padding, p.X_WS);
      }
    }
  }

  // The primitive's FCL objects at the last placement.
  const MovingPrim& placed(const MovingPrim& p) const {
    if (p.fcl_gen != place_gen) {
      p.env->setTransform(p.X_WS);
      if (p.self != p.env) p.self->setTransform(p.X_WS);
      p.fcl_gen = place_gen;
    }
    return p;
  }

  // ---- queries ----

  const fcl::CollisionObjectd* pairA(const PrimPair& p) const {
    const MovingPrim& a = placed(p.a_attached ? attached[static_cast<std::size_t>(p.a)]
                                              : moving[static_cast<std::size_t>(p.a)]);
    return p.b_static ? a.env : a.self;
  }
  const fcl::CollisionObjectd* pairB(const PrimPair& p) const {
    return p.b_static ? statics[static_cast<std::size_t>(p.b)].obj.get()
                      : placed(moving[static_cast<std::size_t>(p.b)]).self;
  }
  // The padded env box serves as the pretest for self pairs too (it contains
  // the unpadded self object).
  const Box& pairBoxA(const PrimPair& p) const {
    return p.a_attached ? attached_box[static_cast<std::size_t>(p.a)] : moving_box[static_cast<std::size_t>(p.a)];
  }
  const Box& pairBoxB(const PrimPair& p) const {
    return p.b_static ? static_box[static_cast<std::size_t>(p.b)] : moving_box[static_cast<std::size_t>(p.b)];
  }
  int pairLinkA(const PrimPair& p) const {
    return p.a_attached ? -1 : moving[static_cast<std::size_t>(p.a)].link;
  }
  int pairLinkB(const PrimPair& p) const {
    return p.b_static ? statics[static_cast<std::size_t>(p.b)].link
                      : moving[static_cast<std::size_t>(p.b)].link;
  }

  // Runs every check; stops at the first collision unless `report` is set.
  // The verdict is an OR over primitive pairs, so their order (distal links
  // first, the likeliest to touch) only decides how soon it stops.
  bool anyCollision(std::map<std::tuple<int, int>, double>* scene_hits,
                    std::map<std::tuple<int, int>, double>* robot_hits) const {
    bool hit = false;
    const auto against_scene = [&](const MovingPrim& p, const Box& box, int slot) {
      for (std::size_t s = 0; s < scene_active.size(); ++s) {
        const ScenePrim& sp = *scene_active[s];
        if (isAllowed(slot, sp.part) || !overlap(box, scene_box[s])) continue;
        double depth = 0.0;
        if (!collidePair(placed(p).env, sp.obj.get(), scene_hits ? &depth : nullptr)) continue;
        hit = true;
        if (!scene_hits) return true;
        double& best = (*scene_hits)[{p.link, sp.part}];
        best = std::max(best, depth);
      }
      return false;
    };
    if (!scene_active.empty()) {
      for (std::size_t i = 0; i < moving.size(); ++i)
        if (overlap(moving_box[i], scene_union) && against_scene(moving[i], moving_box[i], moving[i].link))
          return true;
      for (std::size_t i = 0; i < attached.size(); ++i)
        if (overlap(attached_box[i], scene_union) && against_scene(attached[i], attached_box[i], attachedSlot()))
          return true;
    }
    const auto against_robot = [&](const PrimPair& p) {
      if (!overlap(pairBoxA(p), pairBoxB(p))) return false;
      double depth = 0.0;
      if (!collidePair(pairA(p), pairB(p), robot_hits ? &depth : nullptr)) return false;
      hit = true;
      if (!robot_hits) return true;
      double& best = (*robot_hits)[{pairLinkA(p), pairLinkB(p)}];
      best = std::max(best, depth);
      return false;
    };
    for (const PairGroup& g : pair_groups) {
      const Box& b = g.b_static ? static_box[static_cast<std::size_t>(g.b)] : group_box[static_cast<std::size_t>(g.b)];
      if (!overlap(group_box[static_cast<std::size_t>(g.a)], b)) continue;
      for (const PrimPair& p : g.pairs)
        if (against_robot(p)) return true;
    }
    for (const PrimPair& p : attached_pairs)
      if (against_robot(p)) return true;
    return hit;
  }
};

CollisionModel::CollisionModel(std::shared_ptr<const world::RobotModel> robot,
                               const CollisionConfig& config)
    : impl_(std::make_unique<Impl>(std::move(robot), config)) {}
CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

void CollisionModel::syncScene(const world::World& world) {
  Impl& m = *impl_;
  m.part_names.clear();
  for (const world::Part& p : world.parts()) m.part_names.push_back(p.name);
  m.scene.clear();
  for (const world::SceneShape& s : world.sceneShapes()) {
    ScenePrim p;
    p.part = s.part;
    p.shape = s.shape;
    p.X_WS = s.shape.X_LS;
    p.obj = makeObject(s.shape, 0.0);
    p.obj->setTransform(p.X_WS);
    p.obj->computeAABB();
    m.scene.push_back(std::move(p));
  }
  for (ScenePrim& p : m.scene) p.obj->setUserData(&p);  // addresses are final now
  m.rebuildSceneIndex();
  m.rebuildAllowed();
}

void CollisionModel::attachObject(int part, const Eigen::Isometry3d& X_TO) {
  Impl& m = *impl_;
  const ScenePrim* first = nullptr;
  for (const ScenePrim& s : m.scene)
    if (s.part == part) {
      first = &s;
      break;
    }
  if (!first)
    throw Error("attachObject: part " + std::to_string(part) + " ('" + m.partName(part) +
                "') has no shapes in the synced scene; call syncScene first");
  const Eigen::Isometry3d X_OW = first->X_WS.inverse();
  m.attached.clear();
  m.attached_pairs.clear();
  for (const ScenePrim& s : m.scene)
    if (s.part == part) m.attached.push_back(m.makeMoving(-1, s.shape, X_TO * (X_OW * s.X_WS)));
  m.attached_part = part;
  const world::ArmChain& arm = m.robot->arm();
  for (std::size_t a = 0; a < m.attached.size(); ++a) {
    for (std::size_t b = 0; b < m.statics.size(); ++b)
      m.attached_pairs.push_back({static_cast<int>(a), static_cast<int>(b), true, true});
    for (std::size_t b = 0; b < m.moving.size(); ++b) {
      const int link = m.moving[b].link;
      if (link == arm.finger_left || link == arm.finger_right) continue;  // they hold it
      m.attached_pairs.push_back({static_cast<int>(a), static_cast<int>(b), true, false});
    }
  }
  m.rebuildSceneIndex();
}

void CollisionModel::detachObject() {
  Impl& m = *impl_;
  m.attached.clear();
  m.attached_pairs.clear();
  m.attached_part = -1;
  m.rebuildSceneIndex();
}

bool CollisionModel::hasAttachedObject() const { return impl_->attached_part >= 0; }

void CollisionModel::setAllowedContacts(std::vector<AllowedContact> allowed) {
  Impl& m = *impl_;
  for (const AllowedContact& a : allowed) {
    if (a.part < 0 || (!m.part_names.empty() && a.part >= static_cast<int>(m.part_names.size())))
      throw Error("setAllowedContacts: part index " + std::to_string(a.part) + " is not a world part");
    for (const std::string& name : a.links)
      if (name != kAttachedName) (void)m.robot->linkIndex(name);  // throws for unknown names
  }
  m.allowed = std::move(allowed);
  m.rebuildAllowed();
}

void CollisionModel::clearAllowedContacts() { setAllowedContacts({}); }

bool CollisionModel::isValid(const Vector7d& q, double finger_q) const {
  ++impl_->checks;
  impl_->place(q, finger_q);
  return !impl_->anyCollision(nullptr, nullptr);
}

CollisionReport CollisionModel::check(const Vector7d& q, double finger_q) const {
  const Impl& m = *impl_;
  ++m.checks;
  m.place(q, finger_q);
  std::map<std::tuple<int, int>, double> scene_hits, robot_hits;
  CollisionReport report;
  report.in_collision = m.anyCollision(&scene_hits, &robot_hits);
  for (const auto& [key, depth] : scene_hits) {
    const auto [link, part] = key;
    report.pairs.push_back({m.slotName(link), m.partName(part), part, depth});
  }
  for (const auto& [key, depth] : robot_hits) {
    const auto [a, b] = key;
    report.pairs.push_back({m.slotName(a), m.slotName(b), -1, depth});
  }
  std::sort(report.pairs.begin(), report.pairs.end(),
            [](const CollisionPair& x, const CollisionPair& y) {
              return std::tie(x.a, x.b) < std::tie(y.a, y.b);
            });
  return report;
}

double CollisionModel::clearance(const Vector7d& q, double finger_q, int part) const {
  const Impl& m = *impl_;
  m.place(q, finger_q);
  double best = std::numeric_limits<double>::infinity();
  auto against = [&](const MovingPrim& p, int slot) {
    for (const ScenePrim& s : m.scene) {
      if (s.part == m.attached_part || (part >= 0 && s.part != part)) continue;
      if (m.isAllowed(slot, s.part)) continue;
      best = std::min(best, signedDistance(p.env, s.obj.get()));
    }
  };
  for (const MovingPrim& p : m.moving) against(m.placed(p), p.link);
  for (const MovingPrim& p : m.attached) against(m.placed(p), m.attachedSlot());
  if (part < 0) {
    for (const auto* pairs : {&m.robot_pairs, &m.attached_pairs})
      for (const PrimPair& p : *pairs)
        if (p.b_static) best = std::min(best, signedDistance(m.pairA(p), m.pairB(p)));
  }
  return best;
}

std::uint64_t CollisionModel::checks() const { return impl_->checks; }
void CollisionModel::resetChecks() { impl_->checks = 0; }
const CollisionConfig& CollisionModel::config() const { return impl_->config; }
const world::RobotModel& CollisionModel::robot() const { return *impl_->robot; }

std::vector<std::pair<std::string, std::string>> CollisionModel::checkedSelfPairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : impl_->checked_link_pairs) {
    const std::string& na = impl_->robot->link(a).name;
    const std::string& nb = impl_->robot->link(b).name;
    out.emplace_back(std::min(na, nb), std::max(na, nb));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace skillseq::planning
