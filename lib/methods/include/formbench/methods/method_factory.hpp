#pragma once
// The one factory that builds a FormationMethod from its config (architecture.md §7.1).
#include <memory>
#include <string>

#include "formbench/core/random.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// `observed_true_cost` is the cost FP-AW observes ("" for methods that observe none); `rng`
/// is the run's generator (FP draws its weights from it, FP-AW its Algorithm 1 redraws).
std::unique_ptr<FormationMethod> make_method(const MethodConfig& config, const Scene& scene,
                                             const TrialSettings& settings,
                                             const std::string& observed_true_cost, Rng& rng);

}  // namespace formbench
