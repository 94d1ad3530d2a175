#include "formbench/experiment/experiment_config.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/random.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/costs/true_costs.hpp"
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
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {


fs::path resolve_relative(const fs::path& base_file, const std::string& p) {
  const fs::path path(p);
  if (path.is_absolute()) return path;
  return (base_file.parent_path() / path).lexically_normal();
}

}  // namespace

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
  e.name = r.string("name");
  if (!is_safe_file_component(e.name)) r.fail("name", "must be a plain name usable as a file name");
  e.seed = static_cast<std::uint64_t>(r.integer("seed", 0, (1LL << 62)));
  e.steps = static_cast<int>(r.integer("steps", 1, 10'000'000));
  e.trials = static_cast<int>(r.integer("trials", 1, 100'000));
  e.true_costs = r.strings("true_costs");
  if (e.true_costs.empty()) r.fail("true_costs", "needs at least one true cost");
  for (std::size_t i = 0; i < e.true_costs.size(); ++i) {
    const std::string& c = e.true_costs[i];
    const std::vector<std::string> known = true_cost_names();
    if (std::find(known.begin(), known.end(), c) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      r.fail("true_costs", "unknown true cost '" + c + "' (known: " + list + ")");
    }
    if (std::find(e.true_costs.begin(), e.true_costs.begin() + i, c) != e.true_costs.begin() + i)
      r.fail("true_costs", "true cost '" + c + "' listed twice");
  }
  e.output = resolve_relative(file, r.string("output"));
  e.study_plan = r.string("study_plan", "");
  if (!e.study_plan.empty() && !is_safe_file_component(e.study_plan))
    r.fail("study_plan", "must be a plain digest (letters, digits, '-', '_', '.')");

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

  const std::vector<std::string> env_files = r.strings("environments");
  if (env_files.empty()) r.fail("environments", "needs at least one environment file");
  nlohmann::json scenes = nlohmann::json::array();
  for (std::size_t i = 0; i < env_files.size(); ++i) {
    const std::string& f = env_files[i];
    const fs::path p = resolve_relative(file, f);
    require_readable("environments", i, p);
    e.environments.push_back(load_scene(p));
    const Scene& s = e.environments.back();
    for (std::size_t k = 0; k + 1 < e.environments.size(); ++k)
      if (e.environments[k].name == s.name)
        r.fail("environments", "two environments are named '" + s.name + "' (" +
                                   e.environments[k].source_file + " and " + s.source_file + ")");
    scenes.push_back({{"file", f}, {"scene", scene_to_yaml(s)}});
  }

  const std::vector<std::string> method_files = r.strings("methods");
  if (method_files.empty()) r.fail("methods", "needs at least one method file");
  nlohmann::json methods = nlohmann::json::array();
  std::set<std::string> used_override_targets;
  for (std::size_t i = 0; i < method_files.size(); ++i) {
    const std::string& f = method_files[i];
    const fs::path p = resolve_relative(file, f);
    require_readable("methods", i, p);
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
    methods.push_back({{"file", f}, {"config", e.methods.back().resolved}});
  }
  for (const auto& [target, list] : method_overrides)
    if (!used_override_targets.count(target)) {
      std::string known;
      for (const auto& m : e.methods) known += (known.empty() ? "" : ", ") + m.name;
      throw InputError({}, "methods." + target + "." + list.front().first,
                       "no method named '" + target + "' in this experiment (known: " + known + ")");
    }

  e.trial = parse_trial_settings(r);
  r.finish();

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
  std::size_t env_len = 0, method_len = 0, cost_len = std::string(kAllTrueCosts).size();
  for (const Scene& s : e.environments) env_len = std::max(env_len, s.name.size());
  for (const MethodConfig& m : e.methods) method_len = std::max(method_len, m.name.size());
  for (const std::string& c : e.true_costs) cost_len = std::max(cost_len, c.size());
  const std::size_t longest_id = env_len + method_len + cost_len + 7 + std::to_string(e.trials - 1).size();
  if (longest_id > kMaxRunIdLength)
    r.fail(env_len >= method_len ? "environments" : "methods",
           "environment and method names make run ids of " + std::to_string(longest_id) +
               " characters, more than the " + std::to_string(kMaxRunIdLength) +
               " a file name allows here: shorten the names");
  e.resolved = {{"experiment", r.resolved()}, {"environments", scenes}, {"methods", methods}};
  e.digest = json_digest(e.resolved);
  return e;
}

std::vector<RunSpec> enumerate_runs(const Experiment& e) {
  std::vector<RunSpec> runs;
  for (std::size_t ei = 0; ei < e.environments.size(); ++ei)
    for (std::size_t mi = 0; mi < e.methods.size(); ++mi) {
      const MethodConfig& m = e.methods[mi];
      std::vector<std::string> costs =
          m.observes_true_cost ? e.true_costs : std::vector<std::string>{kAllTrueCosts};
      for (const std::string& cost : costs)
        for (int k = 0; k < e.trials; ++k) {
          RunSpec s;
          s.environment = static_cast<int>(ei);
          s.method = static_cast<int>(mi);
          s.environment_name = e.environments[ei].name;
          s.method_name = m.name;
          s.true_cost = cost;
          s.trial = k;
          s.id = s.environment_name + "__" + s.method_name + "__" + cost + "__t" + std::to_string(k);
          s.seed = derive_seed(e.seed, {s.environment_name, s.method_name, cost, std::to_string(k)});
          runs.push_back(s);
        }
    }
  return runs;
}

}  // namespace formbench
