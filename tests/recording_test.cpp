// Episode recording (bench/record/episode_recorder): the written file's schema, its
// frame rate in simulated time, the geometry it stores, and that recording
// leaves the simulation unchanged; the schema check `skillseq viewer` runs
// (bench/record/episode_schema) on a recorded file, on broken copies of it and
// through the CLI.
#define BOOST_TEST_MODULE recording_test
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/record/episode_recorder.h"
#include "bench/record/episode_schema.h"
#include "bench/record/json_writer.h"
#include "bench/record/sweep_script.h"
#include "world/error.h"
#include "world/world.h"

namespace {

// The paper's stages in the world now (skills::defaultTaskDefinition's
// conjunctions, from world's predicates): 4 block in and drawer closed, 3 block
// in, 2 holding it, 1 drawer open, 0 none.
int stageReached(const skillseq::world::World& w) {
  namespace sw = skillseq::world;
  const sw::WorldState s = w.state();
  const sw::SceneConfig& c = w.config();
  const sw::PartIds& ids = w.partIds();
  const bool in = sw::blockIn(s, c, ids, 0, 0);
  if (in && sw::drawerClosed(s, c, 0)) return 4;
  if (in) return 3;
  if (sw::holding(s, c, ids, 0)) return 2;
  return sw::drawerOpen(s, c, 0) ? 1 : 0;
}

using skillseq::bench::EpisodeRecorder;
using skillseq::world::Vector7d;
using skillseq::world::World;

// A minimal JSON reader: enough to read back an episode file.
struct Value {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind{Kind::kNull};
  double number{0.0};
  bool boolean{false};
  std::string string;
  std::vector<Value> array;
  std::map<std::string, Value> object;

  bool has(const std::string& key) const { return kind == Kind::kObject && object.count(key) > 0; }
  const Value& operator[](const std::string& key) const {
    const auto it = object.find(key);
    if (kind != Kind::kObject || it == object.end()) throw std::runtime_error("missing key '" + key + "'");
    return it->second;
  }
  const Value& operator[](std::size_t i) const { return array.at(i); }
  std::size_t size() const { return kind == Kind::kArray ? array.size() : object.size(); }
};

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}
  Value parse() {
    Value v = value();
    ws();
    if (i_ != s_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  char peek() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    return s_[i_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  std::string str() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\\') {
        if (i_ >= s_.size()) fail("bad escape");
        c = s_[i_++];
        switch (c) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'u': {
            const unsigned code = std::stoul(s_.substr(i_, 4), nullptr, 16);
            i_ += 4;
            if (code < 0x80) out += static_cast<char>(code);
            else out += '?';  // not needed for episode files
            break;
          }
          default: out += c;
        }
      } else {
        out += c;
      }
    }
    expect('"');
    return out;
  }
  Value value() {
    Value v;
    const char c = peek();
    if (c == '{') {
      v.kind = Value::Kind::kObject;
      ++i_;
      if (peek() == '}') return ++i_, v;
      for (;;) {
        const std::string key = str();
        expect(':');
        if (v.object.count(key)) fail("duplicate key '" + key + "'");
        v.object[key] = value();
        if (peek() == ',') { ++i_; continue; }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.kind = Value::Kind::kArray;
      ++i_;
      if (peek() == ']') return ++i_, v;
      for (;;) {
        v.array.push_back(value());
        if (peek() == ',') { ++i_; continue; }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.kind = Value::Kind::kString;
      v.string = str();
      return v;
    }
    if (literal("true")) { v.kind = Value::Kind::kBool; v.boolean = true; return v; }
    if (literal("false")) { v.kind = Value::Kind::kBool; return v; }
    if (literal("null")) return v;
    std::size_t used = 0;
    v.kind = Value::Kind::kNumber;
    try {
      v.number = std::stod(s_.substr(i_, 40), &used);
    } catch (const std::exception&) {
      fail("bad value");
    }
    i_ += used;
    return v;
  }

  const std::string& s_;
  std::size_t i_{0};
};

Value readJson(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return Parser(s.str()).parse();
}

void checkPose(const Value& pose, const std::string& what) {
  BOOST_TEST_REQUIRE(pose.size() == 7u, what);
  double n2 = 0;
  for (int i = 3; i < 7; ++i) n2 += pose[i].number * pose[i].number;
  BOOST_TEST(std::abs(std::sqrt(n2) - 1.0) < 1e-4, what << ": |q| = " << std::sqrt(n2));
  for (int i = 0; i < 7; ++i) BOOST_TEST(std::isfinite(pose[i].number), what);
}

struct Fixture {
  Fixture() : config(skillseq::world::SceneConfig::load(skillseq::world::defaultScenePath())) {}

  // Runs the sweep of `skillseq sim` for `steps` steps from reset(seed); with
  // a recorder, each waypoint is a skill segment.
  std::uint64_t sweep(World& w, int steps, EpisodeRecorder* rec) const {
    const Vector7d start = w.state().q;
    const auto script = skillseq::bench::sweepScript(w);
    Vector7d q, qd;
    bool close = false;
    double seg_end = script.front().duration;
    std::size_t seg = 0;
    if (rec) rec->beginSkill("sweep 1", 0.5, -0.3);
    for (int i = 0; i < steps; ++i) {
      const double t = i * config.physics.dt;
      if (rec && seg + 1 < script.size() && t >= seg_end) {
        rec->endSkill(0.25 * static_cast<double>(seg), stageReached(w), "succeeded");
        ++seg;
        seg_end += script[seg].duration;
        rec->beginSkill("sweep " + std::to_string(seg + 1), 0.5 + 0.01 * seg, -0.3);
      }
      skillseq::bench::sweepTarget(script, start, t, q, qd, close);
      w.setArmTarget(q, qd);
      if (close) w.closeGripper(); else w.openGripper();
      w.step();
    }
    if (rec) rec->endSkill(1.0, stageReached(w), "execution_failed", "a \"quoted\" reason");
    return w.stateHash();
  }

  std::string tempPath(const std::string& name) const {
    return (std::filesystem::temp_directory_path() / ("skillseq_recording_test_" + name)).string();
  }

  skillseq::world::SceneConfig config;
};

}  // namespace

BOOST_FIXTURE_TEST_SUITE(recording, Fixture)

BOOST_AUTO_TEST_CASE(written_file_follows_the_schema) {
  const int kSteps = static_cast<int>(std::lround(4.0 / config.physics.dt));  // 4 s
  World w(config);
  w.reset(5);
  EpisodeRecorder rec;
  rec.setMeta("policy", "sim");
  rec.setMetaInteger("seed", 5);
  rec.attach(w);
  sweep(w, kSteps, &rec);
  rec.detach();
  const std::string path = tempPath("schema.json");
  rec.write(path);
  const Value ep = readJson(path);
  std::filesystem::remove(path);

  for (const char* key : {"format", "version", "meta", "robot", "geometry", "frames", "skills"})
    BOOST_TEST(ep.has(key), "top-level key " << key);
  BOOST_TEST(ep["format"].string == "skillseq-episode");
  BOOST_TEST(ep["version"].number == 2.0);
  const Value& meta = ep["meta"];
  for (const char* key : {"policy", "seed", "dt", "stride", "rate_hz", "steps", "sim_time", "hash", "floor_z"})
    BOOST_TEST(meta.has(key), "meta key " << key);
  BOOST_TEST(meta["policy"].string == "sim");
  BOOST_TEST(meta["seed"].number == 5.0);
  BOOST_TEST(meta["dt"].number == config.physics.dt);
  BOOST_TEST(meta["steps"].number == static_cast<double>(kSteps));
  BOOST_TEST(meta["hash"].string.size() == 16u);

  // Geometry: one entry per URDF link with collisions, one per environment part.
  const auto& links = w.robot().links();
  std::size_t links_with_collisions = 0;
  for (const auto& l : links) links_with_collisions += !l.collisions.empty();
  std::set<int> env_parts;
  for (const auto& s : w.sceneShapes()) env_parts.insert(s.part);
  BOOST_TEST(env_parts.size() == 5u);  // table, cabinet, drawer, handle, block
  const Value& geometry = ep["geometry"];
  BOOST_TEST(geometry.size() == links_with_collisions + env_parts.size());
  BOOST_TEST(ep["robot"]["links"].size() == links.size());
  std::map<std::string, std::string> body_of;
  for (const Value& g : geometry.array) {
    for (const char* key : {"name", "body", "link", "index", "rgba", "shapes"})
      BOOST_TEST(g.has(key), "geometry key " << key);
    const std::string& body = g["body"].string;
    BOOST_TEST(g["index"].number == (body == "drawer" || body == "block" ? 0.0 : -1.0), g["name"].string);
    body_of[g["name"].string] = g["body"].string;
    BOOST_TEST(g["rgba"].size() == 4u);
    BOOST_TEST(g["shapes"].size() > 0u, g["name"].string);
    if (g["body"].string == "link") {
      const auto link = static_cast<std::size_t>(g["link"].number);
      BOOST_TEST_REQUIRE(link < links.size());
      BOOST_TEST(links[link].name == g["name"].string);
      BOOST_TEST(g["shapes"].size() == links[link].collisions.size());
    }
    for (const Value& s : g["shapes"].array) {
      const std::string type = s["type"].string;
      BOOST_TEST((type == "box" || type == "cylinder" || type == "sphere" || type == "capsule"), type);
      BOOST_TEST(s["size"].size() == 3u);
      checkPose(s["pose"], g["name"].string + " shape");
    }
  }
  BOOST_TEST(body_of["table"] == "world");
  BOOST_TEST(body_of["cabinet"] == "world");
  BOOST_TEST(body_of["drawer"] == "drawer");
  BOOST_TEST(body_of["handle"] == "drawer");
  BOOST_TEST(body_of["block"] == "block");

  // Frames: every stride steps of simulated time (about 30 Hz), plus the last state.
  const Value& frames = ep["frames"];
  const double sim_time = kSteps * config.physics.dt;
  const int stride = static_cast<int>(std::lround(1.0 / (30.0 * config.physics.dt)));
  BOOST_TEST(meta["stride"].number == static_cast<double>(stride));
  BOOST_TEST(frames.size() == static_cast<std::size_t>(kSteps / stride + 1 + (kSteps % stride != 0)));
  // Rounding the stride moves the rate at most half a step off 30 Hz.
  BOOST_TEST(std::abs(meta["rate_hz"].number - 30.0) <= 30.0 * 0.5 / stride + 1e-3);
  double t_prev = -1.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Value& f = frames[i];
    for (const char* key : {"t", "step", "links", "drawers", "blocks", "drawer_openings", "gripper_opening", "stage"})
      BOOST_TEST(f.has(key), "frame key " << key);
    BOOST_TEST(f["t"].number > t_prev);
    if (i + 1 < frames.size()) {
      BOOST_TEST(f["step"].number == static_cast<double>(i * stride));
      BOOST_TEST(std::abs(f["t"].number - f["step"].number * config.physics.dt) < 1e-4);
    }
    t_prev = f["t"].number;
    BOOST_TEST_REQUIRE(f["links"].size() == links.size());
    for (const Value& pose : f["links"].array) checkPose(pose, "frame " + std::to_string(i) + " link");
    BOOST_TEST_REQUIRE(f["drawers"].size() == 1u);
    BOOST_TEST_REQUIRE(f["blocks"].size() == 1u);
    BOOST_TEST(f["drawer_openings"].size() == 1u);
    checkPose(f["drawers"][0], "drawer");
    checkPose(f["blocks"][0], "block");
  }
  BOOST_TEST(frames[0]["t"].number == 0.0);
  BOOST_TEST(std::abs(frames[frames.size() - 1]["t"].number - sim_time) < 1e-9);

  // Skills: ordered, within the frames' time range, all fields present.
  const Value& skills = ep["skills"];
  BOOST_TEST(skills.size() == 3u);  // waypoints 1..3 start within 4 s
  double end_prev = frames[0]["t"].number;
  for (const Value& k : skills.array) {
    for (const char* key : {"name", "x", "y", "t_start", "t_end", "reward", "stage", "status", "reason"})
      BOOST_TEST(k.has(key), "skill key " << key);
    BOOST_TEST(k["t_start"].number >= end_prev - 1e-9);
    BOOST_TEST(k["t_end"].number >= k["t_start"].number);
    BOOST_TEST(k["t_end"].number <= t_prev + 1e-9);
    end_prev = k["t_end"].number;
  }
  BOOST_TEST(skills[0]["name"].string == "sweep 1");
  BOOST_TEST(std::abs(skills[1]["t_start"].number - 1.5) <= config.physics.dt + 1e-9);
  BOOST_TEST(skills[0]["reward"].number == 0.0);
  BOOST_TEST(skills[1]["reward"].number == 0.25);
  BOOST_TEST(skills[2]["reason"].string == "a \"quoted\" reason");
  BOOST_TEST(skills[2]["status"].string == "execution_failed");
}

BOOST_AUTO_TEST_CASE(recording_leaves_the_simulation_unchanged) {
  World plain(config);
  plain.reset(11);
  const std::uint64_t h_plain = sweep(plain, 1500, nullptr);

  World recorded(config);
  recorded.reset(11);
  EpisodeRecorder rec;
  rec.attach(recorded);
  const std::uint64_t h_recorded = sweep(recorded, 1500, &rec);
  rec.detach();
  BOOST_TEST(h_recorded == h_plain);
  BOOST_TEST(rec.json().find(skillseq::bench::hex64(h_plain)) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(moving_parts_are_stored_relative_to_their_body) {
  World w(config);
  w.reset(2);
  EpisodeRecorder rec;
  rec.attach(w);
  w.applyForce(w.partIds().drawers[0].drawer, Eigen::Vector3d(-30, 0, 0));  // move the drawer a little
  w.step(300);
  rec.detach();
  // Body pose of the last frame times the stored shape pose = the world's shape pose now.
  const skillseq::bench::EpisodeFrame& last = rec.frames().back();
  std::map<std::string, std::vector<Eigen::Isometry3d>> stored;
  for (const auto& g : rec.geometry()) {
    for (const auto& s : g.shapes) {
      Eigen::Isometry3d X = s.X_LS;
      if (g.body == "drawer") X = last.drawers[0] * X;
      if (g.body == "block") X = last.blocks[0] * X;
      if (g.body == "link") X = last.links.at(static_cast<std::size_t>(g.link)) * X;
      stored[g.name].push_back(X);
    }
  }
  std::map<std::string, std::size_t> next;
  for (const auto& ss : w.sceneShapes()) {
    const std::string& name = w.parts().at(static_cast<std::size_t>(ss.part)).name;
    const Eigen::Isometry3d& X = stored.at(name).at(next[name]++);
    BOOST_TEST((X.translation() - ss.shape.X_LS.translation()).norm() < 1e-9, name);
    BOOST_TEST((X.linear() - ss.shape.X_LS.linear()).norm() < 1e-9, name);
  }
  // Link poses of the last frame are the world's.
  const auto poses = w.linkPoses();
  for (std::size_t i = 0; i < poses.size(); ++i)
    BOOST_TEST((last.links[i].matrix() - poses[i].matrix()).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(skill_segments_must_nest_properly) {
  World w(config);
  w.reset(1);
  EpisodeRecorder rec;
  BOOST_CHECK_THROW(rec.beginSkill("pull", 0.5, -0.5), skillseq::Error);  // not attached
  rec.attach(w);
  BOOST_CHECK_THROW(rec.endSkill(0.0, 0, "succeeded"), skillseq::Error);  // none open
  rec.beginSkill("pull", 0.5, -0.5);
  BOOST_CHECK_THROW(rec.beginSkill("grasp", 0.5, -0.1), skillseq::Error);  // still open
  w.step(static_cast<int>(std::lround(0.08 / config.physics.dt)));
  rec.detach();
  // An open segment is written as unfinished, ending at the last frame.
  const std::string json = rec.json();
  BOOST_TEST(json.find("\"status\":\"unfinished\"") != std::string::npos);
  BOOST_TEST(json.find("\"t_end\":0.08") != std::string::npos);
  BOOST_CHECK_THROW(EpisodeRecorder(0.0), skillseq::Error);
}

// `skillseq viewer` used to check only that the first 256 bytes said
// "format":"skillseq-episode"; a file with {"t":"x"} frames became a page
// that failed in the browser. It now validates the whole schema first.
BOOST_AUTO_TEST_CASE(viewer_schema_accepts_recordings_and_names_the_first_bad_field) {
  World w(config);
  w.reset(3);
  EpisodeRecorder rec;
  rec.setMeta("policy", "sim");
  rec.setMetaInteger("stages", 4);  // frames[].stage and skills[].stage in [0, 4]
  rec.attach(w);
  sweep(w, static_cast<int>(std::lround(1.0 / config.physics.dt)), &rec);
  rec.detach();
  const std::string good = rec.json();
  BOOST_CHECK_NO_THROW(skillseq::bench::validateEpisode(good, "good.json"));

  const auto message = [](const std::string& text) -> std::string {
    try {
      skillseq::bench::validateEpisode(text, "ep.json");
    } catch (const skillseq::Error& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, from);
    return s.replace(at, from.size(), to);
  };
  const struct {
    std::string text;
    const char* expect;
  } cases[] = {
      {R"({"format":"skillseq-episode","version":2,"frames":[{"t":"x"}]})", "ep.json:1: meta: required field is missing"},
      {R"({"format":"skillseq-episode","version":2,"meta":{},"robot":{"name":"r","links":[]},"geometry":[],)"
       R"("frames":[{"t":"x"}],"skills":[]})",
       "ep.json:1: frames[0].t: expected a number (got a string \"x\")"},
      {R"({"format":"other","version":1})", "format: expected \"skillseq-episode\""},
      {R"({"format":"skillseq-episode","version":1})", "version: expected an integer in [2, 2] (got a number 1)"},
      {"[1, 2]", "(top level): expected an object"},
      {"{\"format\":\"skillseq-episode\",\n\"version\":2,", "ep.json:2: malformed JSON"},
      {R"({"format":"skillseq-episode","format":"x"})", "duplicate key"},
      {replaced("\"stage\":0}", "\"stage\":7}"), "frames[0].stage: expected an integer in [0, 4]"},
      {replaced(",\"drawer_openings\":", ",\"drawer_openin\":"), "frames[0].drawer_openings: required field is missing"},
      {replaced("\"blocks\":[[", "\"blocks\":[[0,0,0,1,0,0,0],["), "frames[1].blocks: expected 2 poses (as frames[0]), got 1"},
      {replaced("\"body\":\"block\",\"link\":-1,\"index\":0", "\"body\":\"block\",\"link\":-1,\"index\":1"),
       "index: expected an integer in [0, 0]"},
      {replaced("\"step\":0,", "\"step\":0.5,"), "frames[0].step: expected an integer"},
      {replaced("\"body\":\"link\"", "\"body\":\"limb\""), "geometry[0].body: expected one of link, world, drawer, block"},
      {replaced("\"type\":", "\"kind\":"), "geometry[0].shapes[0].type: required field is missing"},
      {replaced("\"t_start\":0,", "\"t_start\":true,"), "skills[0].t_start: expected a number (got a boolean)"},
      {replaced("\"drawers\":[[", "\"drawers\":[[1,"), "frames[0].drawers[0]: expected 7 numbers (got 8)"},
  };
  for (const auto& c : cases) {
    const std::string m = message(c.text);
    BOOST_TEST(m.find(c.expect) != std::string::npos, "expected '" << c.expect << "' in: " << m);
  }
  // Frame order: the second frame's step moved before the first's.
  {
    std::string s = good;
    const auto second_frame = s.find("\n{\"t\":", s.find("\"frames\":[") + 12);
    BOOST_REQUIRE(second_frame != std::string::npos);
    const auto at = s.find("\"step\":", second_frame);
    const auto end = s.find(',', at);
    s.replace(at, end - at, "\"step\":0");
    const std::string m = message(s);
    BOOST_TEST(m.find("frames[1].step: frames out of order") != std::string::npos, m);
  }

#ifdef SKILLSEQ_CLI
  // Through the CLI: exit 2, the message on stderr, no page written.
  const std::string dir = tempPath("viewer_cli");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/bad.json") << R"({"format":"skillseq-episode","version":2,"frames":[{"t":"x"}]})";
  const int rc = std::system((std::string(SKILLSEQ_CLI) + " viewer " + dir + "/bad.json --out " + dir +
                              "/bad.html > " + dir + "/log 2>&1").c_str());
  BOOST_TEST(WIFEXITED(rc));
  BOOST_TEST(WEXITSTATUS(rc) == 2);
  std::ifstream log(dir + "/log");
  std::stringstream text;
  text << log.rdbuf();
  BOOST_TEST(text.str().find("bad.json:1: meta: required field is missing") != std::string::npos, text.str());
  BOOST_TEST(!std::filesystem::exists(dir + "/bad.html"));
#endif
}

BOOST_AUTO_TEST_SUITE_END()
