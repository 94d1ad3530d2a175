# FP-AW: formation planning with adaptive weights (paper, Methods; Algorithm 1).
# The literal readings, as before the tuning protocol (docs/fidelity.md); configs/methods/ holds
# the chosen ones. Used by configs/paper-literal.yaml and as the start of scripts/tune.py.
# Defaults and how they were chosen: docs/deviations.md and docs/reproduction.md.
name: FP-AW
kind: fp-aw
description: surrogate of five basis functions, weights fitted online, planned with Adam, Lyapunov controller
planner:
  basis:
    - {name: proximity}
    - {name: protection}
    - {name: obstacle, zeta_per_m2: 10}
    - {name: agent_avoidance, zeta_per_m2: 10}
    - {name: payload_avoidance, zeta_per_m2: 10}
  # a numerical choice shared with configs/methods/, not a reading of the text (docs/notes/adam_stopping.md,
  # docs/notes/adam_warm_start.md)
  adam: {learning_rate: 0.005, iterations: 100, tolerance_m: 0, warm_start: previous_plan, moments: reset}
  arena_margin_m: 0.1
adaptive_weights:
  fit: simplex    # the printed problem, eq. (adaptive_weights)
  weights_solver: exact
  weight_lower_bound: 0.001
  tau_c: 0.0001
  tau_x_m: 0.005
  tau_e: 0.01
  forgetting: 0.99
  forgetting_range: [0.95, 1.0]
  tau_x_range_m: [0.001, 0.01]
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
