# FP: the FP-AW planner with weights drawn once per trial uniformly on the simplex.
# The literal readings, as before the tuning protocol (docs/fidelity.md); configs/methods/ holds
# the chosen ones. Used by configs/paper-literal.yaml and as the start of scripts/tune.py.
name: FP
kind: fp
description: surrogate of five basis functions with random static weights, planned with Adam, Lyapunov controller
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
static_weights: {weights: uniform_simplex}
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
