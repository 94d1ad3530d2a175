#include "formbench/control/stress_matrix.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "formbench/control/eigen_decompositions.hpp"
#include "formbench/control/stress_check.hpp"

namespace formbench {

namespace {

// Symmetric k x k matrix from its weighted half-vectorisation y: y_aa = C_aa and
// y_ab = sqrt(2) C_ab (a < b), so that |y| = |C|_F.
Eigen::MatrixXd matrix_from_weighted_vech(const Eigen::VectorXd& y, int k) {
  Eigen::MatrixXd c(k, k);
  int idx = 0;
  for (int a = 0; a < k; ++a) {
    for (int b = a; b < k; ++b) {
      const double value = a == b ? y(idx) : y(idx) / std::sqrt(2.0);
      c(a, b) = value;
      c(b, a) = value;
      ++idx;
    }
  }
  return c;
}

double min_eigenvalue(const Eigen::MatrixXd& symmetric) { return symmetric_eigenvalues(symmetric)(0); }

Eigen::MatrixXd combine(const std::vector<Eigen::MatrixXd>& basis, const Eigen::VectorXd& c) {
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(basis.front().rows(), basis.front().cols());
  for (std::size_t q = 0; q < basis.size(); ++q) sum += c(static_cast<Eigen::Index>(q)) * basis[q];
  return sum;
}

}  // namespace

Eigen::MatrixXd augmented_configuration(const Eigen::Matrix2Xd& nominal) {
  Eigen::MatrixXd pbar(nominal.cols(), kFormationDimension + 1);
  pbar.leftCols(kFormationDimension) = nominal.transpose();
  pbar.col(kFormationDimension).setOnes();
  return pbar;
}

Eigen::MatrixXd affine_dependency_basis(const Eigen::Matrix2Xd& nominal) {
  const auto n = nominal.cols();
  if (n < kFormationDimension + 1) {
    throw std::invalid_argument(
        "stress matrix check 'nominal_spans' failed: " + std::to_string(n) +
        " nodes cannot span the plane affinely (it takes d + 1 = 3: the leader and 2 agents)");
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(augmented_configuration(nominal), Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (!(sigma(kFormationDimension) > kStressRelativeTolerance * sigma(0))) {
    throw std::invalid_argument(
        "stress matrix check 'nominal_spans' failed: the nominal configuration does not affinely "
        "span the plane (its points are collinear or coincide)");
  }
  return svd.matrixU().rightCols(n - kFormationDimension - 1);
}

Eigen::MatrixXd complete_graph_stress(const Eigen::Matrix2Xd& nominal, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0)) {
    throw std::invalid_argument("stress matrix: scale must be finite and > 0");
  }
  const Eigen::MatrixXd v = affine_dependency_basis(nominal);
  // V V^T is the orthogonal projector onto null(Pbar^T), i.e. I - Pbar Pbar^+.
  return scale * (v * v.transpose());
}

MinEigenvalueMaximum maximise_min_eigenvalue(const std::vector<Eigen::MatrixXd>& basis,
                                             const Eigen::VectorXd& start, int iterations) {
  if (basis.empty()) throw std::invalid_argument("min-eigenvalue maximisation: empty basis");
  if (start.size() != static_cast<Eigen::Index>(basis.size())) {
    throw std::invalid_argument("min-eigenvalue maximisation: start has the wrong size");
  }
  Eigen::VectorXd c = start;
  if (c.norm() == 0.0) c = Eigen::VectorXd::Unit(c.size(), 0);
  c.normalize();
  MinEigenvalueMaximum best{c, min_eigenvalue(combine(basis, c))};
  // Step scale ~ the basis' spectral size, so the first steps move c by O(1).
  double basis_scale = 0.0;
  for (const auto& m : basis) basis_scale = std::max(basis_scale, m.norm());
  const double step0 = 1.0 / std::max(basis_scale, 1e-300);
  Eigen::VectorXd gradient(c.size());
  for (int t = 1; t <= iterations; ++t) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(combine(basis, c));
    const Eigen::VectorXd v = eig.eigenvectors().col(0);
    for (std::size_t q = 0; q < basis.size(); ++q) {
      gradient(static_cast<Eigen::Index>(q)) = v.dot(basis[q] * v);
    }
    c += (step0 / std::sqrt(static_cast<double>(t))) * gradient;
    if (c.norm() > 1.0) c.normalize();
    const double value = min_eigenvalue(combine(basis, c));
    if (value > best.min_eigenvalue) best = {c, value};
  }
  return best;
}

Eigen::MatrixXd design_stress_matrix(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph) {
  return design_stress(nominal, graph).omega;
}

StressDesign design_stress(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph) {
  const int n = static_cast<int>(nominal.cols());
  if (graph.num_nodes() != n) {
    throw std::invalid_argument("stress matrix: the graph has " + std::to_string(graph.num_nodes()) +
                                " nodes but the nominal configuration " + std::to_string(n));
  }
  const Eigen::MatrixXd v = affine_dependency_basis(nominal);
  const int k = static_cast<int>(v.cols());
  Eigen::MatrixXd c;
  StressDesignMethod method = StressDesignMethod::kClosedForm;
  if (graph.is_complete()) {
    c = Eigen::MatrixXd::Identity(k, k);
  } else {
    // One linear constraint v_i^T C v_j = 0 per non-edge, in weighted vech coordinates.
    const int unknowns = k * (k + 1) / 2;
    std::vector<Eigen::VectorXd> rows;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (graph.has_edge(i, j)) continue;
        Eigen::VectorXd row(unknowns);
        int idx = 0;
        for (int a = 0; a < k; ++a) {
          for (int b = a; b < k; ++b) {
            row(idx++) = a == b ? v(i, a) * v(j, a)
                                : (v(i, a) * v(j, b) + v(i, b) * v(j, a)) / std::sqrt(2.0);
          }
        }
        rows.push_back(row);
      }
    }
    Eigen::MatrixXd constraints(static_cast<Eigen::Index>(rows.size()), unknowns);
    for (std::size_t r = 0; r < rows.size(); ++r) constraints.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(constraints, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    const double sigma_max = sigma.size() > 0 ? sigma(0) : 0.0;
    int rank = 0;
    for (Eigen::Index s = 0; s < sigma.size(); ++s) rank += sigma(s) > 1e-10 * sigma_max ? 1 : 0;
    const int free_dims = unknowns - rank;
    if (free_dims == 0) {
      throw std::invalid_argument(
          "stress matrix check 'psd_rank' failed: graph [" + graph.describe() +
          "] admits no nonzero equilibrium stress on this nominal configuration; add edges");
    }
    const Eigen::MatrixXd kernel = svd.matrixV().rightCols(free_dims);  // orthonormal
    Eigen::VectorXd identity(unknowns);
    int idx = 0;
    for (int a = 0; a < k; ++a) {
      for (int b = a; b < k; ++b) identity(idx++) = a == b ? 1.0 : 0.0;
    }
    const Eigen::VectorXd coefficients = kernel.transpose() * identity;
    c = matrix_from_weighted_vech(kernel * coefficients, k);
    method = StressDesignMethod::kIdentityProjection;
    const Eigen::VectorXd c_lambda = symmetric_eigenvalues(c);
    if (!(c_lambda(0) > kStressRelativeTolerance * c_lambda(k - 1))) {
      std::vector<Eigen::MatrixXd> basis;
      for (int q = 0; q < free_dims; ++q) basis.push_back(matrix_from_weighted_vech(kernel.col(q), k));
      const MinEigenvalueMaximum best = maximise_min_eigenvalue(basis, coefficients);
      if (!(best.min_eigenvalue > kStressRelativeTolerance)) {
        std::ostringstream reached;
        reached.precision(3);
        reached << best.min_eigenvalue;
        throw std::invalid_argument(
            "stress matrix check 'psd_rank' failed: no equilibrium stress on graph [" +
            graph.describe() + "] that is positive semidefinite with rank n - d - 1 = " +
            std::to_string(k) + " was found (the smallest eigenvalue of C reached only " +
            reached.str() + "); add edges (e.g. the box with its centre needs both diagonals)");
      }
      c = combine(basis, best.coefficients);
      method = StressDesignMethod::kMinEigenvalueSearch;
    }
  }
  Eigen::MatrixXd omega = v * c * v.transpose();
  omega = 0.5 * (omega + omega.transpose());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && !graph.has_edge(i, j)) omega(i, j) = 0.0;  // exact zeros, they are ~1e-16
    }
  }
  // With n = d + 1 nodes the only equilibrium stress is 0 (every node a leader): nothing to scale.
  if (k > 0)
    omega /= symmetric_eigenvalues(omega)(n - 1);
  require_valid_stress_matrix(omega, nominal, graph, {});
  return {omega, method};
}

Eigen::MatrixXd stress_from_edge_weights(const UndirectedGraph& graph,
                                         const std::vector<double>& weights) {
  if (weights.size() != graph.edges().size()) {
    throw std::invalid_argument("stress matrix: expected " + std::to_string(graph.num_edges()) +
                                " edge weights, got " + std::to_string(weights.size()));
  }
  const int n = graph.num_nodes();
  Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t e = 0; e < weights.size(); ++e) {
    const auto [i, j] = graph.edges()[e];
    omega(i, j) -= weights[e];
    omega(j, i) -= weights[e];
    omega(i, i) += weights[e];
    omega(j, j) += weights[e];
  }
  return omega;
}

}  // namespace formbench
