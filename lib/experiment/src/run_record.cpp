#include "formbench/experiment/run_record.hpp"

#include <stdexcept>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/json_fields.hpp"

namespace formbench {

void RunSpec::validate() const {
  if (!is_safe_file_component(id)) throw std::invalid_argument("unsafe run id '" + id + "' (not a safe file name)");
}

std::optional<double> RunRecord::mean(const std::string& cost) const {
  if (!ok()) return std::nullopt;
  const auto it = means.find(cost);
  return it == means.end() ? std::nullopt : std::optional<double>(it->second);
}

std::map<std::string, double> RunRecord::safety_counters() const {
  if (!ok()) return {};
  return {{"actuator", static_cast<double>(safety.actuator)},
          {"boundary", static_cast<double>(safety.boundary)},
          {"collision", static_cast<double>(safety.collision)},
          {"obstacle_crossings", static_cast<double>(obstacle_crossings)}};
}

void RunRecord::validate() const {
  for (const auto& [key, value] :
       {std::pair{"id", &id}, std::pair{"environment", &environment}, std::pair{"method", &method}})
    if (value->empty()) throw std::invalid_argument(std::string(key) + " must not be empty");
  if (true_cost.is_one("")) throw std::invalid_argument("true_cost must not be empty");
  if (!ok() && reason.empty()) throw std::invalid_argument("reason must say why the run failed");
}

void set_run_identity(RunRecord& r, const RunSpec& spec) {
  r.id = spec.id;
  r.environment = spec.environment_name;
  r.method = spec.method_name;
  r.true_cost = spec.true_cost;
  r.trial = spec.trial;
  r.seed = spec.seed;
}

RunRecord make_run_record(const RunSpec& spec, const TrialResult& result) {
  RunRecord r;
  set_run_identity(r, spec);
  r.status = result.status;
  r.reason = result.reason;
  r.steps = result.steps;
  if (!result.ok()) return r;
  for (const auto& [name, value] : result.means) r.means[name] = value;
  r.obstacle_crossings = result.obstacle_crossings;
  r.safety = {result.safety.boundary, result.safety.collision, result.safety.actuator};
  r.leader = {result.leader_waypoint, result.leader_laps};
  for (Eigen::Index i = 0; i < result.final_poses.cols(); ++i)
    r.final_poses.push_back({result.final_poses(0, i), result.final_poses(1, i), result.final_poses(2, i)});
  r.method_summary = result.method_summary;
  return r;
}

namespace {
/// A summary as a record stores it: written by the method kind, read back unchanged.
class StoredMethodSummary final : public MethodSummary {
 public:
  explicit StoredMethodSummary(nlohmann::json stored) : stored_(std::move(stored)) {}
  nlohmann::json to_json() const override { return stored_; }
  std::string brief() const override { return "summary as recorded"; }

 private:
  nlohmann::json stored_;
};

template <class T>
nlohmann::json write(T value) {
  nlohmann::json out = nlohmann::json::object();
  FieldWriter writer(out);
  value.serialize(writer);
  return out;
}
}  // namespace

void to_json(nlohmann::json& out, const std::shared_ptr<const MethodSummary>& summary) {
  out = summary ? summary->to_json() : nlohmann::json::object();
}

void from_json(const nlohmann::json& in, std::shared_ptr<const MethodSummary>& summary) {
  if (!in.is_object()) throw std::invalid_argument("method_summary must be an object");
  summary = std::make_shared<StoredMethodSummary>(in);
}

nlohmann::json to_json(const RunRecord& record) { return write(record); }

RunRecord run_record_from_json(const nlohmann::json& stored, const std::string& file) {
  RunRecord r;
  JsonFieldReader::read_into(stored, file, "", r);
  return r;
}

nlohmann::json to_json(const RunTiming& timing) { return write(timing); }

RunTiming run_timing_from_json(const nlohmann::json& stored, const std::string& file) {
  RunTiming t;
  JsonFieldReader::read_into(stored, file, "", t);
  return t;
}

}  // namespace formbench
