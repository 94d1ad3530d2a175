#include "formbench/scene/scene.hpp"

namespace formbench {

Eigen::Matrix3Xd Scene::initial_poses() const {
  Eigen::Matrix3Xd poses(3, num_robots());
  poses.col(0) = leader;
  for (int i = 0; i < num_agents(); ++i) poses.col(1 + i) = agents[i];
  return poses;
}

}  // namespace formbench
