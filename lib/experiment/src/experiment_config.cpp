#include "formbench/experiment/experiment_config.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/field_error.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/printf_text.hpp"
#include "formbench/core/random.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/experiment/manifest.hpp"
#include "formbench/methods/method_registry.hpp"
#include "formbench/scene/scene_io.hpp"

namespace formbench {
namespace fs = std::filesystem;

std::pair<std::string, std::string> parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({}, "--set", "expected key.path=value, got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string json_digest(const nlohmann::json& value) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : value.dump()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return printf_text("%016llx", static_cast<unsigned long long>(h));
}

namespace {


fs::path resolve_relative(const fs::path& base_file, const std::string& p) {
  const fs::path path(p);
  if (path.is_absolute()) return path;
  return (base_file.parent_path() / path).lexically_normal();
}

}  // namespace

void Experiment::validate() const {
  if (!is_safe_file_component(name)) throw FieldError("name", "must be a plain name usable as a file name");
  if (seed > (std::uint64_t{1} << 62))
    throw FieldError("seed", "must lie in [0, " + std::to_string(std::uint64_t{1} << 62) + "], got " + std::to_string(seed));
  check_range("steps", steps, ValueRange::between(1, 10'000'000));
  check_range("trials", trials, ValueRange::between(1, 100'000));
  if (true_costs.empty()) throw FieldError("true_costs", "needs at least one true cost");
  const std::vector<std::string> known = true_cost_names();
  for (std::size_t i = 0; i < true_costs.size(); ++i) {
    const std::string& c = true_costs[i];
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw FieldError("true_costs", "names an unknown true cost '" + c + "' (known: " + join(known) + ")");
    if (std::find(true_costs.begin(), true_costs.begin() + i, c) != true_costs.begin() + i)
      throw FieldError("true_costs", "has true cost '" + c + "' listed twice");
  }
  if (environment_files.empty()) throw FieldError("environments", "needs at least one environment file");
  if (method_files.empty()) throw FieldError("methods", "needs at least one method file");
  if (!study_plan.empty() && !is_safe_file_component(study_plan))
    throw FieldError("study_plan", "must be a plain digest (letters, digits, '-', '_', '.')");
}

Experiment load_experiment(const fs::path& file, const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml_file(file);
  // Split overrides: "methods.<name>.<key...>" go to that method, the rest to the experiment.
  auto experiment_overridden = std::make_shared<std::set<std::string>>();
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> method_overrides;
  for (const std::string& text : overrides) {
    auto [key, value] = parse_override(text);
    if (key.rfind("methods.", 0) == 0) {
      const std::string rest = key.substr(8);
      const auto dot = rest.find('.');
      if (dot == std::string::npos || dot == 0)
        throw InputError({}, key, "expected methods.<method name>.<key>");
      method_overrides[rest.substr(0, dot)].push_back({rest.substr(dot + 1), value});
      continue;
    }
    experiment_overridden->insert(apply_yaml_override(root, key, value));
  }

  Experiment e;
  e.source_file = file.string();
  YamlReader r(root, file.string(), "", experiment_overridden);
  FieldReader::read_into(r, e);
  e.output_folder = resolve_relative(file, e.output);
  e.output = relative_to_folder(e.output_folder, file.parent_path());

  // A referenced file that cannot be read is reported at the experiment's line naming it, with
  // the path it resolved to: the file itself has no line to point at.
  auto require_readable = [&](const std::string& key, std::size_t index, const fs::path& p) {
    const std::string problem = unreadable_file_reason(p);
    if (problem.empty()) return;
    const std::string field = key + "[" + std::to_string(index) + "]";
    SourceLocation at{file.string(), 0, 0};
    const YAML::Node& croot = root;
    if (experiment_overridden->count(field)) {
      at = {"--set " + field, 0, 0};
    } else if (experiment_overridden->count(key)) {
      at = {"--set " + key, 0, 0};
    } else if (croot[key].IsSequence() && index < croot[key].size()) {
      at = source_location(file.string(), croot[key][index].Mark());
    }
    throw InputError(at, field, p.string() + ": " + problem);
  };

  // The resolved config names each file by its path from the experiment file's folder, however it
  // was given (an absolute --set): a manifest holds no path of the machine it was made on.
  const fs::path experiment_folder = file.parent_path();
  for (std::size_t i = 0; i < e.environment_files.size(); ++i) {
    const fs::path p = resolve_relative(file, e.environment_files[i]);
    require_readable("environments", i, p);
    e.environment_files[i] = relative_to_folder(p, experiment_folder);
    e.environments.push_back(load_scene(p));
    const Scene& s = e.environments.back();
    for (std::size_t k = 0; k + 1 < e.environments.size(); ++k)
      if (e.environments[k].name == s.name)
        r.fail("environments", "two environments are named '" + s.name + "' (" +
                                   e.environments[k].source_file + " and " + s.source_file + ")");
  }

  std::set<std::string> used_override_targets;
  for (std::size_t i = 0; i < e.method_files.size(); ++i) {
    const fs::path p = resolve_relative(file, e.method_files[i]);
    require_readable("methods", i, p);
    e.method_files[i] = relative_to_folder(p, experiment_folder);
    // The method's name decides which overrides apply, so peek at it before parsing.
    YAML::Node doc = load_yaml_file(p);
    const YAML::Node& cdoc = doc;
    std::string name = cdoc["name"].IsDefined() && cdoc["name"].IsScalar() ? cdoc["name"].Scalar() : "";
    auto overridden = std::make_shared<std::set<std::string>>();
    if (auto it = method_overrides.find(name); it != method_overrides.end()) {
      for (const auto& [key, value] : it->second) {
        overridden->insert(apply_yaml_override(doc, key, value));
      }
      used_override_targets.insert(name);
    }
    e.methods.push_back(parse_method_config(doc, p.string(), overridden));
    for (std::size_t k = 0; k + 1 < e.methods.size(); ++k)
      if (e.methods[k].name == e.methods.back().name)
        r.fail("methods", "two methods are named '" + e.methods.back().name + "'");
  }
  for (const auto& [target, list] : method_overrides)
    if (!used_override_targets.count(target))
      throw InputError({}, "methods." + target + "." + list.front().first,
                       "no method named '" + target + "' in this experiment (known: " +
                           join(e.methods, ", ", [](const MethodConfig& m) { return m.name; }) + ")");

  // Every method must suit every environment (FS's shape and AF's stress design depend on the
  // team size): build each pair once, so a mismatch is an input error before any run is written.
  for (std::size_t i = 0; i < e.methods.size(); ++i) {
    const MethodConfig& m = e.methods[i];
    for (const Scene& s : e.environments) {
      Rng scratch(0);
      const std::string observed = m.observes_true_cost ? e.true_costs.front() : std::string();
      try {
        (void)make_method(m, MethodContext{s, e.trial, observed, scratch});
      } catch (const std::invalid_argument& error) {
        const YAML::Node& croot = root;
        SourceLocation at{file.string(), 0, 0};
        if (croot["methods"].IsSequence() && i < croot["methods"].size())
          at = source_location(file.string(), croot["methods"][i].Mark());
        throw InputError(at, "methods[" + std::to_string(i) + "]",
                         "method '" + m.name + "' cannot run in environment '" + s.name + "' (" +
                             s.source_file + "): " + error.what());
      }
    }
  }

  // Run ids <env>__<method>__<cost>__t<k> become file names (plus ".json.tmp.<pid>.<n>" while
  // written): the longest must fit NAME_MAX (255) with room to spare.
  constexpr std::size_t kMaxRunIdLength = 200;
  std::size_t env_len = 0, method_len = 0, cost_len = CostSelector::every().run_word().size();
  for (const Scene& s : e.environments) env_len = std::max(env_len, s.name.size());
  for (const MethodConfig& m : e.methods) method_len = std::max(method_len, m.name.size());
  for (const std::string& c : e.true_costs) cost_len = std::max(cost_len, c.size());
  const std::size_t longest_id = env_len + method_len + cost_len + 7 + std::to_string(e.trials - 1).size();
  if (longest_id > kMaxRunIdLength)
    r.fail(env_len >= method_len ? "environments" : "methods",
           "environment and method names make run ids of " + std::to_string(longest_id) +
               " characters, more than the " + std::to_string(kMaxRunIdLength) +
               " a file name allows here: shorten the names");
  e.resolved = resolved_config(e);
  e.digest = config_digest_of(e.resolved);
  return e;
}

nlohmann::json resolved_config(const Experiment& e) {
  Experiment copy = e;
  nlohmann::json experiment = nlohmann::json::object();
  FieldWriter fields(experiment);
  copy.serialize(fields);
  nlohmann::json scenes = nlohmann::json::array(), methods = nlohmann::json::array();
  for (std::size_t i = 0; i < e.environments.size(); ++i)
    scenes.push_back({{"file", e.environment_files.at(i)}, {"scene", scene_to_yaml(e.environments[i])}});
  for (std::size_t i = 0; i < e.methods.size(); ++i)
    methods.push_back({{"file", e.method_files.at(i)}, {"config", to_json(e.methods[i])}});
  return {{"experiment", experiment}, {"environments", scenes}, {"methods", methods}};
}

std::string config_digest_of(const nlohmann::json& resolved) {
  nlohmann::json content = resolved;
  if (content.contains("experiment") && content["experiment"].is_object())
    for (const char* key : {"environments", "methods", "output"}) content["experiment"].erase(key);
  for (const char* list : {"environments", "methods"})
    if (content.contains(list) && content[list].is_array())
      for (nlohmann::json& entry : content[list])
        if (entry.is_object()) entry.erase("file");
  return json_digest(content);
}

std::vector<RunSpec> enumerate_runs(const Experiment& e) {
  std::vector<RunSpec> runs;
  for (std::size_t ei = 0; ei < e.environments.size(); ++ei)
    for (std::size_t mi = 0; mi < e.methods.size(); ++mi) {
      const MethodConfig& m = e.methods[mi];
      std::vector<CostSelector> costs;
      if (m.observes_true_cost)
        for (const std::string& c : e.true_costs) costs.push_back(CostSelector::one(c));
      else
        costs.push_back(CostSelector::every());
      for (const CostSelector& selector : costs)
        for (int k = 0; k < e.trials; ++k) {
          RunSpec s;
          s.environment = static_cast<int>(ei);
          s.method = static_cast<int>(mi);
          s.environment_name = e.environments[ei].name;
          s.method_name = m.name;
          s.true_cost = selector;
          const std::string cost = selector.run_word();  // as the run's id and seed spell it
          s.trial = k;
          s.id = s.environment_name + "__" + s.method_name + "__" + cost + "__t" + std::to_string(k);
          s.seed = derive_seed(e.seed, {s.environment_name, s.method_name, cost, std::to_string(k)});
          runs.push_back(s);
        }
    }
  return runs;
}

}  // namespace formbench
