#include "formbench/methods/trial_settings.hpp"

namespace formbench {

namespace {
template <typename Config>
void validate_at(const Config& c, const YamlReader& r) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    r.fail_section(e.what());
  }
}
}  // namespace

TrialSettings parse_trial_settings(YamlReader& experiment) {
  TrialSettings s;
  YamlReader leader = experiment.child("leader", true);
  s.leader.gain = leader.number("gain", s.leader.gain);
  s.leader.speed_limit_m_s = leader.number("speed_limit_m_s", s.leader.speed_limit_m_s);
  s.leader.switch_radius_m = leader.number("switch_radius_m", s.leader.switch_radius_m);
  validate_at(s.leader, leader);
  leader.finish();

  YamlReader tc = experiment.child("true_cost_parameters", true);
  s.true_costs.protection_threshold_tau_p = tc.number("tau_p", s.true_costs.protection_threshold_tau_p);
  s.true_costs.obstacle_threshold_tau_o_m = tc.number("tau_o_m", s.true_costs.obstacle_threshold_tau_o_m);
  s.true_costs.obstacle_distance_floor_m =
      tc.number("obstacle_distance_floor_m", s.true_costs.obstacle_distance_floor_m);
  s.true_costs.los_epsilon_m = tc.number("los_epsilon_m", s.true_costs.los_epsilon_m);
  validate_at(s.true_costs, tc);
  tc.finish();

  YamlReader pert = experiment.child("initial_perturbation", true);
  s.perturbation_position_m = pert.number_in("position_m", 0.0, 0.05, s.perturbation_position_m);
  s.perturbation_heading_rad = pert.number_in("heading_rad", 0.0, 3.2, s.perturbation_heading_rad);
  pert.finish();
  return s;
}

}  // namespace formbench
