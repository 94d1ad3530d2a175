#pragma once
// Loading and writing scene files. Loading validates everything and throws InputError naming
// file, line, column and field (see docs/scenes.md for the rules).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "formbench/scene/scene.hpp"

namespace formbench {

/// Minimum centre distance between any two robots at start [m]: the barrier certificate's
/// safety radius, so no method starts inside a violated constraint.
inline constexpr double kSceneRobotSpacingM = 0.17;

Scene load_scene(const std::filesystem::path& file);
/// A scene document already in memory (a manifest's copy); `file` names it in errors.
Scene parse_scene(const YAML::Node& root, const std::string& file);
/// Validate an in-memory scene (the same rules as load_scene, located at the scene's file).
void validate_scene(const Scene& scene);
/// YAML text in the fixed schema; load_scene(write) round-trips exactly (numbers at 17 digits).
std::string scene_to_yaml(const Scene& scene);
/// One-paragraph human summary (counts, bounds, waypoint path length).
std::string describe_scene(const Scene& scene);

}  // namespace formbench
