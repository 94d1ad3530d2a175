# The calibrated world (docs/calibration.md, results/calibration/round2/choice.json): configs/methods/fp.yaml
# with the world's Lyapunov controller gain, which every method with that controller shares.
# tests/scripts/calibrated_world_test.py checks that nothing else differs.
name: FP
kind: fp
description: surrogate of five basis functions with random static weights, planned with Adam, Lyapunov controller
planner:
  basis:
    - {name: proximity}
    - {name: protection, neighbours: {kind: assigned}}     # tuned (literal: all)
    - {name: obstacle, zeta_per_m2: 10}
    - {name: agent_avoidance, zeta_per_m2: 50}            # tuned (literal: 10)
    - {name: payload_avoidance, zeta_per_m2: 50}          # tuned (literal: 10)
  adam: {learning_rate: 0.005, iterations: 100, warm_start: previous_plan}
  arena_margin_m: 0.1
static_weights: {weights: uniform_simplex}
controller: {gain_per_s: 0.5, speed_limit_m_s: 0.2, agent_agent_edges: true}
