#pragma once
// Scene: the static description of one environment (scene file schema in docs/scenes.md).
// Robot indexing used everywhere in formbench: robot 0 is the leader (the protected payload),
// robots 1..M are the agents the formation system controls.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace formbench {

using Vec2 = Eigen::Vector2d;
using Pose = Eigen::Vector3d;  ///< (x [m], y [m], theta [rad])

struct Arena {
  double x_min = -1.6, x_max = 1.6, y_min = -1.0, y_max = 1.0;  ///< metres (Robotarium)
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  /// True when p lies inside the arena shrunk by `margin_m` on every side.
  bool contains(const Vec2& p, double margin_m = 0.0) const {
    return p.x() >= x_min + margin_m && p.x() <= x_max - margin_m && p.y() >= y_min + margin_m &&
           p.y() <= y_max - margin_m;
  }
  /// The scene file's `arena` keys (see Scene::serialize).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("x_min", x_min);
    a.field("x_max", x_max);
    a.field("y_min", y_min);
    a.field("y_max", y_max);
  }
};

struct Scene {
  std::string name;
  std::string description;
  std::string source_file;  ///< where it was loaded from ("" when generated in memory)
  Arena arena;
  Pose leader = Pose::Zero();
  std::vector<Pose> agents;
  std::vector<Vec2> threats;
  std::vector<Vec2> obstacles;
  std::vector<Vec2> waypoints;
  nlohmann::json generator;  ///< null when absent; free-form record of how it was generated

  int num_agents() const { return static_cast<int>(agents.size()); }
  int num_robots() const { return 1 + num_agents(); }
  /// 3 x (1 + M) initial poses, leader first.
  Eigen::Matrix3Xd initial_poses() const;

  /// The scene file's keys in file order (schema: docs/scenes.md); scene_io.cpp reads and writes
  /// scene files from this one list. source_file is not a key: it is where the file was.
  template <class Archive>
  void serialize(Archive& a) {
    a.field("name", name);
    a.optional_field("description", description);
    a.field("arena", arena);
    a.field("leader", leader);
    a.field("agents", agents);
    a.field("threats", threats);
    a.field("obstacles", obstacles);
    a.field("waypoints", waypoints);
    a.optional_field("generator", generator);
  }
};

}  // namespace formbench
