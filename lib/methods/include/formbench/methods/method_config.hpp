#pragma once
// MethodConfig: one formation system as configured in configs/methods/<name>.yaml.
// kind selects the system's entry in the method registry (method_registry.hpp), which reads the
// kind's sections into its own typed parameters.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace formbench {

struct MethodParameters;  // method_parameters.hpp

struct MethodConfig {
  std::string name;          ///< label in tables and run ids ("FP-AW"); a safe file-name component
  std::string kind;          ///< one of method_kind_names()
  std::string description;   ///< free text
  bool observes_true_cost = false;  ///< FP-AW: runs once per true cost
  std::string source_file;
  std::shared_ptr<const MethodParameters> parameters;  ///< the kind's (its registry entry reads them)
};

/// The method document's resolved form: name, kind, description, the kind's sections as its
/// registry entry writes them and fault_injection, every default that applied included. It reads
/// back (parse_method_config) as the same config.
nlohmann::json to_json(const MethodConfig& config);

/// Parse a method config document. `overridden` lists dotted paths (relative to the method
/// document) set from the command line, so their errors point at --set. Throws InputError.
MethodConfig parse_method_config(const YAML::Node& root, const std::string& file,
                                 std::shared_ptr<const std::set<std::string>> overridden = nullptr);

/// Load and parse a method config file (with optional key=value overrides of its own keys).
MethodConfig load_method_config(const std::string& file,
                                const std::vector<std::pair<std::string, std::string>>& overrides = {});

}  // namespace formbench
