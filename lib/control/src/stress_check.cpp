#include "formbench/control/stress_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "formbench/control/eigen_decompositions.hpp"
#include "formbench/control/stress_matrix.hpp"

namespace formbench {

namespace {

StressCheckResult fail(StressCheck check, const std::string& detail) {
  return {check, std::string("stress matrix check '") + to_string(check) + "' failed: " + detail};
}

std::string number(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

Eigen::MatrixXd sub_matrix(const Eigen::MatrixXd& m, const std::vector<int>& rows,
                           const std::vector<int>& cols) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      out(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = m(rows[r], cols[c]);
    }
  }
  return out;
}

// Rank of [r 1] over the given columns, relative to its largest singular value.
int affine_rank(const Eigen::Matrix2Xd& nominal, const std::vector<int>& nodes, double tol) {
  Eigen::Matrix2Xd points(2, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = nominal.col(nodes[i]);
  const Eigen::VectorXd sigma =
      Eigen::JacobiSVD<Eigen::MatrixXd>(augmented_configuration(points)).singularValues();
  int rank = 0;
  for (Eigen::Index s = 0; s < sigma.size(); ++s) rank += sigma(s) > tol * sigma(0) ? 1 : 0;
  return rank;
}

}  // namespace

std::vector<int> follower_nodes(int num_nodes, const std::vector<int>& leaders) {
  std::vector<int> followers;
  for (int i = 0; i < num_nodes; ++i) {
    if (std::find(leaders.begin(), leaders.end(), i) == leaders.end()) followers.push_back(i);
  }
  return followers;
}

StressCheckResult check_stress_matrix(const Eigen::MatrixXd& omega, const Eigen::Matrix2Xd& nominal,
                                      const UndirectedGraph& graph, const std::vector<int>& leaders,
                                      double tol) {
  const auto n = omega.rows();
  if (omega.cols() != n || nominal.cols() != n || graph.num_nodes() != n) {
    return fail(StressCheck::kDimensions,
                "Omega is " + std::to_string(omega.rows()) + " x " + std::to_string(omega.cols()) +
                    ", the nominal configuration has " + std::to_string(nominal.cols()) +
                    " points and the graph " + std::to_string(graph.num_nodes()) + " nodes");
  }
  if (n < kFormationDimension + 1) {
    return fail(StressCheck::kNominalSpans, std::to_string(n) +
                                                " nodes cannot span the plane affinely (it takes 3)");
  }
  std::vector<int> all_nodes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all_nodes[static_cast<std::size_t>(i)] = i;
  if (affine_rank(nominal, all_nodes, tol) != kFormationDimension + 1) {
    return fail(StressCheck::kNominalSpans, "rank [P(r) 1] < 3: the nominal points are collinear");
  }
  const double scale = omega.cwiseAbs().maxCoeff();
  if (n == kFormationDimension + 1) {
    // Three points spanning the plane have no affine dependency: the only stress is Omega = 0
    // (rank n - d - 1 = 0), and every node must be a leader.
    if (!(scale == 0.0)) return fail(StressCheck::kPsdRank, "with 3 nodes the only equilibrium stress is 0");
    if (!leaders.empty() && leaders.size() != static_cast<std::size_t>(n))
      return fail(StressCheck::kLeadersSpan, "with 3 nodes every node must be a leader");
    return {};
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    return fail(StressCheck::kPsdRank, "Omega is zero or not finite");
  }
  const double asymmetry = (omega - omega.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > tol * scale) {
    return fail(StressCheck::kSymmetric, "max |Omega - Omega^T| = " + number(asymmetry));
  }
  const Eigen::MatrixXd pbar = augmented_configuration(nominal);
  const double imbalance = (omega * pbar).cwiseAbs().maxCoeff();
  const double balance_scale = scale * std::max(1.0, pbar.cwiseAbs().maxCoeff());
  if (imbalance > tol * balance_scale) {
    return fail(StressCheck::kBalanced, "max |Omega Pbar| = " + number(imbalance) +
                                            " (not an equilibrium stress of the nominal configuration)");
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && !graph.has_edge(i, j) && std::abs(omega(i, j)) > tol * scale) {
        return fail(StressCheck::kNonEdgesZero, "Omega(" + std::to_string(i) + ", " +
                                                    std::to_string(j) + ") = " + number(omega(i, j)) +
                                                    " but " + std::to_string(i) + "-" +
                                                    std::to_string(j) + " is not an edge");
      }
    }
  }
  const Eigen::VectorXd lambda = symmetric_eigenvalues(omega);
  const double lambda_max = lambda.cwiseAbs().maxCoeff();
  std::ostringstream spectrum;
  spectrum.precision(4);
  for (Eigen::Index s = 0; s < n; ++s) spectrum << (s ? ", " : "") << lambda(s);
  // Sorted ascending: PSD with rank n-3 means 3 eigenvalues ~0 at the bottom and n-3 positive.
  const auto zeros = std::count_if(lambda.data(), lambda.data() + n,
                                   [&](double l) { return std::abs(l) <= tol * lambda_max; });
  const bool negative = lambda(0) < -tol * lambda_max;
  if (negative || zeros != kFormationDimension + 1) {
    return fail(StressCheck::kPsdRank,
                "eigenvalues {" + spectrum.str() + "}: need 3 zeros and " + std::to_string(n - 3) +
                    " positive ones (positive semidefinite with rank n - d - 1)");
  }
  if (leaders.empty()) return {};

  for (int l : leaders) {
    if (l < 0 || l >= n || std::count(leaders.begin(), leaders.end(), l) != 1) {
      return fail(StressCheck::kLeadersSpan, "leader indices must be distinct nodes in [0, " +
                                                 std::to_string(n) + ")");
    }
  }
  if (leaders.size() < kFormationDimension + 1 || affine_rank(nominal, leaders, tol) != kFormationDimension + 1) {
    return fail(StressCheck::kLeadersSpan,
                "the leaders' nominal positions do not affinely span the plane (need >= 3 "
                "non-collinear leaders)");
  }
  const std::vector<int> followers = follower_nodes(static_cast<int>(n), leaders);
  if (followers.empty()) return {};
  const Eigen::MatrixXd omega_ff = sub_matrix(omega, followers, followers);
  const Eigen::VectorXd ff_lambda = symmetric_eigenvalues(omega_ff);
  if (Eigen::LLT<Eigen::MatrixXd>(omega_ff).info() != Eigen::Success ||
      !(ff_lambda(0) > tol * lambda_max)) {
    return fail(StressCheck::kFollowerBlockPd,
                "Omega_ff is not positive definite (smallest eigenvalue " + number(ff_lambda(0)) + ")");
  }
  for (int f : followers) {
    if (!(omega(f, f) > tol * scale)) {
      return fail(StressCheck::kFollowerGammaPositive,
                  "gamma_" + std::to_string(f) + " = Omega_ii = " + number(omega(f, f)) + " <= 0");
    }
  }
  return {};
}

void require_valid_stress_matrix(const Eigen::MatrixXd& omega, const Eigen::Matrix2Xd& nominal,
                                 const UndirectedGraph& graph, const std::vector<int>& leaders,
                                 double tol) {
  const StressCheckResult result = check_stress_matrix(omega, nominal, graph, leaders, tol);
  if (!result.ok()) throw std::invalid_argument(result.message);
}

Eigen::MatrixXd follower_target_map(const Eigen::MatrixXd& omega, const std::vector<int>& leaders) {
  const std::vector<int> followers = follower_nodes(static_cast<int>(omega.rows()), leaders);
  const Eigen::MatrixXd omega_ff = sub_matrix(omega, followers, followers);
  const Eigen::MatrixXd omega_fl = sub_matrix(omega, followers, leaders);
  const Eigen::LLT<Eigen::MatrixXd> llt(omega_ff);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("follower target map: Omega_ff is not positive definite");
  }
  return -llt.solve(omega_fl);
}

}  // namespace formbench
