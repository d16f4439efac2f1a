// Field-by-field check of an episode file against the schema the viewer reads.
#include "bench/record/episode_schema.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "world/error.h"

namespace skillseq::bench {
namespace {

// A JSON value with the line it starts on (for messages). Object keys keep
// their first occurrence; a duplicate key is an error.
struct Value {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind{Kind::kNull};
  int line{1};
  bool boolean{false};
  double number{0.0};
  bool integral{false};  // written without fraction or exponent
  std::string text;      // strings; the literal for numbers
  std::vector<Value> items;
  std::vector<std::pair<std::string, Value>> members;

  const Value* find(const std::string& key) const {
    for (const auto& [k, v] : members)
      if (k == key) return &v;
    return nullptr;
  }
};

const char* kindName(Value::Kind k) {
  switch (k) {
    case Value::Kind::kNull: return "null";
    case Value::Kind::kBool: return "a boolean";
    case Value::Kind::kNumber: return "a number";
    case Value::Kind::kString: return "a string";
    case Value::Kind::kArray: return "an array";
    case Value::Kind::kObject: return "an object";
  }
  return "?";
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& origin) : s_(text), origin_(origin) {}

  Value parseDocument() {
    Value v = value(0);
    space();
    if (i_ != s_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(origin_ + ":" + std::to_string(line_) + ": malformed JSON: " + what);
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
  }
  bool literal(const char* word) {
    const std::size_t n = std::char_traits<char>::length(word);
    if (s_.compare(i_, n, word) != 0) return false;
    i_ += n;
    return true;
  }
  Value value(int depth) {
    if (depth > 64) fail("nested more than 64 deep");
    space();
    if (i_ >= s_.size()) fail("unexpected end of file");
    Value v;
    v.line = line_;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = Value::Kind::kObject;
      ++i_;
      space();
      if (i_ < s_.size() && s_[i_] == '}') {
        ++i_;
        return v;
      }
      std::set<std::string> seen;
      for (;;) {
        space();
        if (i_ >= s_.size() || s_[i_] != '"') fail("expected a quoted key");
        std::string key = string();
        if (!seen.insert(key).second) fail("duplicate key \"" + key + "\"");
        space();
        if (i_ >= s_.size() || s_[i_] != ':') fail("expected ':' after key \"" + key + "\"");
        ++i_;
        Value item = value(depth + 1);
        v.members.emplace_back(std::move(key), std::move(item));
        space();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == '}') {
          ++i_;
          return v;
        }
        fail("expected ',' or '}' in an object");
      }
    }
    if (c == '[') {
      v.kind = Value::Kind::kArray;
      ++i_;
      space();
      if (i_ < s_.size() && s_[i_] == ']') {
        ++i_;
        return v;
      }
      for (;;) {
        v.items.push_back(value(depth + 1));
        space();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == ']') {
          ++i_;
          return v;
        }
        fail("expected ',' or ']' in an array");
      }
    }
    if (c == '"') {
      v.kind = Value::Kind::kString;
      v.text = string();
      return v;
    }
    if (literal("true")) {
      v.kind = Value::Kind::kBool;
      v.boolean = true;
      return v;
    }
    if (literal("false")) {
      v.kind = Value::Kind::kBool;
      return v;
    }
    if (literal("null")) return v;
    if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i_;
      if (s_[i_] == '-') ++i_;
      bool digits = false, integral = true;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, digits = true;
      if (i_ < s_.size() && s_[i_] == '.') {
        integral = false;
        ++i_;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      }
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        integral = false;
        ++i_;
        if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      }
      if (!digits) fail("malformed number");
      v.kind = Value::Kind::kNumber;
      v.text = s_.substr(start, i_ - start);
      v.number = std::strtod(v.text.c_str(), nullptr);
      v.integral = integral;
      return v;
    }
    fail(std::string("unexpected character '") + c + "'");
  }
  std::string string() {
    ++i_;  // opening quote
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\n') fail("newline inside a string");
      if (c == '\\') {
        if (i_ >= s_.size()) break;
        const char e = s_[i_++];
        switch (e) {
          case '"': case '\\': case '/': out += e; break;
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'u':
            if (i_ + 4 > s_.size()) fail("short \\u escape");
            for (int k = 0; k < 4; ++k)
              if (!std::isxdigit(static_cast<unsigned char>(s_[i_ + static_cast<std::size_t>(k)]))) fail("bad \\u escape");
            out += '?';  // the validator never needs the code point
            i_ += 4;
            break;
          default: fail(std::string("bad escape '\\") + e + "'");
        }
        continue;
      }
      out += c;
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }

  const std::string& s_;
  const std::string& origin_;
  std::size_t i_{0};
  int line_{1};
};

// Schema checks; every failure names origin:line and the field's path.
class Checker {
 public:
  explicit Checker(const std::string& origin) : origin_(origin) {}

  [[noreturn]] void fail(const Value& v, const std::string& path, const std::string& what) const {
    throw Error(origin_ + ":" + std::to_string(v.line) + ": " + path + ": " + what);
  }
  static std::string got(const Value& v) {
    std::string g = kindName(v.kind);
    if (v.kind == Value::Kind::kString) g += " \"" + v.text.substr(0, 40) + "\"";
    if (v.kind == Value::Kind::kNumber) g += " " + v.text;
    return " (got " + g + ")";
  }
  const Value& field(const Value& obj, const std::string& path, const std::string& key) const {
    const Value* v = obj.find(key);
    if (!v) fail(obj, path.empty() ? key : path + "." + key, "required field is missing");
    return *v;
  }
  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

  const Value& object(const Value& v, const std::string& path) const {
    if (v.kind != Value::Kind::kObject) fail(v, path, std::string("expected an object") + got(v));
    return v;
  }
  const Value& array(const Value& v, const std::string& path, std::size_t min_size = 0) const {
    if (v.kind != Value::Kind::kArray) fail(v, path, std::string("expected an array") + got(v));
    if (v.items.size() < min_size) fail(v, path, "expected at least " + std::to_string(min_size) + " entries (got " + std::to_string(v.items.size()) + ")");
    return v;
  }
  const std::string& string(const Value& v, const std::string& path) const {
    if (v.kind != Value::Kind::kString) fail(v, path, std::string("expected a string") + got(v));
    return v.text;
  }
  double number(const Value& v, const std::string& path) const {
    if (v.kind != Value::Kind::kNumber) fail(v, path, std::string("expected a number") + got(v));
    if (!std::isfinite(v.number)) fail(v, path, "expected a finite number" + got(v));
    return v.number;
  }
  double number(const Value& v, const std::string& path, double lo, double hi) const {
    const double x = number(v, path);
    if (x < lo || x > hi) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "expected a number in [%g, %g]", lo, hi);
      fail(v, path, buf + got(v));
    }
    return x;
  }
  long long integer(const Value& v, const std::string& path, long long lo, long long hi) const {
    if (v.kind != Value::Kind::kNumber || !v.integral) fail(v, path, std::string("expected an integer") + got(v));
    const double x = v.number;
    if (!(x >= static_cast<double>(lo) && x <= static_cast<double>(hi)))
      fail(v, path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + got(v));
    return static_cast<long long>(x);
  }
  void choice(const Value& v, const std::string& path, const std::vector<std::string>& choices) const {
    const std::string& s = string(v, path);
    std::string known;
    for (const auto& c : choices) {
      if (c == s) return;
      known += (known.empty() ? "" : ", ") + c;
    }
    fail(v, path, "expected one of " + known + got(v));
  }
  void numbers(const Value& v, const std::string& path, std::size_t n) const {
    array(v, path);
    if (v.items.size() != n) fail(v, path, "expected " + std::to_string(n) + " numbers (got " + std::to_string(v.items.size()) + ")");
    for (std::size_t i = 0; i < n; ++i) number(v.items[i], path + "[" + std::to_string(i) + "]");
  }
  void pose(const Value& v, const std::string& path) const { numbers(v, path, 7); }

 private:
  const std::string& origin_;
};

constexpr long long kMaxInt = 1LL << 53;  // exactly representable in JSON readers

}  // namespace

void validateEpisode(const std::string& text, const std::string& origin) {
  const Value doc = Parser(text, origin).parseDocument();
  const Checker c(origin);
  c.object(doc, "(top level)");
  const Value& format = c.field(doc, "", "format");
  if (c.string(format, "format") != "skillseq-episode")
    c.fail(format, "format", "expected \"skillseq-episode\" (write one with `skillseq record`)" + Checker::got(format));
  c.integer(c.field(doc, "", "version"), "version", 2, 2);

  const Value& meta = c.object(c.field(doc, "", "meta"), "meta");
  if (const Value* v = meta.find("dt")) c.number(*v, "meta.dt", 1e-9, 10.0);
  if (const Value* v = meta.find("stride")) c.integer(*v, "meta.stride", 1, kMaxInt);
  if (const Value* v = meta.find("rate_hz")) c.number(*v, "meta.rate_hz", 0.0, 1e9);
  if (const Value* v = meta.find("steps")) c.integer(*v, "meta.steps", 0, kMaxInt);
  if (const Value* v = meta.find("sim_time")) c.number(*v, "meta.sim_time", 0.0, 1e12);
  if (const Value* v = meta.find("hash")) c.string(*v, "meta.hash");
  if (const Value* v = meta.find("floor_z")) c.number(*v, "meta.floor_z");
  long long stages = kMaxInt;  // the task's goal stages, when the file says
  if (const Value* v = meta.find("stages")) stages = c.integer(*v, "meta.stages", 0, kMaxInt);
  // Drawers and blocks: as many as the first frame lists (every frame must
  // agree; a first frame without the lists fails below, in frame order).
  long long n_drawers = kMaxInt, n_blocks = kMaxInt;
  if (const Value* frames = doc.find("frames"); frames && frames->kind == Value::Kind::kArray && !frames->items.empty())
    if (const Value& f0 = frames->items[0]; f0.kind == Value::Kind::kObject) {
      if (const Value* d = f0.find("drawers"); d && d->kind == Value::Kind::kArray)
        n_drawers = static_cast<long long>(d->items.size());
      if (const Value* b = f0.find("blocks"); b && b->kind == Value::Kind::kArray)
        n_blocks = static_cast<long long>(b->items.size());
    }

  const Value& robot = c.object(c.field(doc, "", "robot"), "robot");
  c.string(c.field(robot, "robot", "name"), "robot.name");
  const Value& link_names = c.array(c.field(robot, "robot", "links"), "robot.links");
  for (std::size_t i = 0; i < link_names.items.size(); ++i)
    c.string(link_names.items[i], "robot.links[" + std::to_string(i) + "]");
  const auto n_links = static_cast<long long>(link_names.items.size());

  const Value& geometry = c.array(c.field(doc, "", "geometry"), "geometry");
  for (std::size_t i = 0; i < geometry.items.size(); ++i) {
    const std::string p = "geometry[" + std::to_string(i) + "]";
    const Value& g = c.object(geometry.items[i], p);
    c.string(c.field(g, p, "name"), p + ".name");
    const Value& body = c.field(g, p, "body");
    c.choice(body, p + ".body", {"link", "world", "drawer", "block"});
    const Value& link = c.field(g, p, "link");
    if (body.text == "link") c.integer(link, p + ".link", 0, n_links - 1);
    else c.integer(link, p + ".link", -1, -1);
    const Value& index = c.field(g, p, "index");
    if (body.text == "drawer") c.integer(index, p + ".index", 0, n_drawers - 1);
    else if (body.text == "block") c.integer(index, p + ".index", 0, n_blocks - 1);
    else c.integer(index, p + ".index", -1, -1);
    const Value& rgba = c.field(g, p, "rgba");
    c.numbers(rgba, p + ".rgba", 4);
    for (std::size_t k = 0; k < 4; ++k) c.number(rgba.items[k], p + ".rgba[" + std::to_string(k) + "]", 0.0, 1.0);
    const Value& shapes = c.array(c.field(g, p, "shapes"), p + ".shapes");
    for (std::size_t j = 0; j < shapes.items.size(); ++j) {
      const std::string q = p + ".shapes[" + std::to_string(j) + "]";
      const Value& s = c.object(shapes.items[j], q);
      c.choice(c.field(s, q, "type"), q + ".type", {"box", "cylinder", "sphere", "capsule"});
      const Value& size = c.field(s, q, "size");
      c.numbers(size, q + ".size", 3);
      for (std::size_t k = 0; k < 3; ++k) c.number(size.items[k], q + ".size[" + std::to_string(k) + "]", 0.0, 1e6);
      c.pose(c.field(s, q, "pose"), q + ".pose");
    }
  }

  const Value& frames = c.array(c.field(doc, "", "frames"), "frames", 1);
  double last_t = -INFINITY;
  long long last_step = -1;
  for (std::size_t i = 0; i < frames.items.size(); ++i) {
    const std::string p = "frames[" + std::to_string(i) + "]";
    const Value& f = c.object(frames.items[i], p);
    const Value& t = c.field(f, p, "t");
    const double tv = c.number(t, p + ".t", 0.0, 1e12);
    const Value& step = c.field(f, p, "step");
    const long long sv = c.integer(step, p + ".step", 0, kMaxInt);
    if (sv <= last_step)
      c.fail(step, p + ".step", "frames out of order: step " + std::to_string(sv) + " after step " + std::to_string(last_step));
    if (tv < last_t) c.fail(t, p + ".t", "frames out of order: t " + t.text + " is before the previous frame's");
    last_t = tv;
    last_step = sv;
    const Value& links = c.array(c.field(f, p, "links"), p + ".links");
    if (static_cast<long long>(links.items.size()) != n_links)
      c.fail(links, p + ".links", "expected one pose per robot.links entry (" + std::to_string(n_links) + "), got " +
                                      std::to_string(links.items.size()));
    for (std::size_t j = 0; j < links.items.size(); ++j) c.pose(links.items[j], p + ".links[" + std::to_string(j) + "]");
    const auto poses = [&](const char* key, long long n) {
      const Value& list = c.array(c.field(f, p, key), p + "." + key);
      if (static_cast<long long>(list.items.size()) != n)
        c.fail(list, p + "." + key, "expected " + std::to_string(n) + " poses (as frames[0]), got " +
                                        std::to_string(list.items.size()));
      for (std::size_t j = 0; j < list.items.size(); ++j) c.pose(list.items[j], p + "." + key + "[" + std::to_string(j) + "]");
    };
    poses("drawers", n_drawers);
    poses("blocks", n_blocks);
    const Value& openings = c.field(f, p, "drawer_openings");
    c.numbers(openings, p + ".drawer_openings", static_cast<std::size_t>(n_drawers));
    c.number(c.field(f, p, "gripper_opening"), p + ".gripper_opening");
    c.integer(c.field(f, p, "stage"), p + ".stage", 0, stages);
  }

  const Value& skills = c.array(c.field(doc, "", "skills"), "skills");
  double last_end = -INFINITY;
  for (std::size_t i = 0; i < skills.items.size(); ++i) {
    const std::string p = "skills[" + std::to_string(i) + "]";
    const Value& k = c.object(skills.items[i], p);
    c.string(c.field(k, p, "name"), p + ".name");
    c.number(c.field(k, p, "x"), p + ".x");
    c.number(c.field(k, p, "y"), p + ".y");
    const Value& ts = c.field(k, p, "t_start");
    const double t0 = c.number(ts, p + ".t_start", 0.0, 1e12);
    const Value& te = c.field(k, p, "t_end");
    const double t1 = c.number(te, p + ".t_end", 0.0, 1e12);
    if (t1 < t0) c.fail(te, p + ".t_end", "ends before it starts (t_start " + ts.text + ")");
    if (t0 < last_end) c.fail(ts, p + ".t_start", "starts before the previous skill ends");
    last_end = t1;
    c.number(c.field(k, p, "reward"), p + ".reward");
    c.integer(c.field(k, p, "stage"), p + ".stage", 0, stages);
    c.string(c.field(k, p, "status"), p + ".status");
    c.string(c.field(k, p, "reason"), p + ".reason");
  }
}

}  // namespace skillseq::bench
