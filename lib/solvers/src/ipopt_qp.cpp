#include "formbench/solvers/ipopt_qp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <mutex>
#include <stdexcept>

namespace formbench {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class DenseQpNlp : public Ipopt::TNLP {
 public:
  DenseQpNlp(const DenseQp& qp, const Eigen::VectorXd& x0) : qp_(qp), x0_(x0) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_.num_variables();
    m = static_cast<Index>(qp_.A_eq.rows() + qp_.G.rows());
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;
      x_u[i] = 2e19;
    }
    const Index meq = static_cast<Index>(qp_.A_eq.rows());
    for (Index r = 0; r < meq; ++r) g_l[r] = g_u[r] = qp_.b_eq[r];
    for (Index r = meq; r < m; ++r) {
      g_l[r] = -2e19;
      g_u[r] = qp_.h[r - meq];
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_.size() == n ? x0_[i] : 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = qp_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = qp_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.f;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const Index meq = static_cast<Index>(qp_.A_eq.rows());
    if (meq > 0) Eigen::Map<Eigen::VectorXd>(g, meq) = qp_.A_eq * xv;
    if (m > meq) Eigen::Map<Eigen::VectorXd>(g + meq, m - meq) = qp_.G * xv;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const Index meq = static_cast<Index>(qp_.A_eq.rows());
    Index k = 0;
    for (Index r = 0; r < m; ++r)
      for (Index c = 0; c < n; ++c, ++k) {
        if (values == nullptr) {
          iRow[k] = r;
          jCol[k] = c;
        } else {
          values[k] = r < meq ? qp_.A_eq(r, c) : qp_.G(r - meq, c);
        }
      }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    for (Index r = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++k) {
        if (values == nullptr) {
          iRow[k] = r;
          jCol[k] = c;
        } else {
          values[k] = obj_factor * qp_.H(r, c);
        }
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    obj_ = obj;
  }

  Eigen::VectorXd x_;
  double obj_ = 0.0;

 private:
  const DenseQp& qp_;
  Eigen::VectorXd x0_;
};

std::string status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt_Return_Status_" + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

IpoptOptions default_ipopt_options() {
  return {{"print_level", 0},           {"sb", std::string("yes")},
          {"tol", 1e-10},               {"max_iter", 200},
          {"hessian_constant", std::string("yes")}, {"jac_c_constant", std::string("yes")},
          {"jac_d_constant", std::string("yes")},   {"mu_strategy", std::string("adaptive")},
          // Ipopt relaxes bounds by 1e-8 by default, which moves degenerate QP optima by ~1e-5.
          {"bound_relax_factor", 0.0}};
}

namespace {
// Debian's Ipopt solves its linear systems with sequential MUMPS, whose Fortran state is global:
// two threads inside Ipopt at once crash the process (SIGSEGV in dmumps, or MPI_ABORT). Every
// Ipopt call therefore holds this lock; parallel runs using Ipopt serialise on it.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

QpResult solve_qp_ipopt(const DenseQp& qp, const IpoptOptions& options, const Eigen::VectorXd& x0) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  QpResult result;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  for (const auto& [name, value] : options) {
    bool set = false;
    if (const int* i = std::get_if<int>(&value)) set = app->Options()->SetIntegerValue(name, *i);
    else if (const double* d = std::get_if<double>(&value)) set = app->Options()->SetNumericValue(name, *d);
    else set = app->Options()->SetStringValue(name, std::get<std::string>(value));
    if (!set) {
      result.status = QpStatus::kNumericalError;
      result.message = "Invalid_Option: " + name;
      return result;
    }
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = QpStatus::kNumericalError;
    result.message = "Ipopt initialisation failed";
    return result;
  }
  Ipopt::SmartPtr<DenseQpNlp> nlp = new DenseQpNlp(qp, x0);
  const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(nlp);
  result.message = status_text(s);
  result.x = nlp->x_;
  result.objective = nlp->obj_;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: result.status = QpStatus::kOptimal; break;
    case Ipopt::Infeasible_Problem_Detected: result.status = QpStatus::kInfeasible; break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: result.status = QpStatus::kIterationLimit; break;
    default: result.status = QpStatus::kNumericalError; break;
  }
  if (result.x.size() != qp.num_variables()) result.x = Eigen::VectorXd::Zero(qp.num_variables());
  return result;
}

}  // namespace formbench
