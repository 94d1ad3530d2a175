#include "formbench/control/speed_limit.hpp"

namespace formbench {

void clip_speeds(Eigen::Matrix2Xd& velocities, double speed_limit_m_s) {
  for (Eigen::Index i = 0; i < velocities.cols(); ++i) {
    const double speed = velocities.col(i).norm();
    if (speed > speed_limit_m_s) velocities.col(i) *= speed_limit_m_s / speed;
  }
}

}  // namespace formbench
