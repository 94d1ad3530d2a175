#include "formbench/scene/scene_generator.hpp"

#include <cmath>
#include <tuple>
#include <utility>
#include <stdexcept>

#include "formbench/core/printf_text.hpp"
#include "formbench/core/random.hpp"
#include "formbench/scene/formation_layout.hpp"
#include "formbench/scene/scene_io.hpp"

namespace formbench {
namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

constexpr int kMaxDraws = 20000;

}  // namespace

Scene generate_scene(const SceneGeneratorOptions& o) {
  if (o.agents < 1 || o.threats < 0 || o.obstacles < 0 || o.waypoints < 1)
    throw std::invalid_argument("generator needs agents >= 1, waypoints >= 1, threats/obstacles >= 0");
  if (!(o.obstacle_clearance_m() >= 0.0))  // NaN too
    throw std::invalid_argument("generator: the obstacles' clearance must be a distance >= 0, got " +
                                std::to_string(o.obstacle_clearance_m()) + " m");
  for (const auto& [max, min, what] : {std::tuple{o.threat_path_max_m, o.path_clearance_m, "threats"},
                                       std::tuple{o.obstacle_path_max_m, o.obstacle_clearance_m(), "obstacles"}})
    if (!(max > min))  // infinity passes; NaN and a band of width <= 0 do not
      throw std::invalid_argument(std::string("generator: the largest distance of the ") + what +
                                  " to the leader's path must exceed their clearance " + std::to_string(min) +
                                  " m, got " + std::to_string(max) + " m");
  if (!(o.grid_spacing_m >= kSceneRobotSpacingM) || !std::isfinite(o.grid_spacing_m))
    throw std::invalid_argument("generator: the grid spacing must be at least the robots' start spacing " +
                                std::to_string(kSceneRobotSpacingM) + " m");
  Rng rng(derive_seed(o.seed, {"scene-generator"}));
  Scene s;
  s.name = o.name;
  const Arena& a = s.arena;
  const double m = o.wall_margin_m;
  auto draw_inside = [&](double margin) {
    return Vec2(rng.uniform(a.x_min + margin, a.x_max - margin),
                rng.uniform(a.y_min + margin, a.y_max - margin));
  };

  // Leader start, with the agents around it: on the box corners for 4 agents (the paper's
  // team), otherwise on the grid layout FS and AF use for large teams.
  const bool box = o.agents == 4;
  const Eigen::Matrix2Xd layout = box ? Eigen::Matrix2Xd() : grid_layout(o.agents, o.grid_spacing_m);
  const double r0 = box ? std::hypot(o.box_half_length_m, o.box_half_width_m) : layout_extent_m(layout);
  const double box_margin = std::max(m, r0 + 0.1);
  if (2.0 * box_margin >= a.width() || 2.0 * box_margin >= a.height()) {
    throw std::invalid_argument(
        printf_text("generator: cannot place %d agents: on a %.3g m grid they reach %.3g m from the "
                    "leader, which must then start %.3g m from every wall, but the arena is only "
                    "%.3g m x %.3g m (use fewer agents or a smaller --grid-spacing)",
                    o.agents, o.grid_spacing_m, r0, box_margin, a.width(), a.height()));
  }
  const Vec2 leader = draw_inside(box_margin);
  s.leader = Pose(leader.x(), leader.y(), 0.0);
  const double phase = std::atan2(o.box_half_width_m, o.box_half_length_m);
  for (int i = 0; i < o.agents; ++i) {
    if (!box) {
      s.agents.push_back(Pose(leader.x() + layout(0, i), leader.y() + layout(1, i), 0.0));
      continue;
    }
    const double ang = i == 0 ? phase : i == 1 ? -phase : i == 2 ? M_PI + phase : M_PI - phase;
    s.agents.push_back(Pose(leader.x() + r0 * std::cos(ang), leader.y() + r0 * std::sin(ang), 0.0));
  }

  // Waypoints: spread out (at least 0.6 m between consecutive ones) so the leader travels.
  int draws = 0;
  while (static_cast<int>(s.waypoints.size()) < o.waypoints) {
    if (++draws > kMaxDraws) throw std::invalid_argument("generator: cannot place the waypoints");
    const Vec2 p = draw_inside(m);
    const Vec2 prev = s.waypoints.empty() ? leader : s.waypoints.back();
    if ((p - prev).norm() < 0.6) continue;
    s.waypoints.push_back(p);
  }
  // The closed path the leader drives: start -> w0 -> ... -> w_{n-1} -> w0.
  std::vector<std::pair<Vec2, Vec2>> segments{{leader, s.waypoints[0]}};
  for (std::size_t i = 0; i < s.waypoints.size(); ++i)
    segments.push_back({s.waypoints[i], s.waypoints[(i + 1) % s.waypoints.size()]});
  auto path_distance = [&](const Vec2& p) {
    double d = 1e9;
    for (const auto& [u, v] : segments) d = std::min(d, distance_to_segment(p, u, v));
    return d;
  };

  std::vector<Vec2> entities;
  auto place = [&](int count, double clearance, double path_max, std::vector<Vec2>& out, const char* what) {
    int tries = 0;
    while (static_cast<int>(out.size()) < count) {
      if (++tries > kMaxDraws) {
        const std::string band = std::isfinite(path_max) ? printf_text(" (and at most %.3g m)", path_max) : "";
        throw std::invalid_argument(
            printf_text("generator: cannot place the %s: found room for %zu of %d in %d draws (each "
                        "needs %.3g m to the leader's path%s, %.3g m to every other threat and "
                        "obstacle and %.3g m to the leader's start); use fewer threats or obstacles "
                        "or a smaller --clearance",
                        what, out.size(), count, kMaxDraws, clearance, band.c_str(), o.entity_spacing_m,
                        r0 + clearance));
      }
      const Vec2 p = draw_inside(0.1);
      const double from_path = path_distance(p);
      if (from_path < clearance || from_path > path_max) continue;
      bool ok = (p - leader).norm() > r0 + clearance;
      for (const auto& e : entities) ok = ok && (p - e).norm() >= o.entity_spacing_m;
      if (!ok) continue;
      out.push_back(p);
      entities.push_back(p);
    }
  };
  place(o.threats, o.path_clearance_m, o.threat_path_max_m, s.threats, "threats");
  place(o.obstacles, o.obstacle_clearance_m(), o.obstacle_path_max_m, s.obstacles, "obstacles");

  s.generator = {{"seed", o.seed},
                 {"agents", o.agents},
                 {"threats", o.threats},
                 {"obstacles", o.obstacles},
                 {"waypoints", o.waypoints},
                 {"path_clearance_m", o.path_clearance_m},
                 {"wall_margin_m", o.wall_margin_m},
                 {"entity_spacing_m", o.entity_spacing_m},
                 {"box_half_length_m", o.box_half_length_m},
                 {"box_half_width_m", o.box_half_width_m}};
  if (!box) s.generator["grid_spacing_m"] = o.grid_spacing_m;
  // Recorded only when they make a difference, so the first generator's files regenerate byte for byte.
  if (std::isfinite(o.threat_path_max_m)) s.generator["threat_path_max_m"] = o.threat_path_max_m;
  if (std::isfinite(o.obstacle_path_max_m)) s.generator["obstacle_path_max_m"] = o.obstacle_path_max_m;
  if (o.obstacle_clearance_m() != o.path_clearance_m) s.generator["obstacle_path_clearance_m"] = o.obstacle_clearance_m();
  s.description = "generated by formbench env generate --seed " + std::to_string(o.seed) + ": " +
                  std::to_string(o.agents) + " agents, " + std::to_string(o.threats) +
                  " threats, " + std::to_string(o.obstacles) + " obstacles, " +
                  std::to_string(o.waypoints) + " waypoints";
  if (std::isfinite(o.threat_path_max_m) || std::isfinite(o.obstacle_path_max_m) ||
      o.obstacle_clearance_m() != o.path_clearance_m) {
    s.description += printf_text("; threats %.3g-%.3g m, obstacles %.3g-%.3g m from the route", o.path_clearance_m,
                                 o.threat_path_max_m, o.obstacle_clearance_m(), o.obstacle_path_max_m);
  }
  validate_scene(s);
  return s;
}

}  // namespace formbench
