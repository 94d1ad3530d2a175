#pragma once
// Checks that a stress matrix is a valid affine design (docs/design/affine_formation.md §3, §4.3):
//   nominal_spans   rank [P(r) 1] = 3                       (Zhao A1)
//   symmetric       Omega = Omega^T
//   balanced        Omega Pbar = 0 (rows sum to 0, Omega P = 0: equilibrium stress)
//   non_edges_zero  Omega_ij = 0 for every non-edge
//   psd_rank        the 3 smallest |eigenvalues| ~ 0, the other n - 3 > 0   (Zhao A2)
//   leaders_span    rank [r_l 1] over the leaders = 3        (Zhao A3 / Theorem 1)
//   follower_block_pd  Omega_ff positive definite            (Theorem 2)
//   follower_gamma_positive  gamma_i = Omega_ii > 0 for every follower   (Proposition 1)
// All tolerances are relative (to the largest |entry| or eigenvalue).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "formbench/control/undirected_graph.hpp"
#include "formbench/core/enum_names.hpp"

namespace formbench {

enum class StressCheck {
  kPassed,
  kDimensions,
  kNominalSpans,
  kSymmetric,
  kBalanced,
  kNonEdgesZero,
  kPsdRank,
  kLeadersSpan,
  kFollowerBlockPd,
  kFollowerGammaPositive,
};
inline std::span<const EnumChoice<StressCheck>> enum_choices(StressCheck) {
  static constexpr EnumChoice<StressCheck> kChoices[] = {
      {StressCheck::kPassed, "passed"},
      {StressCheck::kDimensions, "dimensions"},
      {StressCheck::kNominalSpans, "nominal_spans"},
      {StressCheck::kSymmetric, "symmetric"},
      {StressCheck::kBalanced, "balanced"},
      {StressCheck::kNonEdgesZero, "non_edges_zero"},
      {StressCheck::kPsdRank, "psd_rank"},
      {StressCheck::kLeadersSpan, "leaders_span"},
      {StressCheck::kFollowerBlockPd, "follower_block_pd"},
      {StressCheck::kFollowerGammaPositive, "follower_gamma_positive"}};
  return kChoices;
}

struct StressCheckResult {
  StressCheck failed = StressCheck::kPassed;  ///< the first check that failed
  std::string message;                        ///< what was measured; "" when passed
  bool ok() const { return failed == StressCheck::kPassed; }
};

inline constexpr double kStressRelativeTolerance = 1e-9;

/// Runs the checks above in order and reports the first failure. `leaders` are node indices;
/// when empty, the leader checks (leaders_span and after) are skipped.
StressCheckResult check_stress_matrix(const Eigen::MatrixXd& omega, const Eigen::Matrix2Xd& nominal,
                                      const UndirectedGraph& graph, const std::vector<int>& leaders,
                                      double relative_tolerance = kStressRelativeTolerance);

/// The same, throwing std::invalid_argument("stress matrix check '<name>' failed: ...").
void require_valid_stress_matrix(const Eigen::MatrixXd& omega, const Eigen::Matrix2Xd& nominal,
                                 const UndirectedGraph& graph, const std::vector<int>& leaders,
                                 double relative_tolerance = kStressRelativeTolerance);

/// Node indices not in `leaders`, ascending.
std::vector<int> follower_nodes(int num_nodes, const std::vector<int>& leaders);

/// G = -Omega_ff^{-1} Omega_fl (followers ascending x leaders in the given order): the followers'
/// targets p_f* = G p_l (Zhao Theorem 2). Throws std::invalid_argument if Omega_ff is singular.
Eigen::MatrixXd follower_target_map(const Eigen::MatrixXd& omega, const std::vector<int>& leaders);

}  // namespace formbench
