#include "formbench/methods/method_factory.hpp"

#include <cmath>
#include <stdexcept>

#include "formbench/methods/method_parameters.hpp"
#include "planning_method.hpp"
#include "shape_method.hpp"

namespace formbench {

namespace {
/// Uniform on the probability simplex: normalised i.i.d. exponentials (Dirichlet(1, ..., 1)).
Eigen::VectorXd uniform_simplex(int n, Rng& rng) {
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) {
    double u = rng.uniform01();
    while (u <= 0.0) u = rng.uniform01();
    w[i] = -std::log(u);
  }
  return w / w.sum();
}
}  // namespace

std::unique_ptr<FormationMethod> make_method(const MethodConfig& config, const Scene& scene,
                                             const TrialSettings& settings,
                                             const std::string& observed_true_cost, Rng& rng) {
  if (!config.parameters) throw std::invalid_argument("method '" + config.name + "' has no parameters");
  const MethodParameters& p = *config.parameters;
  const int n = static_cast<int>(p.basis.size());
  if (config.kind == "fp-aw") {
    if (observed_true_cost.empty())
      throw std::invalid_argument("method '" + config.name + "' (fp-aw) needs the true cost it observes");
    Eigen::VectorXd w = p.initial_weights ? Eigen::Map<const Eigen::VectorXd>(p.initial_weights->data(), n).eval()
                                          : Eigen::VectorXd::Constant(n, 1.0 / n);
    return std::make_unique<PlanningMethod>(p, scene, settings, observed_true_cost, w, Rng(rng.next_u64()));
  }
  if (config.kind == "fp") {
    Eigen::VectorXd w = p.static_weights ? Eigen::Map<const Eigen::VectorXd>(p.static_weights->data(), n).eval()
                                         : uniform_simplex(n, rng);
    return std::make_unique<PlanningMethod>(p, scene, settings, "", w, Rng(rng.next_u64()));
  }
  if (config.kind == "fs")
    return std::make_unique<ShapeMethod>(ShapeMethod::Kind::kFixedShape, p, scene, settings.robotarium);
  if (config.kind == "af")
    return std::make_unique<ShapeMethod>(ShapeMethod::Kind::kAffine, p, scene, settings.robotarium);
  throw std::invalid_argument("unknown method kind '" + config.kind + "'");
}

}  // namespace formbench
