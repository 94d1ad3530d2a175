#include "formbench/methods/trial_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

void InitialPerturbation::validate() const {
  if (!(position_m >= 0.0 && position_m <= 0.05))
    throw std::invalid_argument("position_m must lie in [0, 0.05], got " + std::to_string(position_m));
  if (!(heading_rad >= 0.0 && heading_rad <= 3.2))
    throw std::invalid_argument("heading_rad must lie in [0, 3.2], got " + std::to_string(heading_rad));
}

TrialSettings parse_trial_settings(YamlReader& experiment) {
  TrialSettings s;
  FieldReader fields(experiment);
  s.serialize(fields);
  return s;
}

}  // namespace formbench
