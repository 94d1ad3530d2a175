#include "formbench/methods/method_config.hpp"

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/methods/method_registry.hpp"

namespace formbench {

MethodConfig parse_method_config(const YAML::Node& root, const std::string& file,
                                 std::shared_ptr<const std::set<std::string>> overridden) {
  YamlReader r(root, file, "", std::move(overridden));
  MethodConfig m;
  m.source_file = file;
  m.name = r.string("name");
  if (!is_safe_file_component(m.name) || m.name.find("__") != std::string::npos)
    r.fail("name", "must be a plain name usable in file names (no '/', '..' or '__'), got '" + m.name + "'");
  m.kind = r.choice("kind", method_kind_names());
  const MethodKind& kind = *find_method_kind(m.kind);
  m.observes_true_cost = kind.observes_true_cost;
  r.string("description", std::string());
  std::shared_ptr<MethodParameters> parameters = kind.parse(r);
  FieldReader fields(r);
  fields.field("fault_injection", parameters->faults);
  r.finish();
  m.resolved = r.resolved();
  m.parameters = std::move(parameters);
  return m;
}

MethodConfig load_method_config(const std::string& file,
                                const std::vector<std::pair<std::string, std::string>>& overrides) {
  YAML::Node root = load_yaml_file(file);
  auto overridden = std::make_shared<std::set<std::string>>();
  for (const auto& [k, v] : overrides) overridden->insert(apply_yaml_override(root, k, v));
  return parse_method_config(root, file, overridden);
}

}  // namespace formbench
