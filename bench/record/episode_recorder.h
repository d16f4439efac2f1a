// Records an episode of a world::World for the browser replay viewer: the
// scene geometry once, then link and body poses at a fixed rate of simulated
// time, plus skill segments. The JSON format is documented in docs/viewer.md
// ("Viewing episodes") and in episode_recorder.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "world/robot_model.h"

namespace skillseq::world {
class World;
}

namespace skillseq::bench {

/// One entry of the episode's geometry: the primitives of a robot link or of
/// an environment part, in the frame of the body that carries them.
struct EpisodeGeometry {
  std::string name;  ///< URDF link name, or "table", "cabinet", "drawer", "handle", "block".
  /// Frame the shapes are given in: "link" (frames[].links[link]), "world"
  /// (static), "drawer" (frames[].drawer) or "block" (frames[].block).
  std::string body;
  int link{-1};  ///< URDF link index for body "link", else -1.
  std::array<float, 4> rgba{0.6f, 0.6f, 0.6f, 1.0f};
  std::vector<world::Shape> shapes;  ///< shape.X_LS is the pose in the body frame.
};

/// One recorded instant.
struct EpisodeFrame {
  double t{0.0};        ///< Simulated time [s].
  std::uint64_t step{0};
  std::vector<Eigen::Isometry3d> links;  ///< World::linkPoses(), URDF link order.
  Eigen::Isometry3d X_WDrawer{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d X_WBlock{Eigen::Isometry3d::Identity()};
  double drawer_opening{0.0};   ///< [m]
  double gripper_opening{0.0};  ///< world::gripperOpening [m]
  int stage{0};                 ///< Highest task stage reached now, 0..4.
};

/// One skill (or pseudo-skill) segment of the timeline.
struct EpisodeSkill {
  std::string name;
  double x{0.0}, y{0.0};  ///< The skill's target on the table, world frame [m].
  double t_start{0.0}, t_end{0.0};  ///< Simulated time [s].
  double reward{0.0};
  int stage{0};         ///< Highest task stage reached at the end, 0..4.
  std::string status;   ///< e.g. "succeeded", "execution_failed"; "unfinished" if never ended.
  std::string reason;   ///< Why it failed; empty on success.
  bool open{true};
};

/// Highest task stage the flags show (0 none, 1 drawer open, ... 4 task done).
int stageReached(const world::World& world);

/// Records one episode of a world. Attach after World::reset and before
/// stepping (resetting while attached is not supported); the world must
/// outlive the recorder, or detach() first.
/// Recording only reads the world, so the simulation (and its state hash) is
/// the same with and without it.
class EpisodeRecorder {
 public:
  static constexpr double kDefaultRateHz = 30.0;

  /// `rate_hz` of simulated time, > 0; frames are every round(1 / rate / dt) steps.
  explicit EpisodeRecorder(double rate_hz = kDefaultRateHz);
  ~EpisodeRecorder();
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  /// Captures the geometry and the first frame, then records through the
  /// world's step observer (replacing any other observer).
  void attach(world::World& world);
  /// Records the current state as a last frame if it is not on the frame
  /// grid, and removes the observer. Safe to call twice.
  void detach();

  /// Provenance stored under "meta" (policy, scene, seed, ...); a later value
  /// for a key replaces the earlier one.
  void setMeta(const std::string& key, const std::string& value);
  void setMetaNumber(const std::string& key, double value);
  void setMetaInteger(const std::string& key, std::uint64_t value);

  /// Opens a skill segment at the current simulated time. @throws skillseq::Error
  /// if not attached or a segment is already open.
  void beginSkill(const std::string& name, double x, double y);
  /// Closes the open segment. @throws skillseq::Error if none is open.
  void endSkill(double reward, int stage, const std::string& status, const std::string& reason = "");

  /// The episode as JSON ("format": "skillseq-episode", "version": 1).
  std::string json() const;
  /// Writes json() to `path`. @throws skillseq::Error if it cannot be written.
  void write(const std::string& path) const;

  int stride() const { return stride_; }  ///< Physics steps between frames.
  const std::vector<EpisodeGeometry>& geometry() const { return geometry_; }
  const std::vector<EpisodeFrame>& frames() const { return frames_; }
  const std::vector<EpisodeSkill>& skills() const { return skills_; }

 private:
  void captureFrame(const world::World& world);
  void putMeta(const std::string& key, std::string encoded);

  double rate_hz_;
  int stride_{1};
  double dt_{0.0};
  world::World* world_{nullptr};
  std::uint64_t step_{0};        // world step counter, tracked from the observer calls
  std::uint64_t final_hash_{0};  // World::stateHash() at detach
  std::vector<std::string> link_names_;
  std::string robot_name_;
  std::vector<EpisodeGeometry> geometry_;
  std::vector<EpisodeFrame> frames_;
  std::vector<EpisodeSkill> skills_;
  std::vector<std::pair<std::string, std::string>> meta_;  // key, JSON-encoded value
};

}  // namespace skillseq::bench
