#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace formbench::test {

/// A scratch folder unique to the test binary run.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("formbench-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

/// A valid scene text; tests edit single lines of it.
inline std::string valid_scene_text() {
  return R"(name: env-test
description: a test scene
arena: {x_min: -1.6, x_max: 1.6, y_min: -1.0, y_max: 1.0}
leader: {pose: [0.0, 0.0, 0.0]}
agents:
  - {pose: [0.25, 0.25, 0.0]}
  - {pose: [0.25, -0.25, 0.0]}
  - {pose: [-0.25, -0.25, 0.0]}
  - {pose: [-0.25, 0.25, 0.0]}
threats: [[1.0, 0.5], [-1.0, -0.5]]
obstacles: [[0.8, -0.6]]
waypoints: [[1.0, 0.0], [0.0, 0.7], [-1.0, 0.0]]
generator: {seed: 17}
)";
}

}  // namespace formbench::test
