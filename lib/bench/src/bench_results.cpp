#include "formbench/bench/bench_results.hpp"

#include <cctype>

#include "formbench/core/fields.hpp"

namespace formbench {
namespace {

nlohmann::json to_json(const MethodsSection& s) {
  nlohmann::json out = {{"scene", s.scene}, {"robots", s.robots}, {"steps", s.steps},
                        {"seed", s.seed},   {"cases", nlohmann::json::array()}};
  for (const MethodTiming& c : s.cases) out["cases"].push_back(FieldWriter::to_json_fields(c));
  if (s.step_kernel) {
    // Keyed by the case: "fs_step_kernel" for FS.
    out[bench_case_id(s.cases[s.step_kernel->case_index].label) + "_step_kernel"] = {{"steps_per_s", to_json(s.step_kernel->steps_per_s)},
                                 {"us_per_step", s.step_kernel->us_per_step}};
  }
  return out;
}

nlohmann::json to_json(const AllocationsSection& s) {
  nlohmann::json out = {{"available", s.available},
                        {"warmup_steps", s.warmup_steps},
                        {"measured_steps", s.measured_steps},
                        {"cases", nlohmann::json::array()}};
  for (const AllocationCase& c : s.cases) out["cases"].push_back(to_json(c.counts));
  if (!s.note.empty()) out["note"] = s.note;
  return out;
}

nlohmann::json to_json(const CertificateSection& s) { return FieldWriter::to_json_fields(s); }

nlohmann::json to_json(const PlannerSection& s) { return FieldWriter::to_json_fields(s); }

nlohmann::json to_json(const ScalingSection& s) {
  nlohmann::json out = {{"steps", s.steps},
                        {"scene_seed", s.scene_seed},
                        {"entities_rule", s.entities_rule},
                        {"sizes", nlohmann::json::array()},
                        {"fits", nlohmann::json::array()}};
  for (const ScalingSize& size : s.sizes) {
    nlohmann::json row = {{"agents", size.agents},
                          {"robots", size.robots},
                          {"threats", size.threats},
                          {"obstacles", size.obstacles},
                          {"cases", nlohmann::json::array()}};
    for (const ScalingCase& c : size.cases) {
      nlohmann::json shares = nlohmann::json::object();
      for (const auto& [phase, share] : c.shares.named()) shares[phase] = share;
      nlohmann::json entry = {{"label", c.label},
                              {"kind", c.kind},
                              {"steps_per_s", to_json(c.steps_per_s)},
                              {"us_per_step", c.us_per_step},
                              {"profile_shares", shares},
                              {"dominant", c.shares.largest().first}};
      if (c.adam_iterations)
        entry["adam_iterations"] = {
            {"mean", c.adam_iterations->mean}, {"p95", c.adam_iterations->p95}, {"max", c.adam_iterations->max}};
      row["cases"].push_back(entry);
    }
    out["sizes"].push_back(row);
  }
  for (const ScalingFit& f : s.fits)
    out["fits"].push_back({{"label", f.label}, {"exponent", f.fit.exponent}, {"log_coefficient", f.fit.log_coefficient}});
  return out;
}

nlohmann::json to_json(const ExperimentSection& e) { return FieldWriter::to_json_fields(e); }

nlohmann::json to_json(const BenchTarget& t) {
  return {{"id", t.id},
          {"target", t.target},
          {"measured", t.measured},
          {"met", t.met ? nlohmann::json(*t.met) : nlohmann::json(nullptr)},
          {"note", t.note}};
}

}  // namespace

std::string bench_case_id(const std::string& label) {
  std::string id;
  for (char c : label) id += c == '-' || c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return id;
}

nlohmann::json to_json(const BenchResults& r) {
  nlohmann::json out;
  out["schema"] = "formbench.bench/1";
  out["machine"] = to_json(r.machine);
  out["options"] = {{"quick", r.quick}, {"seed", r.seed}, {"root", r.root.string()}};
  out["plan"] = to_json(r.plan);
  if (r.methods) out["methods"] = to_json(*r.methods);
  if (r.allocations) out["allocations"] = to_json(*r.allocations);
  if (r.certificate) out["certificate"] = to_json(*r.certificate);
  if (r.planner) out["planner"] = to_json(*r.planner);
  if (r.scaling) out["scaling"] = to_json(*r.scaling);
  if (r.experiment) out["experiment"] = to_json(*r.experiment);
  out["targets"] = nlohmann::json::array();
  for (const BenchTarget& t : r.targets) out["targets"].push_back(to_json(t));
  if (!r.command.empty()) out["command"] = r.command;
  return out;
}

}  // namespace formbench
