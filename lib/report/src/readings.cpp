#include "formbench/report/readings.hpp"

#include <algorithm>

#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"

namespace formbench {
namespace {

/// The value at `path` ("planner/adam/iterations") as text, "" when any key is missing.
std::string text_at(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json::json_pointer pointer("/" + path);
  if (!j.contains(pointer)) return "";
  const nlohmann::json& v = j.at(pointer);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return v.dump();
}

std::string neighbours_text(const nlohmann::json& basis) {
  const std::string kind = text_at(basis, "neighbours/kind");
  if (kind == "within_radius") return kind + " " + text_at(basis, "neighbours/radius_m") + " m";
  if (kind == "nearest") return kind + " k = " + text_at(basis, "neighbours/k");
  return kind;
}

/// "scalar leaves" of an object as dotted names; lists of scalars joined by ", ".
void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    const nlohmann::json& v = it.value();
    if (v.is_object()) {
      flatten(v, name, out);
    } else if (v.is_array()) {
      out.emplace_back(name, join(v, ", ", [](const nlohmann::json& e) { return e.is_string() ? e.get<std::string>() : e.dump(); }));
    } else {
      out.emplace_back(name, v.is_string() ? v.get<std::string>() : v.dump());
    }
  }
}

}  // namespace

Readings readings_of(const nlohmann::json& config, const std::string& manifest_file) {
  if (!config.is_object() || !config.contains("methods") || !config["methods"].is_array())
    throw InputError({manifest_file}, "config.methods", "missing or not a list: the manifest records no resolved config");
  Readings r;
  std::vector<const nlohmann::json*> methods;
  for (const nlohmann::json& m : config["methods"]) {
    if (!m.is_object() || !m.contains("config") || !m["config"].is_object())
      throw InputError({manifest_file}, "config.methods[].config", "missing or not an object");
    methods.push_back(&m["config"]);
    r.methods.push_back(text_at(m["config"], "name"));
  }
  auto add_row = [&](const std::string& name, auto&& value_of) {
    ReadingRow row{name, {}};
    for (const nlohmann::json* m : methods) row.values.push_back(value_of(*m));
    if (std::any_of(row.values.begin(), row.values.end(), [](const std::string& v) { return !v.empty(); }))
      r.rows.push_back(std::move(row));
  };
  add_row("kind", [](const nlohmann::json& m) { return text_at(m, "kind"); });
  // The basis functions in the order the first planning method lists them.
  std::vector<std::string> basis_names;
  for (const nlohmann::json* m : methods)
    if (m->contains("planner") && (*m)["planner"].contains("basis") && (*m)["planner"]["basis"].is_array())
      for (const nlohmann::json& b : (*m)["planner"]["basis"]) {
        const std::string name = text_at(b, "name");
        if (std::find(basis_names.begin(), basis_names.end(), name) == basis_names.end()) basis_names.push_back(name);
      }
  for (const std::string& basis : basis_names)
    add_row("f " + basis + ": neighbours, zeta [1/m2]", [&](const nlohmann::json& m) -> std::string {
      if (!m.contains("planner") || !m["planner"].contains("basis") || !m["planner"]["basis"].is_array()) return "";
      for (const nlohmann::json& b : m["planner"]["basis"])
        if (text_at(b, "name") == basis) return neighbours_text(b) + ", " + text_at(b, "zeta_per_m2");
      return "";
    });
  add_row("weight fit", [](const nlohmann::json& m) { return text_at(m, "adaptive_weights/fit"); });
  add_row("validation point (Algorithm 1, line 11)",
          [](const nlohmann::json& m) { return text_at(m, "adaptive_weights/validation"); });
  add_row("weight floor", [](const nlohmann::json& m) { return text_at(m, "adaptive_weights/weight_lower_bound"); });
  add_row("static weights", [](const nlohmann::json& m) { return text_at(m, "static_weights/weights"); });
  add_row("Adam: iterations, stop at [m]", [](const nlohmann::json& m) -> std::string {
    const std::string n = text_at(m, "planner/adam/iterations");
    return n.empty() ? n : n + ", " + text_at(m, "planner/adam/tolerance_m");
  });
  add_row("box half-size [m]", [](const nlohmann::json& m) -> std::string {
    const std::string l = text_at(m, "box/half_length_m");
    return l.empty() ? l : l + " x " + text_at(m, "box/half_width_m") + ", " + text_at(m, "box/orientation");
  });
  add_row("barrier certificate", [](const nlohmann::json& m) { return text_at(m, "barrier_certificate/enabled"); });
  if (config.contains("experiment") && config["experiment"].is_object()) {
    nlohmann::json experiment = config["experiment"];
    // File lists and the output folder say where, not how: the provenance names them.
    for (const char* key : {"environments", "methods", "output", "name"}) experiment.erase(key);
    flatten(experiment, "", r.experiment);
  }
  return r;
}

}  // namespace formbench
