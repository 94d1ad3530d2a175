#pragma once
// Stress matrices for affine formation control (Zhao 2018; docs/design/affine_formation.md §2-§4).
//
//   nominal configuration r_1..r_n in R^2, Pbar = [P(r) 1_n] (n x 3).
//   A stress matrix Omega (n x n) is symmetric with Omega Pbar = 0, Omega_ij = 0 on non-edges, PSD
//   with rank n - d - 1 = n - 3; edge weights omega_ij = -Omega_ij.
//   Every such Omega is V C V^T with V (n x k, k = n - 3) an orthonormal basis of null(Pbar^T)
//   (the affine dependencies of r) and C (k x k) symmetric positive definite; each non-edge
//   (i, j) adds the linear constraint v_i^T C v_j = 0 (§4.2).
//   - complete graph: no constraints, C = I: Omega = I - Pbar Pbar^+ (closed form, §4.2)
//   - sparse graph: C = Frobenius projection of I onto the constrained subspace, accepted when
//     positive definite; otherwise the §4.1 step-5 fallback maximises lambda_min(C) over the
//     subspace (a concave maximisation, by projected supergradient ascent on the unit ball).
// Designs are scaled to largest eigenvalue 1; law (20) of the controller does not see the scale.
#include <Eigen/Dense>
#include <vector>

#include "formbench/control/undirected_graph.hpp"
#include "formbench/core/enum_names.hpp"

namespace formbench {

/// The formation's dimension d: the plane. Affine spans need d + 1 = 3 points.
inline constexpr int kFormationDimension = 2;

/// Pbar = [P(r) 1_n], n x 3, from the nominal positions (2 x n).
Eigen::MatrixXd augmented_configuration(const Eigen::Matrix2Xd& nominal);

/// Orthonormal basis of null(Pbar^T), n x (n - 3). Throws std::invalid_argument when the nominal
/// configuration does not affinely span the plane (collinear points, or n < 3); empty for n = 3.
Eigen::MatrixXd affine_dependency_basis(const Eigen::Matrix2Xd& nominal);

/// Omega = scale (I - Pbar Pbar^+): the complete-graph stress (scale > 0).
Eigen::MatrixXd complete_graph_stress(const Eigen::Matrix2Xd& nominal, double scale = 1.0);

/// Which step of the procedure above produced a design.
enum class StressDesignMethod { kClosedForm, kIdentityProjection, kMinEigenvalueSearch };
inline std::span<const EnumChoice<StressDesignMethod>> enum_choices(StressDesignMethod) {
  static constexpr EnumChoice<StressDesignMethod> kChoices[] = {
      {StressDesignMethod::kClosedForm, "closed_form"},
      {StressDesignMethod::kIdentityProjection, "identity_projection"},
      {StressDesignMethod::kMinEigenvalueSearch, "min_eigenvalue_search"}};
  return kChoices;
}

struct StressDesign {
  Eigen::MatrixXd omega;  ///< n x n, largest eigenvalue 1
  StressDesignMethod method = StressDesignMethod::kClosedForm;
};

/// A stress matrix for `graph` on `nominal` (procedure above), largest eigenvalue 1, validated by
/// check_stress_matrix without leaders. Throws std::invalid_argument naming the failed check
/// ("psd_rank" when the search finds no positive semidefinite stress of rank n - 3 on the graph).
StressDesign design_stress(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph);
/// design_stress(nominal, graph).omega
Eigen::MatrixXd design_stress_matrix(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph);

/// Omega from edge weights omega_ij given in graph.edges() order: Omega_ij = -omega_ij,
/// Omega_ii = sum_j omega_ij.
Eigen::MatrixXd stress_from_edge_weights(const UndirectedGraph& graph,
                                         const std::vector<double>& weights);

struct MinEigenvalueMaximum {
  Eigen::VectorXd coefficients;  ///< c with |c| <= 1
  double min_eigenvalue = 0.0;   ///< lambda_min(sum_q c_q basis_q)
};

/// Maximise lambda_min(sum_q c_q N_q) over |c| <= 1 (concave in c) by projected supergradient
/// ascent from `start`; the supergradient is (v^T N_q v)_q for a unit eigenvector v of lambda_min.
/// The maximum is > 0 exactly when the span of the N_q holds a positive definite matrix.
MinEigenvalueMaximum maximise_min_eigenvalue(const std::vector<Eigen::MatrixXd>& basis,
                                             const Eigen::VectorXd& start, int iterations = 3000);

}  // namespace formbench
