#include "formbench/sim/unicycle_sim.hpp"

#include <stdexcept>

#include "formbench/sim/unicycle.hpp"

namespace formbench {

UnicycleSim::UnicycleSim(Eigen::Matrix3Xd initial_poses, Arena arena, RobotariumConstants c)
    : poses_(std::move(initial_poses)),
      arena_(arena),
      constants_(c),
      safety_(static_cast<int>(poses_.cols()), arena, c) {
  if (!poses_.allFinite()) throw std::invalid_argument("UnicycleSim: non-finite initial pose");
}

void UnicycleSim::step(const Eigen::Matrix2Xd& commands) {
  safety_.check(poses_, commands);
  step_unicycles(poses_, commands, constants_);
  ++steps_;
}

}  // namespace formbench
