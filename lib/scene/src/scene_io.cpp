#include "formbench/scene/scene_io.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/yaml_reader.hpp"

namespace formbench {
namespace {

struct Located {
  SourceLocation where;
  std::string field;
};

/// A list of [x, y] points, every element checked and located.
std::vector<Vec2> read_points(YamlReader& r, const std::string& key, std::vector<Located>* where) {
  YAML::Node n = r.raw(key);
  if (!n.IsDefined() || n.IsNull()) r.fail(key, "missing required list of [x, y] points");
  if (!n.IsSequence()) r.fail(key, "expected a list of [x, y] points");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string field = r.path(key) + "[" + std::to_string(i) + "]";
    const SourceLocation loc = source_location(r.file(), e.Mark());
    if (!e.IsSequence() || e.size() != 2) throw InputError(loc, field, "expected a point [x, y]");
    Vec2 p;
    for (int k = 0; k < 2; ++k) {
      double v = 0;
      try {
        v = e[k].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(source_location(r.file(), e[k].Mark()), field, "expected a number, got '" +
                         (e[k].IsScalar() ? e[k].Scalar() : std::string("a non-scalar")) + "'");
      }
      if (!std::isfinite(v)) throw InputError(loc, field, "must be finite");
      p[k] = v;
    }
    out.push_back(p);
    if (where) where->push_back({loc, field});
  }
  return out;
}

Pose read_pose(YamlReader parent_child, Located* where) {
  const std::vector<double> v = parent_child.numbers("pose", 3);
  if (where) *where = {parent_child.location("pose"), parent_child.path("pose")};
  parent_child.finish();
  return Pose(v[0], v[1], v[2]);
}

/// Shortest text that parses back to exactly v.
std::string fmt(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// Where each robot and entity was read, for the validation errors after reading.
struct SceneLocations {
  Located arena, leader;
  std::vector<Located> agents, threats, obstacles, waypoints;

  std::vector<Located>* list(const std::string& key) {
    if (key == "agents") return &agents;
    if (key == "threats") return &threats;
    if (key == "obstacles") return &obstacles;
    if (key == "waypoints") return &waypoints;
    return nullptr;
  }
};

/// Reads Scene::serialize's fields from a scene file: every key required unless optional_field,
/// each robot's and entity's location kept in `at`.
class SceneReader {
 public:
  SceneReader(YamlReader& reader, SceneLocations& at) : r_(reader), at_(at) {}

  void field(const char* key, std::string& v) { v = r_.string(key); }
  void optional_field(const char* key, std::string& v) { v = r_.string(key, v); }
  void field(const char* key, double& v) { v = r_.number(key); }
  void field(const char* key, Arena& v) {
    YamlReader child = r_.child(key);
    at_.arena = {r_.location(key), key};
    SceneReader sub(child, at_);
    v.serialize(sub);
    child.finish();
  }
  /// The one single pose of a scene is the leader's.
  void field(const char* key, Pose& v) { v = read_pose(r_.child(key), &at_.leader); }
  void field(const char* key, std::vector<Pose>& v) {
    for (YamlReader& item : r_.children(key)) {
      Located at;
      v.push_back(read_pose(item, &at));
      at_.list(key)->push_back(at);
    }
  }
  void field(const char* key, std::vector<Vec2>& v) { v = read_points(r_, key, at_.list(key)); }
  void optional_field(const char* key, nlohmann::json& v) {
    YAML::Node g = r_.raw(key);  // read even when absent, so errors list it among the known keys
    if (!r_.has(key)) return;
    if (!g.IsMap()) r_.fail(key, "expected a map");
    v = yaml_to_json(g);
  }

 private:
  YamlReader& r_;
  SceneLocations& at_;
};

/// Writes Scene::serialize's fields as scene-file YAML: one key a line, sections and poses in
/// flow style, lists of robots and points one element a line, numbers at full precision.
class SceneWriter {
 public:
  explicit SceneWriter(std::ostringstream& out) : os_(out) {}

  void field(const char* key, const std::string& v) {
    YAML::Emitter e;
    e << YAML::DoubleQuoted << v;
    os_ << key << ": " << e.c_str() << "\n";
  }
  void optional_field(const char* key, const std::string& v) { field(key, v); }
  void field(const char* key, Arena v) {
    FlowWriter flow;
    v.serialize(flow);
    os_ << key << ": {" << flow.text << "}\n";
  }
  void field(const char* key, const Pose& v) { os_ << key << ": " << pose(v) << "\n"; }
  void field(const char* key, const std::vector<Pose>& v) {
    os_ << key << ":";
    for (const Pose& p : v) os_ << "\n  - " << pose(p);
    os_ << "\n";
  }
  void field(const char* key, const std::vector<Vec2>& v) {
    os_ << key << ":";
    if (v.empty()) os_ << " []";
    for (const Vec2& p : v) os_ << "\n  - [" << fmt(p.x()) << ", " << fmt(p.y()) << "]";
    os_ << "\n";
  }
  /// Absent (null) is left out.
  void optional_field(const char* key, const nlohmann::json& v) {
    if (!v.is_null()) os_ << key << ": " << v.dump() << "\n";
  }

 private:
  /// A section's numbers as `k: v, k: v`.
  struct FlowWriter {
    std::string text;
    void field(const char* key, double v) {
      text += (text.empty() ? "" : ", ") + std::string(key) + ": " + fmt(v);
    }
  };
  static std::string pose(const Pose& p) {
    return "{pose: [" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + "]}";
  }

  std::ostringstream& os_;
};

}  // namespace

namespace {
void validate_with_locations(const Scene& s, const Located& leader_at,
                             const std::vector<Located>& agents_at,
                             const std::vector<Located>& threats_at,
                             const std::vector<Located>& obstacles_at,
                             const std::vector<Located>& waypoints_at, const Located& arena_at) {
  const Arena& a = s.arena;
  if (!(a.x_min < a.x_max) || !(a.y_min < a.y_max))
    throw InputError(arena_at.where, arena_at.field, "needs x_min < x_max and y_min < y_max");
  if (s.agents.empty())
    throw InputError(arena_at.where, "agents", "needs at least 1 agent");
  if (s.waypoints.empty())
    throw InputError(arena_at.where, "waypoints", "needs at least 1 waypoint");
  auto inside = [&](const Vec2& p, const Located& at, const char* what) {
    if (!a.contains(p))
      throw InputError(at.where, at.field,
                       std::string(what) + " (" + fmt(p.x()) + ", " + fmt(p.y()) +
                           ") lies outside the arena [" + fmt(a.x_min) + ", " + fmt(a.x_max) +
                           "] x [" + fmt(a.y_min) + ", " + fmt(a.y_max) + "]");
  };
  std::vector<std::pair<Vec2, Located>> robots;
  robots.push_back({s.leader.head<2>(), leader_at});
  for (int i = 0; i < s.num_agents(); ++i) robots.push_back({s.agents[i].head<2>(), agents_at[i]});
  for (const auto& [p, at] : robots) inside(p, at, "robot");
  for (std::size_t i = 0; i < s.threats.size(); ++i) inside(s.threats[i], threats_at[i], "threat");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    inside(s.obstacles[i], obstacles_at[i], "obstacle");
  for (std::size_t i = 0; i < s.waypoints.size(); ++i)
    inside(s.waypoints[i], waypoints_at[i], "waypoint");
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      const double d = (robots[i].first - robots[j].first).norm();
      if (d < kSceneRobotSpacingM)
        throw InputError(robots[j].second.where, robots[j].second.field,
                         "robot is " + fmt(d) + " m from " + robots[i].second.field +
                             ", closer than the safety radius " + fmt(kSceneRobotSpacingM) + " m");
    }
}
}  // namespace

Scene load_scene(const std::filesystem::path& file) { return parse_scene(load_yaml_file(file), file.string()); }

Scene parse_scene(const YAML::Node& root, const std::string& file) {
  YamlReader r(root, file);
  Scene s;
  s.source_file = file;
  SceneLocations at;
  SceneReader reader(r, at);
  s.serialize(reader);
  if (!is_safe_file_component(s.name))
    r.fail("name", "must be a plain name usable as a file name (no '/', no '..'), got '" + s.name + "'");
  if (s.agents.empty()) r.fail("agents", "needs at least 1 agent");
  if (s.waypoints.empty()) r.fail("waypoints", "needs at least 1 point(s), got 0");
  r.finish();
  validate_with_locations(s, at.leader, at.agents, at.threats, at.obstacles, at.waypoints, at.arena);
  return s;
}

void validate_scene(const Scene& s) {
  const SourceLocation where{s.source_file, 0, 0};
  auto at = [&](const std::string& field) { return Located{where, field}; };
  std::vector<Located> ag, th, ob, wp;
  for (int i = 0; i < s.num_agents(); ++i) ag.push_back(at("agents[" + std::to_string(i) + "].pose"));
  for (std::size_t i = 0; i < s.threats.size(); ++i) th.push_back(at("threats[" + std::to_string(i) + "]"));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) ob.push_back(at("obstacles[" + std::to_string(i) + "]"));
  for (std::size_t i = 0; i < s.waypoints.size(); ++i) wp.push_back(at("waypoints[" + std::to_string(i) + "]"));
  validate_with_locations(s, at("leader.pose"), ag, th, ob, wp, at("arena"));
}

std::string scene_to_yaml(const Scene& s) {
  std::ostringstream os;
  SceneWriter writer(os);
  Scene fields = s;  // serialize() also serves reading, so it takes a mutable scene
  fields.serialize(writer);
  return os.str();
}

std::string describe_scene(const Scene& s) {
  std::ostringstream os;
  double path = 0.0;
  for (std::size_t i = 0; i < s.waypoints.size(); ++i)
    path += (s.waypoints[(i + 1) % s.waypoints.size()] - s.waypoints[i]).norm();
  os << "scene '" << s.name << "'";
  if (!s.source_file.empty()) os << " (" << s.source_file << ")";
  os << "\n  " << s.description << "\n";
  os << "  arena [" << s.arena.x_min << ", " << s.arena.x_max << "] x [" << s.arena.y_min << ", "
     << s.arena.y_max << "] m\n";
  os << "  leader at (" << s.leader.x() << ", " << s.leader.y() << "), " << s.num_agents()
     << " agents, " << s.threats.size() << " threats, " << s.obstacles.size() << " obstacles, "
     << s.waypoints.size() << " waypoints (closed path " << std::setprecision(3) << path << " m)\n";
  if (!s.generator.is_null()) os << "  generator: " << s.generator.dump() << "\n";
  return os.str();
}

}  // namespace formbench
