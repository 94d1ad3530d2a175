#pragma once
// Ipopt adapter for DenseQp. Ipopt's types stay inside the .cpp (linked PRIVATE), so users of
// this header need neither Ipopt's headers nor its flags.
#include <map>
#include <string>
#include <variant>

#include "formbench/solvers/dense_qp.hpp"

namespace formbench {

/// Ipopt options by name, as Ipopt spells them (tol, max_iter, print_level, ...).
using IpoptOptions = std::map<std::string, std::variant<int, double, std::string>>;

/// Defaults used when a config gives none: quiet, tight tolerance, bounded iterations.
IpoptOptions default_ipopt_options();

/// Solve `qp` with Ipopt from the starting point `x0` (size n, or empty for zeros).
/// The status maps Ipopt's return code (kept verbatim in `message`) onto QpStatus.
/// Safe to call from several threads: calls are serialised (Debian's MUMPS is not re-entrant).
QpResult solve_qp_ipopt(const DenseQp& qp, const IpoptOptions& options,
                        const Eigen::VectorXd& x0 = Eigen::VectorXd());

}  // namespace formbench
