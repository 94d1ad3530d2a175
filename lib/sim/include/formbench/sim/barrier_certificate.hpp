#pragma once
// BarrierCertificate: the Robotarium v1 single-integrator barrier certificate with boundary
// (create_single_integrator_barrier_certificate_with_boundary, docs/design/robotarium.md
// section 3; the BC of the FS and AF methods in the paper's Sec. exp_and_results, after Wilson et
// al. 2020), plus rows that keep robots off static points (obstacles).
//
//   u_hat_i = nominal_i, scaled to |u_hat_i| = magnitude_limit when longer
//   minimize ||U - U_hat||^2 over U = [u_1 .. u_N] subject to
//     pair i < j:    e = x_i - x_j, h = |e|^2 - Ds^2:        -2 e.u_i + 2 e.u_j <= gamma h^3
//     walls, robot i (kb = boundary_gain_factor gamma, margin Ds/2):
//         u_iy <= kb (y_max - Ds/2 - y_i)^3      -u_iy <= kb (y_i - y_min - Ds/2)^3
//         u_ix <= kb (x_max - Ds/2 - x_i)^3      -u_ix <= kb (x_i - x_min - Ds/2)^3
//     static point o:  e = x_i - o, h = |e|^2 - Ds_o^2:      -2 e.u_i <= gamma_o h^3
//   (the pair row is the CBF condition dh/dt >= -gamma h^3; a static point has velocity 0)
//
// x_i are look-ahead points (2 x N). Rows are ordered pairs (i < j, i-major), then 4 wall rows
// per robot (+y, -y, +x, -x), then static-point rows (robot-major). v1 solved this with cvxopt at
// reltol/feastol 1e-2; formbench solves it exactly (ProjectionQpSolver), which is what the
// golden vectors hold. When no U satisfies the rows, `on_infeasible` decides the output.
#include <Eigen/Dense>
#include <string_view>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/projection_qp.hpp"

namespace formbench {

/// What apply() outputs when the QP has no solution (or hits its iteration limit).
enum class InfeasibleCertificatePolicy {
  kStop,          ///< zero velocity for every robot (v2's behaviour on a failed QP)
  kPassNominal,   ///< the magnitude-scaled nominal velocities, uncertified
};
inline std::span<const EnumChoice<InfeasibleCertificatePolicy>> enum_choices(InfeasibleCertificatePolicy) {
  static constexpr EnumChoice<InfeasibleCertificatePolicy> kChoices[] = {
      {InfeasibleCertificatePolicy::kStop, "stop"}, {InfeasibleCertificatePolicy::kPassNominal, "pass_nominal"}};
  return kChoices;
}

struct BarrierCertificateConfig {
  double barrier_gain = 100.0;          ///< gamma (1/(m^4 s) for the cubic class-K term)
  double safety_radius_m = 0.17;        ///< Ds between look-ahead points
  double magnitude_limit_m_s = 0.2;     ///< nominal columns longer than this are scaled to it
  double boundary_gain_factor = 0.4;    ///< wall rows use this times gamma
  bool boundary = true;                 ///< add the 4 wall rows per robot
  double obstacle_safety_radius_m = 0.17;  ///< Ds_o between a look-ahead point and a static point
  double obstacle_gain = 100.0;         ///< gamma_o of the static-point rows
  InfeasibleCertificatePolicy on_infeasible = InfeasibleCertificatePolicy::kStop;
  bool warm_start = true;               ///< try the previous call's active rows first
  GoldfarbIdnaniOptions qp;
  /// Throws FieldError naming the bad key (std::invalid_argument for qp's options).
  void validate() const;
  /// The YAML fields (qp keeps its defaults).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("barrier_gain", barrier_gain, kPositive);
    a.field("safety_radius_m", safety_radius_m, kPositive);
    a.field("magnitude_limit_m_s", magnitude_limit_m_s, kPositive);
    a.field("boundary_gain_factor", boundary_gain_factor, kPositive);
    a.field("boundary", boundary);
    a.field("obstacle_safety_radius_m", obstacle_safety_radius_m, kNonNegative);
    a.field("obstacle_gain", obstacle_gain, kPositive);
    a.field("on_infeasible", on_infeasible);
    a.field("warm_start", warm_start);
  }
};

enum class CertificateStatus { kNotSet, kOptimal, kInfeasible, kIterationLimit };
inline std::span<const EnumChoice<CertificateStatus>> enum_choices(CertificateStatus) {
  static constexpr EnumChoice<CertificateStatus> kChoices[] = {{CertificateStatus::kNotSet, "not_set"},
                                                               {CertificateStatus::kOptimal, "optimal"},
                                                               {CertificateStatus::kInfeasible, "infeasible"},
                                                               {CertificateStatus::kIterationLimit, "iteration_limit"}};
  return kChoices;
}

/// u_hat: every column of `nominal` longer than `limit` scaled to length `limit` (copy; v1
/// mutated the caller's array in place).
void scale_to_magnitude(const Eigen::Matrix2Xd& nominal, double limit_m_s, Eigen::Matrix2Xd& out);

/// The certificate's rows for look-ahead points `positions` (2 x N), in the order above.
void build_barrier_rows(const BarrierCertificateConfig& cfg, const Arena& arena,
                        const Eigen::Matrix2Xd& positions, const std::vector<Vec2>& obstacles,
                        std::vector<ProjectionRow>& rows);

/// The whole certificate QP as a DenseQp (H = 2I, f = -2 u_hat, robot-major U), for reference
/// solvers and tests.
DenseQp barrier_certificate_qp(const BarrierCertificateConfig& cfg, const Arena& arena,
                               const Eigen::Matrix2Xd& positions, const Eigen::Matrix2Xd& nominal,
                               const std::vector<Vec2>& obstacles);

class BarrierCertificate {
 public:
  /// Throws std::invalid_argument for an invalid config.
  BarrierCertificate(BarrierCertificateConfig cfg, Arena arena);

  /// Certify `nominal` (2 x N SI velocities) at look-ahead points `positions` (2 x N) with
  /// static points `obstacles`. On kOptimal `certified` is the exact QP optimum; otherwise it is
  /// set by cfg.on_infeasible and the failure is counted. Throws std::invalid_argument for
  /// mismatched sizes or non-finite input.
  CertificateStatus apply(const Eigen::Matrix2Xd& positions, const Eigen::Matrix2Xd& nominal,
                          const std::vector<Vec2>& obstacles, Eigen::Matrix2Xd& certified);

  long calls() const { return calls_; }
  long infeasible_count() const { return infeasible_; }
  long iteration_limit_count() const { return iteration_limit_; }
  CertificateStatus last_status() const { return last_status_; }
  int last_iterations() const { return solver_.iterations(); }
  /// Row indices (into last_rows()) active at the last optimum.
  const std::vector<int>& last_active_rows() const { return solver_.active_rows(); }
  const std::vector<ProjectionRow>& last_rows() const { return rows_; }
  const BarrierCertificateConfig& config() const { return cfg_; }
  const Arena& arena() const { return arena_; }

 private:
  BarrierCertificateConfig cfg_;
  Arena arena_;
  ProjectionQpSolver solver_;
  std::vector<ProjectionRow> rows_;
  Eigen::Matrix2Xd scaled_;
  std::vector<int> hint_;
  long hint_robots_ = -1;
  long hint_obstacles_ = -1;
  long calls_ = 0;
  long infeasible_ = 0;
  long iteration_limit_ = 0;
  CertificateStatus last_status_ = CertificateStatus::kNotSet;
};

}  // namespace formbench
