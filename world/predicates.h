// The task's predicates over named objects (PDDL's and LIBERO's BDDL's style):
// open(d), closed(d), holding(b), in(b, d), on(b, b2), at(b, region). Each is
// a small pure function of a world state, the scene and the part indices.
#pragma once

#include <string>
#include <string_view>

#include "world/scene_config.h"
#include "world/world_state.h"

namespace skillseq::world {

enum class PredicateKind { kOpen, kClosed, kHolding, kIn, kOn, kAt };

/// A predicate applied to objects: `a` is the drawer of open and closed, the
/// block of the others; `b` the drawer of in, the block below of on, the
/// region of at (-1 for the one-argument predicates).
struct Predicate {
  PredicateKind kind{PredicateKind::kOpen};
  int a{-1};
  int b{-1};
  bool operator==(const Predicate&) const = default;
};

/// "open", "closed", "holding", "in", "on", "at".
std::string_view toString(PredicateKind kind);
/// "in(red, top_drawer)".
std::string toString(const Predicate& p, const SceneObjects& objects);
/// Parses "name(arg, ...)" over `objects`. @throws skillseq::Error naming an
/// unknown predicate or object, a wrong argument count, or an argument of the
/// wrong kind (the caller adds the file and line).
Predicate parsePredicate(std::string_view text, const SceneObjects& objects);

bool touching(const WorldState& s, int a, int b);
/// The drawer is opened at least stages.drawer_open.
bool drawerOpen(const WorldState& s, const SceneConfig& c, int drawer);
/// The drawer is opened at most stages.drawer_closed.
bool drawerClosed(const WorldState& s, const SceneConfig& c, int drawer);
/// The height a block at (x, y) with its bottom at `z` rests on: the highest
/// of the table top, the inner floor of a drawer whose inner walls hold (x, y)
/// and the top of a block (other than `except`) whose top face holds (x, y),
/// counting only surfaces at most stages.support_tolerance above z.
double supportHeight(const WorldState& s, const SceneConfig& c, double x, double y, double z, int except);
/// Both fingers touch the block, it sits between them (centre within 5 cm of
/// the tool point) and its lowest corner is stages.lift_height above the
/// table top (stages.lift_from table) or what it would rest on (support).
bool holding(const WorldState& s, const SceneConfig& c, const PartIds& p, int block);
/// Every corner inside the drawer's inner walls, above its floor and below its
/// rims, no finger touching, and at rest (speed < stages.rest_speed).
bool blockIn(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int drawer);
/// Resting on top of `below`: touching it, its centre over `below`'s top face,
/// its bottom within stages.support_tolerance of that face, no finger touching, at rest.
bool blockOn(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int below);
/// On the table with its centre inside the region: bottom within
/// stages.support_tolerance of the table top, no finger touching, at rest.
bool blockAt(const WorldState& s, const SceneConfig& c, const PartIds& p, int block, int region);
/// Unrecoverable: the block fell below the table top by stages.off_table_drop.
bool blockOffTable(const WorldState& s, const SceneConfig& c, int block);
/// Any block off the table.
bool anyBlockOffTable(const WorldState& s, const SceneConfig& c);

/// The predicate's value (dispatch over the functions above).
bool holds(const Predicate& p, const WorldState& s, const SceneConfig& c, const PartIds& ids);

}  // namespace skillseq::world
