#include "formbench/planner/weight_fit.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <bitset>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <utility>
#include <variant>

namespace formbench {
namespace {

// Sizes of the exact solver's workspace: variables b (N) plus the intercept; one equality row
// (the simplex sum); N bound rows plus the minimum-scale row.
constexpr int kMaxVars = kMaxWeightBasis + 1;
constexpr int kMaxEq = 1;
constexpr int kMaxIneq = kMaxWeightBasis + 1;
constexpr int kMaxRows = kMaxEq + kMaxIneq;
constexpr int kMaskCount = 1 << kMaxIneq;

using MatVV = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxVars>;
using MatVR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxRows>;
using MatRR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
using VecV = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1>;
using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;

// Acceptance tolerances of the active-set test, in the normalised QP's units (unit mean
// curvature). They must stay near round-off: a multiplier accepted at -eps, or a constraint
// accepted as violated by eps, moves x by up to ~eps / lambda_min(H) along a direction the
// data barely determine, and lambda_min can be as small as the regularization.
constexpr double kKktTolerance = 1e-12;
// Round-off allowance per unit of the magnitudes summed into a constraint value.
constexpr double kRoundOff = 1e-14;
// Fallback pass (no set passed the test): feasibility tolerance for the least-objective pick.
constexpr double kFallbackTolerance = 1e-9;
// A Cholesky pivot below this fraction of the largest diagonal entry means "singular".
constexpr double kPivotRatio = 1e-13;

bool cholesky_is_sound(const Eigen::LLT<MatVV>& llt, double max_diagonal) {
  if (llt.info() != Eigen::Success) return false;
  const auto l = llt.matrixLLT().diagonal();
  return l.cwiseAbs2().minCoeff() >= kPivotRatio * max_diagonal;
}

}  // namespace

// Exact solver for the small strictly convex QP  min 1/2 x'Hx + f'x, A x = b, G x <= h:
// enumerate active sets S of the inequality rows; on each, the equality-constrained minimiser
// comes from the Schur complement of H (one Cholesky of H, one k x k Cholesky per set):
//   x_u = -H^{-1} f,  M = C H^{-1} C^T (C = [A; G]),  M_SS nu = C_S x_u - d_S,
//   x = x_u - H^{-1} C_S^T nu.
// The first set whose point is feasible with non-negative inequality multipliers satisfies
// the KKT conditions, so (H positive definite) it is the unique optimum; at most 2^m sets
// (m <= N + 1), so the method is finite. The last optimal set and its one-constraint
// neighbours are tried first, so a sequence of similar fits usually needs one to three sets.
// One step of iterative refinement on the KKT system removes most of the Schur complement's
// round-off. All storage is fixed-size (kMaxWeightBasis): no allocation per solve.
struct WeightFitter::ExactSolver {
  enum class Outcome { kOptimal, kOptimalByEnumeration, kNotPositiveDefinite, kNoFeasibleSet };

  ExactSolver() {
    for (int i = 0; i < kMaskCount; ++i) order_[i] = static_cast<std::uint16_t>(i);
    // Fewer active constraints first: typical fits leave most weights off their bounds.
    std::stable_sort(order_.begin(), order_.end(), [](std::uint16_t a, std::uint16_t b) {
      return std::popcount(a) < std::popcount(b);
    });
  }

  Outcome solve(const DenseQp& qp, Eigen::VectorXd& x, int& examined) {
    n_ = qp.num_variables();
    me_ = static_cast<int>(qp.A_eq.rows());
    mi_ = static_cast<int>(qp.G.rows());
    const int mc = me_ + mi_;
    assert(n_ <= kMaxVars && me_ <= kMaxEq && mi_ <= kMaxIneq);
    examined = 0;
    if (shape_ != n_ * kMaxRows * kMaxRows + me_ * kMaxRows + mi_) {
      shape_ = n_ * kMaxRows * kMaxRows + me_ * kMaxRows + mi_;
      warm_mask_ = 0;
    }

    llt_.compute(qp.H);
    if (!cholesky_is_sound(llt_, qp.H.diagonal().maxCoeff())) return Outcome::kNotPositiveDefinite;

    ct_.resize(n_, mc);
    d_.resize(mc);
    for (int r = 0; r < me_; ++r) {
      ct_.col(r) = qp.A_eq.row(r).transpose();
      d_[r] = qp.b_eq[r];
    }
    for (int r = 0; r < mi_; ++r) {
      ct_.col(me_ + r) = qp.G.row(r).transpose();
      d_[me_ + r] = qp.h[r];
    }
    wt_ = ct_;
    llt_.solveInPlace(wt_);
    m_.noalias() = ct_.transpose() * wt_;
    xu_ = -qp.f;
    llt_.solveInPlace(xu_);
    cxu_.noalias() = ct_.transpose() * xu_;

    best_mask_ = -1;
    best_gain_ = 0.0;
    tried_.reset();
    // The last optimal set, then its neighbours (one constraint added or dropped: the usual
    // change between consecutive fits), then every set, fewest active constraints first.
    bool accepted = try_mask(warm_mask_, examined);
    for (int j = 0; j < mi_ && !accepted; ++j) accepted = try_mask(warm_mask_ ^ (1u << j), examined);
    for (int i = 0; i < kMaskCount && !accepted; ++i) accepted = try_mask(order_[i], examined);
    unsigned mask = accepted ? accepted_mask_ : 0u;
    Outcome outcome = Outcome::kOptimal;
    if (!accepted) {
      // Every set was examined: the least objective over feasible candidates is the optimum
      // (each candidate is feasible; the optimum is the candidate of its own active set).
      if (best_mask_ < 0) return Outcome::kNoFeasibleSet;
      mask = static_cast<unsigned>(best_mask_);
      test(mask);
      outcome = Outcome::kOptimalByEnumeration;
    }
    warm_mask_ = mask;
    recover_point(qp);
    x.resize(n_);
    x = xv_;
    return outcome;
  }

 private:
  bool admissible(unsigned mask) const {
    return (mask >> mi_) == 0 && me_ + std::popcount(mask) <= n_;
  }

  // test() each admissible set once; remembers the accepted one.
  bool try_mask(unsigned mask, int& examined) {
    if (!admissible(mask) || tried_[mask]) return false;
    tried_[mask] = true;
    ++examined;
    if (!test(mask)) return false;
    accepted_mask_ = mask;
    return true;
  }

  // Solve the equality-constrained problem on `mask`; true when its point is a KKT point.
  // Also records the best candidate that is feasible within the fallback tolerance.
  bool test(unsigned mask) {
    k_ = 0;
    for (int r = 0; r < me_; ++r) active_[k_++] = r;
    for (int j = 0; j < mi_; ++j)
      if (mask & (1u << j)) active_[k_++] = me_ + j;
    nu_.resize(k_);
    if (k_ > 0) {
      mss_.resize(k_, k_);
      rhs_.resize(k_);
      for (int a = 0; a < k_; ++a) {
        rhs_[a] = cxu_[active_[a]] - d_[active_[a]];
        for (int b = 0; b < k_; ++b) mss_(a, b) = m_(active_[a], active_[b]);
      }
      small_.compute(mss_);
      if (small_.info() != Eigen::Success) return false;
      if (small_.matrixLLT().diagonal().cwiseAbs2().minCoeff() <
          kPivotRatio * mss_.diagonal().maxCoeff())
        return false;  // dependent active rows
      nu_ = small_.solve(rhs_);
    }
    const double nu_scale = 1.0 + (k_ > 0 ? nu_.cwiseAbs().maxCoeff() : 0.0);
    bool dual_ok = true;
    for (int a = me_; a < k_; ++a)
      if (nu_[a] < -kKktTolerance * nu_scale) dual_ok = false;
    double worst = 0.0;  // largest violation beyond the round-off allowance
    for (int j = 0; j < mi_; ++j) {
      if (mask & (1u << j)) continue;
      const int row = me_ + j;
      double value = cxu_[row];
      double magnitude = std::abs(cxu_[row]);
      for (int a = 0; a < k_; ++a) {
        const double term = m_(row, active_[a]) * nu_[a];
        value -= term;
        magnitude += std::abs(term);
      }
      const double excess = value - d_[row] - kRoundOff * magnitude;
      worst = std::max(worst, excess / (1.0 + std::abs(d_[row])));
    }
    if (worst <= kFallbackTolerance) {
      const double gain = k_ > 0 ? nu_.dot(rhs_) : 0.0;  // objective = objective(x_u) + gain / 2
      if (best_mask_ < 0 || gain < best_gain_) {
        best_mask_ = static_cast<int>(mask);
        best_gain_ = gain;
      }
    }
    return dual_ok && worst <= kKktTolerance;
  }

  // x = x_u - H^{-1} C_S^T nu for the last tested set, then one refinement step on
  // [H C_S^T; C_S 0] [x; nu] = [-f; d_S] through the same factorisations.
  void recover_point(const DenseQp& qp) {
    xv_ = xu_;
    for (int a = 0; a < k_; ++a) xv_.noalias() -= wt_.col(active_[a]) * nu_[a];
    r1_.noalias() = qp.H * xv_;
    r1_ += qp.f;
    for (int a = 0; a < k_; ++a) r1_.noalias() += ct_.col(active_[a]) * nu_[a];
    if (k_ > 0) {
      dnu_.resize(k_);
      for (int a = 0; a < k_; ++a)
        dnu_[a] = ct_.col(active_[a]).dot(xv_) - d_[active_[a]] - wt_.col(active_[a]).dot(r1_);
      dnu_ = small_.solve(dnu_);
    }
    dx_ = r1_;
    llt_.solveInPlace(dx_);
    xv_ -= dx_;
    for (int a = 0; a < k_; ++a) xv_.noalias() -= wt_.col(active_[a]) * dnu_[a];
  }

  std::array<std::uint16_t, kMaskCount> order_{};
  int shape_ = -1;
  unsigned warm_mask_ = 0;
  unsigned accepted_mask_ = 0;
  std::bitset<kMaskCount> tried_;
  int n_ = 0, me_ = 0, mi_ = 0, k_ = 0;
  int best_mask_ = -1;
  double best_gain_ = 0.0;
  std::array<int, kMaxRows> active_{};
  Eigen::LLT<MatVV> llt_;
  Eigen::LLT<MatRR> small_;
  MatVR ct_, wt_;
  MatRR m_, mss_;
  VecR d_, cxu_, nu_, rhs_, dnu_;
  VecV xu_, xv_, r1_, dx_;
};

void IpoptOptionsField::read_field(YamlReader& r, const std::string& key) {
  YAML::Node n = r.raw(key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsMap()) r.fail(key, "expected a map of Ipopt options");
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) r.fail(key, "option '" + name + "' must be a scalar");
    const std::string s = kv.second.Scalar();
    char* end = nullptr;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && *end == '\0') {
      if (name.find("tol") != std::string::npos || name.find("bound") != std::string::npos)
        (*this)[name] = static_cast<double>(i);
      else
        (*this)[name] = static_cast<int>(i);
      continue;
    }
    const double d = std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0') {
      if (!std::isfinite(d)) r.fail(key, "option '" + name + "' must be finite");
      (*this)[name] = d;
      continue;
    }
    (*this)[name] = s;
  }
}

nlohmann::json IpoptOptionsField::write_field() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : *this) std::visit([&](const auto& v) { out[name] = v; }, value);
  return out;
}

IpoptOptions default_weight_fit_ipopt_options() {
  IpoptOptions options = default_ipopt_options();
  options["tol"] = 1e-14;
  options["bound_relax_factor"] = 0.0;
  return options;
}

void WeightFitConfig::validate_for(int num_basis) const {
  validate();
  if (num_basis < 1 || num_basis > kMaxWeightBasis)
    throw std::invalid_argument("weight fit: number of basis functions must be in [1, " +
                                std::to_string(kMaxWeightBasis) + "], got " +
                                std::to_string(num_basis));
  if (num_basis * weight_lower_bound >= 1.0)
    throw FieldError("weight_lower_bound", "times " + std::to_string(num_basis) +
                                               " basis functions must be below 1 (the simplex would be empty), got " +
                                               format_value(weight_lower_bound));
}

namespace {
// The fit's QP shape: n = N (+1 with an intercept) variables; simplex: one equality and n bound
// rows; scaled and affine: no equality, N + 1 inequality rows. Resizing to the same shape keeps
// the storage.
void shape_weight_fit_qp(FitMode fit, int nb, DenseQp& qp) {
  const int n = fit == FitMode::kAffine ? nb + 1 : nb;
  const bool simplex = fit == FitMode::kSimplex;
  qp.H.resize(n, n);
  qp.f.resize(n);
  qp.A_eq.resize(simplex ? 1 : 0, n);
  qp.b_eq.resize(simplex ? 1 : 0);
  qp.G.resize(simplex ? n : nb + 1, n);
  qp.h.resize(simplex ? n : nb + 1);
}
}  // namespace

std::optional<double> build_weight_fit_qp(const RankOneStatistics& statistics,
                                          const WeightFitConfig& config, DenseQp& qp) {
  const int nb = statistics.num_basis();
  config.validate_for(nb);
  if (!(statistics.weight_sum() > 0.0)) return std::nullopt;
  const bool affine = config.fit == FitMode::kAffine;
  const int n = affine ? nb + 1 : nb;

  double trace = statistics.gram().trace();
  if (affine) trace += statistics.weight_sum();
  if (!(trace > 0.0)) return std::nullopt;
  const double sigma = trace / n;  // mean curvature: the QP is divided by it
  const double delta = config.regularization * sigma;

  shape_weight_fit_qp(config.fit, nb, qp);
  qp.H.topLeftCorner(nb, nb) = statistics.gram() / sigma;
  qp.f.head(nb) = -statistics.cross() / sigma;
  if (affine) {
    qp.H.col(nb).head(nb) = statistics.basis_sum() / sigma;
    qp.H.row(nb).head(nb) = statistics.basis_sum().transpose() / sigma;
    qp.H(nb, nb) = statistics.weight_sum() / sigma;
    qp.f[nb] = -statistics.cost_sum() / sigma;
  }
  qp.H.diagonal().array() += config.regularization;

  const double l = config.weight_lower_bound;
  if (config.fit == FitMode::kSimplex) {
    // sum a = 1; -a_i <= -l.
    qp.A_eq.setOnes();
    qp.b_eq.setOnes();
    qp.G.setZero();
    qp.G.diagonal().setConstant(-1.0);
    qp.h.setConstant(-l);
  } else {
    // l sum(b) - b_i <= 0; -sum(b) <= -s_min. The intercept (affine) is free.
    qp.G.setZero();
    qp.G.topLeftCorner(nb, nb).setConstant(l);
    qp.G.topLeftCorner(nb, nb).diagonal().array() -= 1.0;
    qp.G.row(nb).head(nb).setConstant(-1.0);
    qp.h.setZero();
    qp.h[nb] = -config.min_scale;
  }
  return delta;
}

WeightFitter::WeightFitter(WeightFitConfig config)
    : config_(std::move(config)), exact_(std::make_unique<ExactSolver>()) {
  config_.validate();
}

WeightFitter::~WeightFitter() = default;
WeightFitter::WeightFitter(const WeightFitter& other)
    : config_(other.config_),
      qp_(other.qp_),
      x_(other.x_),
      exact_(std::make_unique<ExactSolver>(*other.exact_)) {}
WeightFitter& WeightFitter::operator=(const WeightFitter& other) {
  if (this != &other) {
    config_ = other.config_;
    qp_ = other.qp_;
    x_ = other.x_;
    *exact_ = *other.exact_;
  }
  return *this;
}
WeightFitter::WeightFitter(WeightFitter&&) noexcept = default;
WeightFitter& WeightFitter::operator=(WeightFitter&&) noexcept = default;

void WeightFitter::reserve(int num_basis, WeightFitResult& out) {
  config_.validate_for(num_basis);
  shape_weight_fit_qp(config_.fit, num_basis, qp_);
  x_.resize(qp_.num_variables());
  out.weights.resize(num_basis);
  out.solver_message.reserve(kSolverMessageCapacity);
}

WeightFitResult WeightFitter::fit(const RankOneStatistics& statistics) {
  WeightFitResult out;
  fit(statistics, out);
  return out;
}

void WeightFitter::fit(const RankOneStatistics& statistics, WeightFitResult& out) {
  const int nb = statistics.num_basis();
  out.status = WeightFitStatus::kNotSet;
  out.weights.setConstant(nb, 1.0 / nb);
  out.scale = 1.0;
  out.intercept = 0.0;
  out.residual = out.objective = out.tikhonov = 0.0;
  out.iterations = 0;
  out.solver_message.clear();

  const std::optional<double> delta = build_weight_fit_qp(statistics, config_, qp_);
  if (!delta) {
    out.status = WeightFitStatus::kInsufficientData;
    out.solver_message = "no data weight or all-zero basis values";
    out.residual = statistics.residual(out.weights);
    out.objective = out.residual;
    return;
  }
  out.tikhonov = *delta;
  if (config_.solver == WeightsSolverKind::kExact) fit_exact(out);
  else fit_ipopt(out);

  // x -> (a, s, k); x_ holds the solver's point (size n) in every case.
  if (config_.fit == FitMode::kSimplex) {
    out.weights = x_;
  } else {
    const double s = x_.head(nb).sum();
    out.scale = s;
    out.weights = x_.head(nb) / s;
    if (config_.fit == FitMode::kAffine) out.intercept = x_[nb];
  }
  out.residual = statistics.residual(out.weights, out.scale, out.intercept);
  out.objective = out.residual + out.tikhonov * x_.squaredNorm();
  if (out.ok() && config_.fit != FitMode::kSimplex && out.scale < 2.0 * config_.min_scale)
    out.status = WeightFitStatus::kScaleAtMinimum;
}

void WeightFitter::fit_exact(WeightFitResult& out) {
  int examined = 0;
  const ExactSolver::Outcome outcome = exact_->solve(qp_, x_, examined);
  out.iterations = examined;
  switch (outcome) {
    case ExactSolver::Outcome::kOptimal:
      out.status = WeightFitStatus::kOptimal;
      out.solver_message = "optimal";
      return;
    case ExactSolver::Outcome::kOptimalByEnumeration:
      out.status = WeightFitStatus::kOptimal;
      out.solver_message = "optimal (least feasible candidate)";
      return;
    case ExactSolver::Outcome::kNotPositiveDefinite:
      out.solver_message = "hessian not positive definite (rank-deficient data, regularization 0)";
      break;
    case ExactSolver::Outcome::kNoFeasibleSet:
      out.solver_message = "no feasible active set";
      break;
  }
  out.status = WeightFitStatus::kSolverFailed;
  // A strictly feasible fallback point so the caller's weights stay on the simplex.
  const int nb = static_cast<int>(out.weights.size());
  x_.setZero(qp_.num_variables());
  x_.head(nb).setConstant(config_.fit == FitMode::kSimplex ? 1.0 / nb
                                                           : std::max(1.0, config_.min_scale) / nb);
}

void WeightFitter::fit_ipopt(WeightFitResult& out) {
  const int nb = static_cast<int>(out.weights.size());
  // Strictly feasible start: uniform weights, scale max(1, 2 s_min), intercept 0.
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(qp_.num_variables());
  x0.head(nb).setConstant(config_.fit == FitMode::kSimplex
                              ? 1.0 / nb
                              : std::max(1.0, 2.0 * config_.min_scale) / nb);
  const QpResult r = solve_qp_ipopt(qp_, config_.ipopt, x0);
  out.iterations = r.iterations;
  out.solver_message = r.message;
  out.status = r.ok() ? WeightFitStatus::kOptimal : WeightFitStatus::kSolverFailed;
  x_ = r.ok() ? r.x : x0;
}

}  // namespace formbench
