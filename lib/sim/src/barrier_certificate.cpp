#include "formbench/sim/barrier_certificate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

void BarrierCertificateConfig::validate() const {
  check_fields(*this);
  qp.validate();
}

void scale_to_magnitude(const Eigen::Matrix2Xd& nominal, double limit_m_s, Eigen::Matrix2Xd& out) {
  out = nominal;
  for (Eigen::Index i = 0; i < out.cols(); ++i) {
    const double norm = out.col(i).norm();
    if (norm > limit_m_s) out.col(i) *= limit_m_s / norm;
  }
}

void build_barrier_rows(const BarrierCertificateConfig& cfg, const Arena& arena,
                        const Eigen::Matrix2Xd& positions, const std::vector<Vec2>& obstacles,
                        std::vector<ProjectionRow>& rows) {
  const int n = static_cast<int>(positions.cols());
  rows.clear();
  const double gamma = cfg.barrier_gain;
  const double ds_squared = cfg.safety_radius_m * cfg.safety_radius_m;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector2d e = positions.col(i) - positions.col(j);
      const double h = e.squaredNorm() - ds_squared;
      rows.push_back({i, -2.0 * e, j, 2.0 * e, gamma * h * h * h});
    }
  }
  if (cfg.boundary) {
    const double kb = cfg.boundary_gain_factor * gamma;
    const double margin = cfg.safety_radius_m / 2.0;
    auto cube = [](double a) { return a * a * a; };
    for (int i = 0; i < n; ++i) {
      const double x = positions(0, i);
      const double y = positions(1, i);
      rows.push_back({i, Eigen::Vector2d(0.0, 1.0), -1, Eigen::Vector2d::Zero(),
                      kb * cube(arena.y_max - margin - y)});
      rows.push_back({i, Eigen::Vector2d(0.0, -1.0), -1, Eigen::Vector2d::Zero(),
                      kb * cube(y - arena.y_min - margin)});
      rows.push_back({i, Eigen::Vector2d(1.0, 0.0), -1, Eigen::Vector2d::Zero(),
                      kb * cube(arena.x_max - margin - x)});
      rows.push_back({i, Eigen::Vector2d(-1.0, 0.0), -1, Eigen::Vector2d::Zero(),
                      kb * cube(x - arena.x_min - margin)});
    }
  }
  const double dso_squared = cfg.obstacle_safety_radius_m * cfg.obstacle_safety_radius_m;
  for (int i = 0; i < n; ++i) {
    for (const Vec2& o : obstacles) {
      const Eigen::Vector2d e = positions.col(i) - o;
      const double h = e.squaredNorm() - dso_squared;
      rows.push_back({i, -2.0 * e, -1, Eigen::Vector2d::Zero(), cfg.obstacle_gain * h * h * h});
    }
  }
}

DenseQp barrier_certificate_qp(const BarrierCertificateConfig& cfg, const Arena& arena,
                               const Eigen::Matrix2Xd& positions, const Eigen::Matrix2Xd& nominal,
                               const std::vector<Vec2>& obstacles) {
  std::vector<ProjectionRow> rows;
  build_barrier_rows(cfg, arena, positions, obstacles, rows);
  Eigen::Matrix2Xd scaled;
  scale_to_magnitude(nominal, cfg.magnitude_limit_m_s, scaled);
  return ProjectionQpSolver::to_dense(rows, scaled);
}

namespace {
BarrierCertificateConfig validated(BarrierCertificateConfig cfg) {
  cfg.validate();
  return cfg;
}
}  // namespace

BarrierCertificate::BarrierCertificate(BarrierCertificateConfig cfg, Arena arena)
    : cfg_(validated(cfg)), arena_(arena), solver_(cfg_.qp) {}

CertificateStatus BarrierCertificate::apply(const Eigen::Matrix2Xd& positions,
                                            const Eigen::Matrix2Xd& nominal,
                                            const std::vector<Vec2>& obstacles,
                                            Eigen::Matrix2Xd& certified) {
  if (positions.cols() != nominal.cols())
    throw std::invalid_argument("BarrierCertificate::apply: " + std::to_string(positions.cols()) +
                                " positions but " + std::to_string(nominal.cols()) + " velocities");
  if (!positions.allFinite() || !nominal.allFinite())
    throw std::invalid_argument("BarrierCertificate::apply: non-finite position or velocity");
  for (const Vec2& o : obstacles)
    if (!o.allFinite()) throw std::invalid_argument("BarrierCertificate::apply: non-finite obstacle");
  ++calls_;
  scale_to_magnitude(nominal, cfg_.magnitude_limit_m_s, scaled_);
  build_barrier_rows(cfg_, arena_, positions, obstacles, rows_);
  hint_.reserve(rows_.size());  // the active set never exceeds the rows: copying it never grows hint_
  const long n = static_cast<long>(positions.cols());
  const long m = static_cast<long>(obstacles.size());
  const bool use_hint = cfg_.warm_start && n == hint_robots_ && m == hint_obstacles_;
  const QpStatus status = solver_.solve(rows_, scaled_, certified, use_hint ? &hint_ : nullptr);
  switch (status) {
    case QpStatus::kOptimal:
      last_status_ = CertificateStatus::kOptimal;
      hint_ = solver_.active_rows();
      hint_robots_ = n;
      hint_obstacles_ = m;
      return last_status_;
    case QpStatus::kInfeasible:
      last_status_ = CertificateStatus::kInfeasible;
      ++infeasible_;
      break;
    default:
      last_status_ = CertificateStatus::kIterationLimit;
      ++iteration_limit_;
      break;
  }
  hint_robots_ = -1;  // a failed solve leaves no active set worth reusing
  if (cfg_.on_infeasible == InfeasibleCertificatePolicy::kStop) certified.setZero(2, positions.cols());
  else certified = scaled_;
  return last_status_;
}

}  // namespace formbench
