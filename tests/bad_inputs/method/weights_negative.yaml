name: FP
kind: fp
description: surrogate of five basis functions with random static weights, planned with Adam, Lyapunov controller
planner:
  basis:
    - {name: proximity}
    - {name: protection}
    - {name: obstacle, zeta_per_m2: 25}
    - {name: agent_avoidance, zeta_per_m2: 25}
    - {name: payload_avoidance, zeta_per_m2: 25}
  adam: {learning_rate: 0.005, iterations: 100, warm_start: previous_plan}
  arena_margin_m: 0.1
static_weights: {weights: [1.2, -0.2, 0, 0, 0]}
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
