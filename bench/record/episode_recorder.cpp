// The episode recorder: world and robot state per frame, skill events, written as the viewer's JSON.
#include "bench/record/episode_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string_view>

#include "bench/record/json_writer.h"
#include "world/error.h"
#include "world/world.h"

// The episode file ("format": "skillseq-episode", "version": 2). Units m, s,
// rad; every pose is [x, y, z, qw, qx, qy, qz] in the world frame (Baxter's
// base frame, z up) unless the entry says otherwise.
//
//   meta      {policy, seed, scene, task, stages, dt, stride, rate_hz, steps,
//              sim_time, hash, floor_z, ...}: provenance and timing
//   robot     {name, links: [URDF link names]}: the order of frames[].links
//   geometry  [{name, body, link, index, rgba, shapes: [{type, size, pose}]}]
//             body "link": pose in frames[].links[link]; "world": static;
//             "drawer" / "block": pose relative to frames[].drawers[index] /
//             .blocks[index]. type box: size = full (x, y, z); cylinder /
//             capsule: (radius, length of the straight part along local z,
//             0); sphere: (r, 0, 0)
//   frames    [{t, step, links: [pose], drawers: [pose], blocks: [pose],
//              drawer_openings: [m], gripper_opening, stage}]
//   skills    [{name, x, y, t_start, t_end, reward, stage, status, reason}]

namespace skillseq::bench {

StageFunction stageOf(std::vector<std::vector<world::Predicate>> stages) {
  return [stages = std::move(stages)](const world::World& w) {
    const world::WorldState s = w.state();
    for (std::size_t k = stages.size(); k > 0; --k) {
      const std::vector<world::Predicate>& c = stages[k - 1];
      if (std::all_of(c.begin(), c.end(),
                      [&](const world::Predicate& p) { return world::holds(p, s, w.config(), w.partIds()); }))
        return static_cast<int>(k);
    }
    return 0;
  };
}
namespace {

// Fixed-point with trailing zeros stripped: 5 decimals is 10 µm, far below
// what a viewer shows, and keeps a 10 s episode around 0.5 MB.
void appendNumber(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string_view s(buf);
  if (s.find('.') != std::string_view::npos) {
    while (s.back() == '0') s.remove_suffix(1);
    if (s.back() == '.') s.remove_suffix(1);
  }
  if (s == "-0") s = "0";
  out += s;
}

std::string numberText(double v, int decimals) {
  std::string s;
  appendNumber(s, v, decimals);
  return s;
}

void appendString(std::string& out, std::string_view s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void appendPose(std::string& out, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  Eigen::Quaterniond r(X.rotation());
  r.normalize();
  if (r.w() < 0) r.coeffs() = -r.coeffs();  // one of the two equal quaternions, qw >= 0
  out += '[';
  const double v[7] = {p.x(), p.y(), p.z(), r.w(), r.x(), r.y(), r.z()};
  for (int i = 0; i < 7; ++i) {
    if (i) out += ',';
    appendNumber(out, v[i], 5);
  }
  out += ']';
}

void appendShape(std::string& out, const world::Shape& s) {
  const char* type = "box";
  switch (s.type) {
    case world::Shape::Type::kBox: type = "box"; break;
    case world::Shape::Type::kCylinder: type = "cylinder"; break;
    case world::Shape::Type::kSphere: type = "sphere"; break;
    case world::Shape::Type::kCapsule: type = "capsule"; break;
  }
  out += "{\"type\":";
  appendString(out, type);
  out += ",\"size\":[";
  for (int i = 0; i < 3; ++i) {
    if (i) out += ',';
    appendNumber(out, s.size[i], 5);
  }
  out += "],\"pose\":";
  appendPose(out, s.X_LS);
  out += '}';
}

// Viewer colours of the environment parts (the URDF gives the robot's).
std::array<float, 4> partColour(world::PartKind kind) {
  switch (kind) {
    case world::PartKind::kTable: return {0.56f, 0.42f, 0.28f, 1.0f};    // wood
    case world::PartKind::kCabinet: return {0.34f, 0.42f, 0.54f, 1.0f};  // slate blue
    case world::PartKind::kDrawer: return {0.80f, 0.64f, 0.42f, 1.0f};   // light wood
    case world::PartKind::kHandle: return {0.72f, 0.72f, 0.75f, 1.0f};   // brushed metal
    case world::PartKind::kBlock: return {0.12f, 0.72f, 0.28f, 1.0f};    // green
    default: return {0.6f, 0.6f, 0.6f, 1.0f};
  }
}

// The floor plane of world.cpp: the base frame is 0.93 m above the floor.
constexpr double kFloorZ = -0.93;

}  // namespace

EpisodeRecorder::EpisodeRecorder(double rate_hz) : rate_hz_(rate_hz) {
  requireThat(rate_hz > 0.0 && std::isfinite(rate_hz), "record.rate_hz", rate_hz, "must be > 0");
}

EpisodeRecorder::~EpisodeRecorder() {
  if (world_) world_->setStepObserver({});
}

void EpisodeRecorder::attach(world::World& world, StageFunction stage) {
  if (world_) throw Error("EpisodeRecorder::attach: already attached");
  world_ = &world;
  stage_ = std::move(stage);
  dt_ = world.config().physics.dt;
  stride_ = std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz_ * dt_))));
  const world::WorldState s = world.state();
  step_ = s.step;

  const world::RobotModel& robot = world.robot();
  robot_name_ = robot.name();
  link_names_.clear();
  geometry_.clear();
  frames_.clear();
  skills_.clear();
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const world::Link& link = robot.links()[i];
    link_names_.push_back(link.name);
    if (link.collisions.empty()) continue;
    geometry_.push_back({link.name, "link", static_cast<int>(i), -1, link.rgba, link.collisions});
  }
  // Environment parts, grouped by part in first-seen order; moving parts are
  // stored relative to their body so frames carry one pose per body.
  const std::size_t first_env = geometry_.size();
  for (const world::SceneShape& ss : world.sceneShapes()) {
    const world::Part& part = world.parts().at(static_cast<std::size_t>(ss.part));
    auto it = std::find_if(geometry_.begin() + static_cast<std::ptrdiff_t>(first_env), geometry_.end(),
                           [&](const EpisodeGeometry& g) { return g.name == part.name; });
    if (it == geometry_.end()) {
      EpisodeGeometry g;
      g.name = part.name;
      g.rgba = partColour(part.kind);
      switch (part.kind) {
        case world::PartKind::kDrawer:
        case world::PartKind::kHandle: g.body = "drawer"; g.index = part.object; break;
        case world::PartKind::kBlock: {
          g.body = "block";
          g.index = part.object;
          const auto& c = world.config().objects.blocks[static_cast<std::size_t>(part.object)].colour;
          g.rgba = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), 1.0f};
          break;
        }
        default: g.body = "world"; break;
      }
      geometry_.push_back(std::move(g));
      it = geometry_.end() - 1;
    }
    world::Shape shape = ss.shape;
    const std::size_t index = static_cast<std::size_t>(it->index);
    if (it->body == "drawer") shape.X_LS = s.drawers[index].X_WDrawer.inverse() * shape.X_LS;
    if (it->body == "block") shape.X_LS = s.blocks[index].X_WB.inverse() * shape.X_LS;
    it->shapes.push_back(shape);
  }

  captureFrame(world);
  world.setStepObserver([this](const world::World& w) {
    ++step_;
    if (step_ % static_cast<std::uint64_t>(stride_) == 0) captureFrame(w);
  });
}

void EpisodeRecorder::detach() {
  if (!world_) return;
  if (frames_.empty() || frames_.back().step != world_->state().step) captureFrame(*world_);
  final_hash_ = world_->stateHash();
  world_->setStepObserver({});
  world_ = nullptr;
}

void EpisodeRecorder::captureFrame(const world::World& w) {
  const world::WorldState s = w.state();
  EpisodeFrame f;
  f.t = s.time;
  f.step = s.step;
  f.links = w.linkPoses();
  for (const world::DrawerState& d : s.drawers) {
    f.drawers.push_back(d.X_WDrawer);
    f.drawer_openings.push_back(d.opening);
  }
  for (const world::BlockState& b : s.blocks) f.blocks.push_back(b.X_WB);
  f.gripper_opening = world::gripperOpening(s);
  f.stage = stage_ ? stage_(w) : 0;
  frames_.push_back(std::move(f));
}

void EpisodeRecorder::putMeta(const std::string& key, std::string encoded) {
  for (auto& [k, v] : meta_) {
    if (k == key) {
      v = std::move(encoded);
      return;
    }
  }
  meta_.emplace_back(key, std::move(encoded));
}

void EpisodeRecorder::setMeta(const std::string& key, const std::string& value) {
  std::string e;
  appendString(e, value);
  putMeta(key, std::move(e));
}

void EpisodeRecorder::setMetaNumber(const std::string& key, double value) {
  putMeta(key, Json(value).dump());
}

void EpisodeRecorder::setMetaInteger(const std::string& key, std::uint64_t value) {
  putMeta(key, std::to_string(value));
}

void EpisodeRecorder::beginSkill(const std::string& name, double x, double y) {
  if (!world_) throw Error("EpisodeRecorder::beginSkill('" + name + "'): not attached to a world");
  if (!skills_.empty() && skills_.back().open)
    throw Error("EpisodeRecorder::beginSkill('" + name + "'): skill '" + skills_.back().name +
                "' is still open");
  EpisodeSkill k;
  k.name = name;
  k.x = x;
  k.y = y;
  k.t_start = world_->state().time;
  k.t_end = k.t_start;
  k.status = "unfinished";
  skills_.push_back(std::move(k));
}

void EpisodeRecorder::endSkill(double reward, int stage, const std::string& status,
                               const std::string& reason) {
  if (skills_.empty() || !skills_.back().open)
    throw Error("EpisodeRecorder::endSkill: no skill is open");
  if (!world_) throw Error("EpisodeRecorder::endSkill: not attached to a world");
  EpisodeSkill& k = skills_.back();
  k.t_end = world_->state().time;
  k.reward = reward;
  k.stage = stage;
  k.status = status;
  k.reason = reason;
  k.open = false;
}

std::string EpisodeRecorder::json() const {
  std::string out;
  out.reserve(64 + frames_.size() * (link_names_.size() * 60 + 200));
  const double t_last = frames_.empty() ? 0.0 : frames_.back().t;

  out += "{\"format\":\"skillseq-episode\",\"version\":2,\n\"meta\":{";
  std::vector<std::pair<std::string, std::string>> meta = meta_;
  const auto add = [&](const std::string& key, std::string value) {
    if (std::none_of(meta.begin(), meta.end(), [&](const auto& kv) { return kv.first == key; }))
      meta.emplace_back(key, std::move(value));
  };
  add("dt", numberText(dt_, 6));
  add("stride", std::to_string(stride_));
  add("rate_hz", numberText(dt_ > 0 ? 1.0 / (stride_ * dt_) : 0.0, 4));
  add("steps", std::to_string(frames_.empty() ? 0 : frames_.back().step));
  add("sim_time", numberText(t_last, 4));
  add("hash", '"' + hex64(world_ ? world_->stateHash() : final_hash_) + '"');
  add("floor_z", numberText(kFloorZ, 4));
  for (std::size_t i = 0; i < meta.size(); ++i) {
    if (i) out += ',';
    appendString(out, meta[i].first);
    out += ':';
    out += meta[i].second;
  }
  out += "},\n\"robot\":{\"name\":";
  appendString(out, robot_name_);
  out += ",\"links\":[";
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    if (i) out += ',';
    appendString(out, link_names_[i]);
  }
  out += "]},\n\"geometry\":[";
  for (std::size_t i = 0; i < geometry_.size(); ++i) {
    const EpisodeGeometry& g = geometry_[i];
    out += i ? ",\n" : "\n";
    out += "{\"name\":";
    appendString(out, g.name);
    out += ",\"body\":";
    appendString(out, g.body);
    out += ",\"link\":" + std::to_string(g.link) + ",\"index\":" + std::to_string(g.index) + ",\"rgba\":[";
    for (int c = 0; c < 4; ++c) {
      if (c) out += ',';
      appendNumber(out, g.rgba[static_cast<std::size_t>(c)], 3);
    }
    out += "],\"shapes\":[";
    for (std::size_t j = 0; j < g.shapes.size(); ++j) {
      if (j) out += ',';
      appendShape(out, g.shapes[j]);
    }
    out += "]}";
  }
  out += "],\n\"frames\":[";
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const EpisodeFrame& f = frames_[i];
    out += i ? ",\n" : "\n";
    out += "{\"t\":";
    appendNumber(out, f.t, 4);
    out += ",\"step\":" + std::to_string(f.step) + ",\"links\":[";
    for (std::size_t j = 0; j < f.links.size(); ++j) {
      if (j) out += ',';
      appendPose(out, f.links[j]);
    }
    const auto poses = [&out](const char* key, const std::vector<Eigen::Isometry3d>& list) {
      out += ",\"";
      out += key;
      out += "\":[";
      for (std::size_t j = 0; j < list.size(); ++j) {
        if (j) out += ',';
        appendPose(out, list[j]);
      }
      out += ']';
    };
    out += ']';
    poses("drawers", f.drawers);
    poses("blocks", f.blocks);
    out += ",\"drawer_openings\":[";
    for (std::size_t j = 0; j < f.drawer_openings.size(); ++j) {
      if (j) out += ',';
      appendNumber(out, f.drawer_openings[j], 5);
    }
    out += "],\"gripper_opening\":";
    appendNumber(out, f.gripper_opening, 5);
    out += ",\"stage\":" + std::to_string(f.stage) + '}';
  }
  out += "],\n\"skills\":[";
  for (std::size_t i = 0; i < skills_.size(); ++i) {
    const EpisodeSkill& k = skills_[i];
    out += i ? ",\n" : "\n";
    out += "{\"name\":";
    appendString(out, k.name);
    out += ",\"x\":";
    appendNumber(out, k.x, 5);
    out += ",\"y\":";
    appendNumber(out, k.y, 5);
    out += ",\"t_start\":";
    appendNumber(out, k.t_start, 4);
    out += ",\"t_end\":";
    appendNumber(out, k.open ? t_last : k.t_end, 4);
    out += ",\"reward\":";
    appendNumber(out, k.reward, 6);
    out += ",\"stage\":" + std::to_string(k.stage) + ",\"status\":";
    appendString(out, k.status);
    out += ",\"reason\":";
    appendString(out, k.reason);
    out += '}';
  }
  out += "]}\n";
  return out;
}

void EpisodeRecorder::write(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw Error("cannot write episode file '" + path + "'");
  const std::string text = json();
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!f) throw Error("cannot write episode file '" + path + "'");
}

}  // namespace skillseq::bench
