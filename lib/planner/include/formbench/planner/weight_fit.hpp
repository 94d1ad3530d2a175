#pragma once
// WeightFitter: the constrained least-squares fit of the surrogate weights, paper eq.
// (adaptive_weights), stated as a DenseQp from RankOneStatistics and solved by Ipopt or by an
// exact active-set enumeration. Three fits, all with weights on the simplex
// (sum a = 1, a_i >= l, l = weight_lower_bound > 0 in place of the paper's a > 0):
//
//   simplex  min_a ||F a - c*||_W^2                       (as printed)
//   scaled   min_{a, s>0} ||F (s a) - c*||_W^2             (free positive scale s)
//   affine   min_{a, s>0, k} ||F (s a) + k 1 - c*||_W^2    (scale and intercept k)
//
// Scaled and affine are made convex by b = s a: the constraints become b_i >= l * sum(b) and
// sum(b) >= s_min > 0, and a = b / sum(b), s = sum(b) afterwards. With x = a, b or (b, k),
//   ||.||_W^2 = x^T H x - 2 g^T x + y,  H = R  or  [[R, q], [q^T, S0]],  g = p  or  [p; z],
// (eq. (expanded_cost_function) with the sign of the linear term corrected). H may be singular
// (few samples, collinear basis values), so a Tikhonov term delta ||x||^2 is added with
// delta = regularization * trace(H) / n, which makes the minimiser unique for both solvers.
// The QP handed to a solver is that objective, less the constant y, divided by 2 trace(H)/n
// (unit mean curvature): minimize 1/2 x^T H' x + f'^T x, H' = (H + delta I) n / trace(H),
// f' = -g n / trace(H).
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "formbench/core/fields.hpp"
#include "formbench/planner/rank_one_statistics.hpp"
#include "formbench/solvers/dense_qp.hpp"
#include "formbench/solvers/ipopt_qp.hpp"

namespace formbench {

/// Largest number of basis functions the exact solver's fixed-size workspace holds.
inline constexpr int kMaxWeightBasis = 8;
/// Room reserved for solver messages (the exact solver's longest is 69 characters), so that
/// copying one per fit never allocates.
inline constexpr std::size_t kSolverMessageCapacity = 128;

enum class FitMode { kSimplex, kScaled, kAffine };
inline std::span<const EnumChoice<FitMode>> enum_choices(FitMode) {
  static constexpr EnumChoice<FitMode> kChoices[] = {
      {FitMode::kSimplex, "simplex"}, {FitMode::kScaled, "scaled"}, {FitMode::kAffine, "affine"}};
  return kChoices;
}

enum class WeightsSolverKind { kIpopt, kExact };
inline std::span<const EnumChoice<WeightsSolverKind>> enum_choices(WeightsSolverKind) {
  static constexpr EnumChoice<WeightsSolverKind> kChoices[] = {
      {WeightsSolverKind::kIpopt, "ipopt"}, {WeightsSolverKind::kExact, "exact"}};
  return kChoices;
}

/// default_ipopt_options() with tol 1e-14 and bound_relax_factor 0: the weight QP is small and
/// well scaled, and an interior-point solution is only as exact as its final barrier parameter
/// allows, so the tolerance is set near round-off; unrelaxed bounds keep a_i >= l exactly.
IpoptOptions default_weight_fit_ipopt_options();

/// YAML key `ipopt`: Ipopt's options as a free-form map of scalars, each given one replacing the
/// default of that name. Integers stay integers, except for options named like tolerances or
/// bounds (Ipopt's numeric options refuse integer setters).
struct IpoptOptionsField : IpoptOptions {
  using IpoptOptions::IpoptOptions;
  IpoptOptionsField(IpoptOptions options) : IpoptOptions(std::move(options)) {}  // NOLINT: implicit
  void read_field(YamlReader& reader, const std::string& key);
  nlohmann::json write_field() const;
};

struct WeightFitConfig {
  FitMode fit = FitMode::kSimplex;
  WeightsSolverKind solver = WeightsSolverKind::kExact;
  /// l: every weight a_i >= l; in (0, 1), and N * l < 1 for N basis functions.
  double weight_lower_bound = 1e-3;
  /// s_min: lower bound on the scale of the scaled and affine fits (cost units per unit weight).
  double min_scale = 1e-6;
  /// Relative Tikhonov weight: delta = regularization * trace(H) / n, in [0, 1). It bounds the
  /// condition number of the QP by about 1 / regularization, which is what lets Ipopt (limited
  /// by its barrier parameter) and the exact solver agree to 1e-6; 0 can fail on rank-deficient
  /// data with kSolverFailed. See docs/notes/weights.md for the bias it adds.
  double regularization = 1e-5;
  /// Options for weights_solver: ipopt (default_weight_fit_ipopt_options()).
  IpoptOptionsField ipopt = default_weight_fit_ipopt_options();

  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  /// validate() plus the checks that need the basis count N: 1 <= N <= kMaxWeightBasis
  /// (std::invalid_argument) and N l < 1 (FieldError at weight_lower_bound).
  void validate_for(int num_basis) const;
  /// The YAML fields, written flat in `adaptive_weights`.
  template <class Archive>
  void serialize(Archive& a) {
    a.field("fit", fit);
    a.field("weights_solver", solver);
    a.field("weight_lower_bound", weight_lower_bound, ValueRange::above(0).below(1));
    a.field("min_scale", min_scale, kPositive);
    a.field("regularization", regularization, ValueRange::at_least(0).below(1));
    a.field("ipopt", ipopt);
  }
};

enum class WeightFitStatus {
  kNotSet,
  kOptimal,
  kInsufficientData,  ///< no sample weight left, or every basis value (and intercept) is zero
  kSolverFailed,      ///< the solver did not return an optimum (message says why)
  /// Scaled/affine optimum with s < 2 min_scale: no positive scale of the basis explains the
  /// cost (it is anti-correlated with every basis function). The weights are then set by
  /// terms of order min_scale and mean nothing; the fit should not be used.
  kScaleAtMinimum,
};
inline std::span<const EnumChoice<WeightFitStatus>> enum_choices(WeightFitStatus) {
  static constexpr EnumChoice<WeightFitStatus> kChoices[] = {
      {WeightFitStatus::kNotSet, "not_set"},
      {WeightFitStatus::kOptimal, "optimal"},
      {WeightFitStatus::kInsufficientData, "insufficient_data"},
      {WeightFitStatus::kSolverFailed, "solver_failed"},
      {WeightFitStatus::kScaleAtMinimum, "scale_at_minimum"}};
  return kChoices;
}

struct WeightFitResult {
  WeightFitStatus status = WeightFitStatus::kNotSet;
  Eigen::VectorXd weights;  ///< a on the simplex (N)
  double scale = 1.0;       ///< s (1 for the simplex fit)
  double intercept = 0.0;   ///< k (0 unless affine)
  double residual = 0.0;    ///< ||F (s a) + k 1 - c*||_W^2 from the statistics (no Tikhonov term)
  double objective = 0.0;   ///< residual + delta ||x||^2: what was minimised
  double tikhonov = 0.0;    ///< delta actually added to the diagonal of H
  std::string solver_message;  ///< Ipopt's return status, or the exact solver's outcome
  int iterations = 0;       ///< Ipopt iterations, or active sets examined by the exact solver
  bool ok() const { return status == WeightFitStatus::kOptimal; }
};

/// The fit's QP in the variables x (a, b or (b, k); see the header comment), normalised to unit
/// mean curvature. Returns delta (the Tikhonov weight in the units of H), or nullopt when there
/// is nothing to fit (zero total weight or trace(H) == 0); `qp` is then left unchanged.
/// Reuses qp's storage when its sizes already match. Throws if config.validate_for(N) fails.
std::optional<double> build_weight_fit_qp(const RankOneStatistics& statistics,
                                          const WeightFitConfig& config, DenseQp& qp);

class WeightFitter {
 public:
  /// Throws std::invalid_argument if config.validate() fails.
  explicit WeightFitter(WeightFitConfig config);
  ~WeightFitter();
  WeightFitter(const WeightFitter& other);
  WeightFitter& operator=(const WeightFitter& other);
  WeightFitter(WeightFitter&&) noexcept;
  WeightFitter& operator=(WeightFitter&&) noexcept;

  /// Fit the weights to the statistics. Throws std::invalid_argument if the basis count does
  /// not suit the config (see WeightFitConfig::validate_for); data problems are statuses.
  WeightFitResult fit(const RankOneStatistics& statistics);
  /// As fit(), writing into `out` and reusing its storage: with the exact solver and a fixed
  /// basis count, no allocation after the first call.
  void fit(const RankOneStatistics& statistics, WeightFitResult& out);
  /// Size the QP workspace and `out` for `num_basis` basis functions now, so that the first fit
  /// (which may come at any step) does not allocate. Throws if config.validate_for fails.
  void reserve(int num_basis, WeightFitResult& out);

  const WeightFitConfig& config() const { return config_; }

 private:
  struct ExactSolver;
  void fit_exact(WeightFitResult& out);
  void fit_ipopt(WeightFitResult& out);

  WeightFitConfig config_;
  DenseQp qp_;
  Eigen::VectorXd x_;
  std::unique_ptr<ExactSolver> exact_;
};

}  // namespace formbench
