#include "formbench/sim/lookahead.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {
namespace {
void require_same_count(const Eigen::Matrix3Xd& poses, Eigen::Index cols, const char* what) {
  if (poses.cols() != cols)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(poses.cols()) +
                                " poses but " + std::to_string(cols) + " velocity columns");
}
}  // namespace

void lookahead_points(const Eigen::Matrix3Xd& poses, double projection_distance_m,
                      Eigen::Matrix2Xd& out) {
  out.resize(2, poses.cols());
  for (Eigen::Index i = 0; i < poses.cols(); ++i) {
    out(0, i) = poses(0, i) + projection_distance_m * std::cos(poses(2, i));
    out(1, i) = poses(1, i) + projection_distance_m * std::sin(poses(2, i));
  }
}

void si_to_unicycle(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& si,
                    double projection_distance_m, double angular_limit_rad_s,
                    Eigen::Matrix2Xd& vw_out) {
  require_same_count(poses, si.cols(), "si_to_unicycle");
  vw_out.resize(2, si.cols());
  for (Eigen::Index i = 0; i < si.cols(); ++i) {
    const double c = std::cos(poses(2, i));
    const double s = std::sin(poses(2, i));
    vw_out(0, i) = c * si(0, i) + s * si(1, i);
    const double w = (1.0 / projection_distance_m) * (-s * si(0, i) + c * si(1, i));
    vw_out(1, i) = std::clamp(w, -angular_limit_rad_s, angular_limit_rad_s);
  }
}

void unicycle_to_si(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& vw,
                    double projection_distance_m, Eigen::Matrix2Xd& si_out) {
  require_same_count(poses, vw.cols(), "unicycle_to_si");
  si_out.resize(2, vw.cols());
  for (Eigen::Index i = 0; i < vw.cols(); ++i) {
    const double c = std::cos(poses(2, i));
    const double s = std::sin(poses(2, i));
    si_out(0, i) = c * vw(0, i) - projection_distance_m * s * vw(1, i);
    si_out(1, i) = s * vw(0, i) + projection_distance_m * c * vw(1, i);
  }
}

}  // namespace formbench
