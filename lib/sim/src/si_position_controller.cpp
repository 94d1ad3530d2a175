#include "formbench/sim/si_position_controller.hpp"

#include <stdexcept>
#include <string>

namespace formbench {

Eigen::Vector2d si_position_control(const Eigen::Vector2d& position, const Eigen::Vector2d& goal,
                                    double gain, double magnitude_limit_m_s) {
  Eigen::Vector2d u = gain * (goal - position);
  const double norm = u.norm();
  if (norm > magnitude_limit_m_s) u *= magnitude_limit_m_s / norm;
  return u;
}

void si_position_controller(const Eigen::Matrix2Xd& positions, const Eigen::Matrix2Xd& goals,
                            double gain, double magnitude_limit_m_s, Eigen::Matrix2Xd& out) {
  if (positions.cols() != goals.cols())
    throw std::invalid_argument("si_position_controller: " + std::to_string(positions.cols()) +
                                " positions but " + std::to_string(goals.cols()) + " goals");
  out.resize(2, positions.cols());
  for (Eigen::Index i = 0; i < positions.cols(); ++i)
    out.col(i) = si_position_control(positions.col(i), goals.col(i), gain, magnitude_limit_m_s);
}

}  // namespace formbench
