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
std::vector<Vec2> read_points(YamlReader& r, const std::string& key, std::size_t min_count,
                              std::vector<Located>* where) {
  YAML::Node n = r.raw(key);
  if (!n.IsDefined() || n.IsNull()) {
    if (min_count == 0 && !r.has(key)) {
      // An explicitly empty list is fine; a missing key is not.
    }
    r.fail(key, "missing required list of [x, y] points");
  }
  if (!n.IsSequence()) r.fail(key, "expected a list of [x, y] points");
  if (n.size() < min_count)
    r.fail(key, "needs at least " + std::to_string(min_count) + " point(s), got " +
                    std::to_string(n.size()));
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
  s.name = r.string("name");
  if (!is_safe_file_component(s.name))
    r.fail("name", "must be a plain name usable as a file name (no '/', no '..'), got '" + s.name + "'");
  s.description = r.string("description", std::string());
  YamlReader arena = r.child("arena");
  const Located arena_at{r.location("arena"), "arena"};
  s.arena.x_min = arena.number("x_min");
  s.arena.x_max = arena.number("x_max");
  s.arena.y_min = arena.number("y_min");
  s.arena.y_max = arena.number("y_max");
  arena.finish();
  Located leader_at;
  s.leader = read_pose(r.child("leader"), &leader_at);
  std::vector<Located> agents_at;
  if (!r.has("agents")) r.fail("agents", "missing required list of agents");
  for (YamlReader& a : r.children("agents")) {
    Located at;
    s.agents.push_back(read_pose(a, &at));
    agents_at.push_back(at);
  }
  if (s.agents.empty()) r.fail("agents", "needs at least 1 agent");
  std::vector<Located> threats_at, obstacles_at, waypoints_at;
  s.threats = read_points(r, "threats", 0, &threats_at);
  s.obstacles = read_points(r, "obstacles", 0, &obstacles_at);
  s.waypoints = read_points(r, "waypoints", 1, &waypoints_at);
  if (r.has("generator")) {
    YAML::Node g = r.raw("generator");
    if (!g.IsMap()) r.fail("generator", "expected a map");
    s.generator = yaml_to_json(g);
  } else {
    r.raw("generator");
  }
  r.finish();
  validate_with_locations(s, leader_at, agents_at, threats_at, obstacles_at, waypoints_at, arena_at);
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
  auto quoted = [](const std::string& t) {
    YAML::Emitter e;
    e << YAML::DoubleQuoted << t;
    return std::string(e.c_str());
  };
  auto point = [](const Vec2& p) { return "[" + fmt(p.x()) + ", " + fmt(p.y()) + "]"; };
  auto points = [&](const std::vector<Vec2>& v) {
    if (v.empty()) return std::string("[]");
    std::string out;
    for (const auto& p : v) out += "\n  - " + point(p);
    return out;
  };
  auto pose = [](const Pose& p) {
    return "{pose: [" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + "]}";
  };
  os << "name: " << quoted(s.name) << "\n";
  os << "description: " << quoted(s.description) << "\n";
  os << "arena: {x_min: " << fmt(s.arena.x_min) << ", x_max: " << fmt(s.arena.x_max)
     << ", y_min: " << fmt(s.arena.y_min) << ", y_max: " << fmt(s.arena.y_max) << "}\n";
  os << "leader: " << pose(s.leader) << "\n";
  os << "agents:";
  for (const auto& a : s.agents) os << "\n  - " << pose(a);
  os << "\n";
  os << "threats:" << (s.threats.empty() ? " " : "") << points(s.threats) << "\n";
  os << "obstacles:" << (s.obstacles.empty() ? " " : "") << points(s.obstacles) << "\n";
  os << "waypoints:" << points(s.waypoints) << "\n";
  if (!s.generator.is_null()) os << "generator: " << s.generator.dump() << "\n";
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
