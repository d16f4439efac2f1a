// The planner's collision model: FCL primitives for the robot's URDF shapes,
// positioned by forward kinematics, checked against a copy of the world's
// scene, against the static robot body (torso, pedestal) and against itself.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "world/robot_model.h"
#include "world/world_state.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::world {
class World;
}

namespace skillseq::planning {

using Vector7d = world::Vector7d;

/// Name that stands for the attached (held) object in AllowedContact::links
/// and in CollisionPair.
inline constexpr std::string_view kAttachedName = "attached";

/// Link pairs that overlap by construction at this URDF's primitive shapes, or
/// meet only through the guessed torso box (found by sampling; see the .cpp):
/// lower_shoulder–lower_elbow, lower_elbow–lower_forearm, upper_shoulder–
/// upper_elbow, lower_elbow–wrist, and torso/pedestal vs both shoulder links.
/// Because right_upper_forearm–right_lower_shoulder stays checked, postures
/// with e1 > 1.97 rad count as self-collisions (the real limit is 2.618).
std::vector<std::pair<std::string, std::string>> defaultAllowedSelfPairs();

/// Settings of CollisionModel. Field names are the config-file keys.
struct CollisionConfig {
  /// Inflation of the moving robot shapes and of the attached object in their
  /// checks against the scene and the static robot body [m]; in [0, 0.05].
  /// Cylinders grow by `padding` in radius and 2 `padding` in length, boxes by
  /// 2 `padding` per side, spheres and capsules in radius: a superset of the
  /// true `padding` offset surface. Self-collision uses the unpadded shapes, so
  /// the allowed pairs below do not depend on it.
  double padding{0.0};
  /// Link pairs (names, either order) never checked against each other, in
  /// addition to the always-skipped pairs: links on one rigid body and links
  /// joined by a single joint ("adjacent"). File key: one string, pairs
  /// separated by ';', names by whitespace, e.g. "torso right_lower_shoulder".
  std::vector<std::pair<std::string, std::string>> allowed_self_pairs{defaultAllowedSelfPairs()};

  /// @throws ConfigError naming the first bad field and its value.
  void validate() const;
  /// Reads the keys of `map` over `defaults` and validates. @throws ConfigError.
  static CollisionConfig read(ConfigMap& map, const CollisionConfig& defaults);
  static CollisionConfig read(ConfigMap& map);  ///< Over the built-in defaults.
};

/// Contact that is not a collision in the current motion phase: any of
/// `links` (robot link names, or kAttachedName) touching environment part
/// `part` (index into World::parts()), e.g. the fingers and the handle while
/// pulling, or the fingers and the block while grasping.
struct AllowedContact {
  std::vector<std::string> links;
  int part{-1};
};

/// The two finger link names, for AllowedContact::links.
std::vector<std::string> fingerLinks(const world::RobotModel& robot);

/// One colliding pair, by name: a robot link, kAttachedName, or a scene part.
struct CollisionPair {
  std::string a, b;    ///< a is always the moving side (robot link or attached object).
  int part{-1};        ///< World part index of b if b is a scene part, else -1.
  double depth{0.0};   ///< FCL's penetration depth estimate [m]; >= 0.
};

struct CollisionReport {
  bool in_collision{false};
  /// Every colliding pair (each pair once, deepest primitive contact), sorted by (a, b).
  std::vector<CollisionPair> pairs;
};

/// FCL collision checker for one robot arm and one scene snapshot.
///
/// What is checked, for joint values q and finger opening finger_q:
///   - every moving robot link (shoulder to fingers) and the attached object
///     against the synced scene (table, cabinet, drawer, handle, block),
///     except allowed contacts and the attached part's own scene copy;
///   - the static robot links (torso incl. head spheres, pedestal) against the
///     moving links not listed with them in allowed_self_pairs (by default the
///     upper elbow outward) and against the attached object;
///   - moving links against each other, except the same-body, adjacent and
///     allowed_self_pairs pairs; the attached object against every moving link
///     except the fingers.
/// Queries reuse internal buffers: not thread-safe, even for const calls; use
/// one CollisionModel per thread.
class CollisionModel {
 public:
  /// @throws ConfigError for an invalid config or a link name not in `robot`;
  /// skillseq::Error if `robot` is null.
  CollisionModel(std::shared_ptr<const world::RobotModel> robot, const CollisionConfig& config = {});
  ~CollisionModel();
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;

  /// Copies World::sceneShapes() at their current poses (replacing the previous
  /// scene) and rebuilds the broadphase tree. The attached object stays.
  void syncScene(const world::World& world);

  /// Attaches the scene part `part` (from the last sync) to the tool frame:
  /// X_TO is the pose of the part's first scene shape (the block's centre) in
  /// the tool (TCP) frame, e.g. state.X_WT.inverse() * state.X_WBlock. The
  /// part's scene copy is no longer checked. Replaces any attached object.
  /// @throws skillseq::Error if `part` has no shapes in the synced scene.
  void attachObject(int part, const Eigen::Isometry3d& X_TO);
  void detachObject();
  bool hasAttachedObject() const;

  /// Replaces the allowed contacts. @throws skillseq::Error for an unknown link name.
  void setAllowedContacts(std::vector<AllowedContact> allowed);
  void clearAllowedContacts();

  /// True if nothing collides. finger_q is each finger's joint value [m]
  /// (0 = closed), clamped to the finger joint range. Counts one check.
  bool isValid(const Vector7d& q, double finger_q) const;
  /// Every colliding pair, by name (slower than isValid). Counts one check.
  CollisionReport check(const Vector7d& q, double finger_q) const;
  /// Smallest signed distance from the moving robot links and the attached
  /// object to scene part `part` (all scene parts and the static robot links
  /// if part < 0), skipping allowed contacts [m]; negative when penetrating.
  /// +infinity if there is nothing to measure against. Not counted as a check.
  double clearance(const Vector7d& q, double finger_q, int part = -1) const;

  /// Number of isValid and check calls since construction or resetChecks().
  std::uint64_t checks() const;
  void resetChecks();

  const CollisionConfig& config() const;
  const world::RobotModel& robot() const;
  /// Robot link pairs that are checked (each pair's names in alphabetical
  /// order, pairs sorted), for diagnostics.
  std::vector<std::pair<std::string, std::string>> checkedSelfPairs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillseq::planning
