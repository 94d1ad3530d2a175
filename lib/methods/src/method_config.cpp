#include "formbench/methods/method_config.hpp"

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/methods/method_registry.hpp"

namespace formbench {

namespace {
/// The keys of every method document, whatever its kind (the kind's sections are its entry's).
template <class Archive>
void common_method_keys(Archive& a, MethodConfig& m, FaultInjection& faults) {
  a.required_field("name", m.name);
  a.required_field("kind", m.kind, method_kind_names());
  a.field("description", m.description);
  a.field("fault_injection", faults);
}
}  // namespace

MethodConfig parse_method_config(const YAML::Node& root, const std::string& file,
                                 std::shared_ptr<const std::set<std::string>> overridden) {
  YamlReader r(root, file, "", std::move(overridden));
  MethodConfig m;
  m.source_file = file;
  FaultInjection faults;
  FieldReader fields(r);
  common_method_keys(fields, m, faults);
  if (!is_safe_file_component(m.name) || m.name.find("__") != std::string::npos)
    r.fail("name", "must be a plain name usable in file names (no '/', '..' or '__'), got '" + m.name + "'");
  const MethodKind& kind = *find_method_kind(m.kind);
  m.observes_true_cost = kind.observes_true_cost;
  std::shared_ptr<MethodParameters> parameters = kind.parse(r);
  parameters->faults = faults;
  r.finish();
  m.parameters = std::move(parameters);
  return m;
}

nlohmann::json to_json(const MethodConfig& config) {
  if (!config.parameters) throw std::invalid_argument("method '" + config.name + "' has no parameters");
  const MethodKind* kind = find_method_kind(config.kind);
  if (!kind) throw std::invalid_argument("unknown method kind '" + config.kind + "'");
  nlohmann::json out = nlohmann::json::object();
  MethodConfig m = config;
  FaultInjection faults = config.parameters->faults;
  FieldWriter fields(out);
  common_method_keys(fields, m, faults);
  kind->write(*config.parameters, out);
  return out;
}

MethodConfig load_method_config(const std::string& file,
                                const std::vector<std::pair<std::string, std::string>>& overrides) {
  YAML::Node root = load_yaml_file(file);
  auto overridden = std::make_shared<std::set<std::string>>();
  for (const auto& [k, v] : overrides) overridden->insert(apply_yaml_override(root, k, v));
  return parse_method_config(root, file, overridden);
}

}  // namespace formbench
