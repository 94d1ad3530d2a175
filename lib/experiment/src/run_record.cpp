#include "formbench/experiment/run_record.hpp"

#include <stdexcept>

#include "formbench/methods/trial_result.hpp"

namespace formbench {

nlohmann::json to_json(const RunSpec& s) {
  return {{"id", s.id},           {"environment", s.environment_name}, {"method", s.method_name},
          {"true_cost", s.true_cost}, {"trial", s.trial},                 {"seed", s.seed}};
}

RunOutcome run_outcome_from_json(const nlohmann::json& r) {
  RunOutcome o;
  try {
    o.id = r.at("id").get<std::string>();
    o.environment = r.at("environment").get<std::string>();
    o.method = r.at("method").get<std::string>();
    o.true_cost = r.at("true_cost").get<std::string>();
    o.trial = r.at("trial").get<int>();
    const std::optional<RunStatus> status = run_status_from_string(r.at("status").get<std::string>());
    if (!status) throw std::runtime_error("status must be ok or failed");
    o.ok = *status == RunStatus::kOk;
    o.reason = r.value("reason", std::string());
    if (r.contains("seed") && r["seed"].is_number_unsigned()) o.seed = r["seed"].get<std::uint64_t>();
    if (o.ok) {
      o.means = r.at("means");
      if (const auto s = r.find("safety"); s != r.end() && s->is_object())
        for (const auto& [name, value] : s->items())
          if (value.is_number()) o.safety[name] = value.get<double>();
      if (const auto c = r.find("obstacle_crossings"); c != r.end() && c->is_number())
        o.safety["obstacle_crossings"] = c->get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed run record: ") + e.what());
  }
  return o;
}

}  // namespace formbench
