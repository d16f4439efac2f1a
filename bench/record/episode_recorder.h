// Records an episode of a world::World for the browser replay viewer: the
// scene geometry once, then link and body poses at a fixed rate of simulated
// time, plus skill segments. The JSON format is documented in docs/viewer.md
// ("Viewing episodes") and in episode_recorder.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "world/predicates.h"
#include "world/robot_model.h"

namespace skillseq::world {
class World;
}

namespace skillseq::bench {

/// One entry of the episode's geometry: the primitives of a robot link or of
/// an environment part, in the frame of the body that carries them.
struct EpisodeGeometry {
  std::string name;  ///< URDF link name, or the part's name (world::Part::name).
  /// Frame the shapes are given in: "link" (frames[].links[link]), "world"
  /// (static), "drawer" (frames[].drawers[index]) or "block" (frames[].blocks[index]).
  std::string body;
  int link{-1};   ///< URDF link index for body "link", else -1.
  int index{-1};  ///< The drawer or block for body "drawer" or "block", else -1.
  std::array<float, 4> rgba{0.6f, 0.6f, 0.6f, 1.0f};
  std::vector<world::Shape> shapes;  ///< shape.X_LS is the pose in the body frame.
};

/// One recorded instant.
struct EpisodeFrame {
  double t{0.0};        ///< Simulated time [s].
  std::uint64_t step{0};
  std::vector<Eigen::Isometry3d> links;  ///< World::linkPoses(), URDF link order.
  std::vector<Eigen::Isometry3d> drawers;  ///< Drawer box centres, drawer order.
  std::vector<Eigen::Isometry3d> blocks;   ///< Block centres, block order.
  std::vector<double> drawer_openings;     ///< [m], drawer order.
  double gripper_opening{0.0};  ///< world::gripperOpening [m]
  int stage{0};                 ///< Highest task stage whose conjunction holds now (0: none).
};

/// One skill (or pseudo-skill) segment of the timeline.
struct EpisodeSkill {
  std::string name;
  double x{0.0}, y{0.0};  ///< The skill's target on the table, world frame [m].
  double t_start{0.0}, t_end{0.0};  ///< Simulated time [s].
  double reward{0.0};
  int stage{0};         ///< Highest task stage reached at the end (0: none).
  std::string status;   ///< e.g. "succeeded", "execution_failed"; "unfinished" if never ended.
  std::string reason;   ///< Why it failed; empty on success.
  bool open{true};
};

/// The stage a frame shows, from the world (the task's goal, world::holds).
using StageFunction = std::function<int(const world::World&)>;

/// The highest goal stage whose conjunction (a list of predicates) holds in
/// the world now, 0 if none.
StageFunction stageOf(std::vector<std::vector<world::Predicate>> stages);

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
  /// world's step observer (replacing any other observer); `stage` gives each
  /// frame's stage (0 for every frame if empty).
  void attach(world::World& world, StageFunction stage = {});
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

  /// The episode as JSON ("format": "skillseq-episode", "version": 2).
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
  StageFunction stage_;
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
