#include "formbench/bench/bench_plan.hpp"

#include <algorithm>
#include <stdexcept>

#include "formbench/core/fields.hpp"

namespace formbench {

const std::vector<std::string>& known_bench_sections() {
  static const std::vector<std::string> kSections = {"methods", "allocations", "certificate", "planner",
                                                     "scaling", "experiment"};
  return kSections;
}

void BenchOptions::validate() const {
  if (repeats < 0) throw std::invalid_argument("bench: repeats must be >= 1 (0 = the default), got " +
                                               std::to_string(repeats));
  const auto& known = known_bench_sections();
  for (const std::string& s : sections)
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::invalid_argument("bench: unknown section '" + s +
                                  "' (known: methods, allocations, certificate, planner, scaling, experiment)");
}

BenchPlan make_bench_plan(const BenchOptions& o) {
  o.validate();
  BenchPlan p;
  if (o.quick) {
    p.repeats = 3;
    p.trial_steps = 600;
    p.certificate_calls = 500;
    p.plan_calls = 50;
    p.exact_fit_calls = 500;
    p.ipopt_fit_calls = 10;
    p.allocation_measured_steps = 500;
    p.scaling_steps = 200;
    p.experiment_config = "configs/smoke.yaml";
  }
  if (o.repeats > 0) p.repeats = o.repeats;
  p.sections = o.sections.empty() ? known_bench_sections() : o.sections;
  return p;
}

nlohmann::json to_json(const BenchPlan& p) { return FieldWriter::to_json_fields(p); }

bool BenchPlan::wants(const std::string& section) const {
  return std::find(sections.begin(), sections.end(), section) != sections.end();
}

}  // namespace formbench
