#pragma once
// The method registry: one entry per kind of formation system (fp-aw, fp, fs, af, and any
// extension). An entry owns everything kind-specific: its description, whether it observes a
// true cost, how its sections are read from a method config and written to the resolved config
// (its own parameter struct with one field list, defaults and validation) and how a method is
// built for a trial. No code outside the registry dispatches on a kind's name.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/core/random.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// What a method is built from at the start of a trial.
struct MethodContext {
  const Scene& scene;
  const TrialSettings& settings;
  const std::string& observed_true_cost;  ///< "" for kinds that observe none
  Rng& rng;  ///< the run's generator (FP draws its weights from it, FP-AW its redraws)
};

struct CertificateSettings;  // certificate_settings.hpp
struct PlanningParameters;   // planning_parameters.hpp
using ConfigOverrides = std::vector<std::pair<std::string, std::string>>;  ///< key.path=value, as --set

/// A configuration of the kind that `formbench bench` times (lib/bench, docs/performance.md).
struct MethodBenchCase {
  std::string label;   ///< its row in the report and the JSON: "FP-AW (exact)", "FS"
  std::string config;  ///< a method file of configs/methods
  ConfigOverrides overrides;
  bool allocates_by_design = false;  ///< reported beside the no-allocation target, not held to it (Ipopt)
  bool times_planner = false;        ///< the planner section times its Adam plan and weight fits
  bool times_certificate = false;    ///< the certificate section times its barrier certificate
  double step_target_steps_per_s = 0.0;  ///< > 0: its step alone is timed and held to this on one core
};

/// A configuration the scaling section times for teams of 4 to 50 agents.
struct MethodScalingCase {
  std::string label;
  std::string config;  ///< a method file of configs/methods
  ConfigOverrides overrides;
  ConfigOverrides large_team_overrides;        ///< added for teams other than the box's 4 agents
  double large_team_target_steps_per_s = 0.0;  ///< > 0: held to this at the large team on one core
};

/// What the bench needs of a kind: its cases, and where its parameters keep the parts it times.
struct MethodBench {
  std::vector<MethodBenchCase> cases;
  std::vector<MethodScalingCase> scaling;
  /// The certificate settings of parameters of this kind (nullptr: the kind has none).
  const CertificateSettings* (*certificate)(const MethodParameters& parameters) = nullptr;
  /// The planner settings of parameters of this kind (nullptr: it does not plan).
  const PlanningParameters* (*planning)(const MethodParameters& parameters) = nullptr;
};

struct MethodKind {
  std::string kind;  ///< the `kind:` of a method config
  std::string description;
  bool observes_true_cost = false;  ///< runs once per true cost of an experiment
  /// Reads the kind's sections of a method document (everything but name, kind, description and
  /// fault_injection); `document` is finished by the caller. Throws InputError.
  std::shared_ptr<MethodParameters> (*parse)(YamlReader& document) = nullptr;
  /// Builds the method for one trial. Throws std::invalid_argument when the scene does not suit.
  std::unique_ptr<FormationMethod> (*make)(const MethodParameters& parameters,
                                           const MethodContext& context) = nullptr;
  /// Writes the kind's sections of `parameters` (what parse read, every default included) into
  /// the method's resolved config `document`.
  void (*write)(const MethodParameters& parameters, nlohmann::json& document) = nullptr;
  MethodBench bench{};  ///< empty: `formbench bench` does not time the kind
};

/// parse and write of a kind whose parameter struct P lists its sections of the method document in
/// one serialize(Archive&): P's field list read from `document` (starting from `initial`) and
/// validated, and written back.
template <class P>
std::shared_ptr<P> read_method_parameters(YamlReader& document, P initial = {}) {
  auto p = std::make_shared<P>(std::move(initial));
  FieldReader fields(document);
  p->serialize(fields);
  if constexpr (Validatable<P>) validate_at(*p, document);
  return p;
}
template <class P>
void write_method_parameters(const MethodParameters& parameters, nlohmann::json& document) {
  P copy = dynamic_cast<const P&>(parameters);
  FieldWriter fields(document);
  copy.serialize(fields);
}

/// Every registered kind: fp-aw, fp, fs, af, then extensions in registration order.
const std::vector<MethodKind>& method_registry();
/// Adds an extension (call it from a static initialiser). Throws std::invalid_argument on a
/// duplicate or empty kind or a missing function (parse, make and write). Returns true so it can initialise a bool.
bool register_method_kind(MethodKind kind);
/// The entry of `kind`, or nullptr.
const MethodKind* find_method_kind(const std::string& kind);
/// The registered kinds' names, in registry order.
std::vector<std::string> method_kind_names();

}  // namespace formbench

namespace formbench {
struct MethodConfig;  // method_config.hpp
/// Build `config`'s method through its kind's entry. Throws std::invalid_argument for a config
/// without parameters or of an unregistered kind.
std::unique_ptr<FormationMethod> make_method(const MethodConfig& config, const MethodContext& context);
}  // namespace formbench
