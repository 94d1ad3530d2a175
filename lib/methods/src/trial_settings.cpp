#include "formbench/methods/trial_settings.hpp"

namespace formbench {

TrialSettings parse_trial_settings(YamlReader& experiment) {
  TrialSettings s;
  FieldReader fields(experiment);
  s.serialize(fields);
  return s;
}

}  // namespace formbench
