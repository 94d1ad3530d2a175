#include "formbench/bench/bench_plan.hpp"

#include <algorithm>
#include <stdexcept>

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

nlohmann::json to_json(const BenchPlan& p) {
  return {{"repeats", p.repeats},
          {"trial_steps", p.trial_steps},
          {"allocation_warmup_steps", p.allocation_warmup_steps},
          {"allocation_measured_steps", p.allocation_measured_steps},
          {"certificate_robots", p.certificate_robots},
          {"certificate_calls", p.certificate_calls},
          {"plan_calls", p.plan_calls},
          {"fit_samples", p.fit_samples},
          {"exact_fit_calls", p.exact_fit_calls},
          {"ipopt_fit_calls", p.ipopt_fit_calls},
          {"scaling_agents", p.scaling_agents},
          {"scaling_steps", p.scaling_steps},
          {"experiment_config", p.experiment_config.string()},
          {"sections", p.sections}};
}

bool BenchPlan::wants(const std::string& section) const {
  return std::find(sections.begin(), sections.end(), section) != sections.end();
}

}  // namespace formbench
