# FP-AW: formation planning with adaptive weights (paper, Methods; Algorithm 1).
# Defaults and how they were chosen: docs/deviations.md and docs/reproduction.md.
# The readings marked 'tuned' were chosen by scripts/tune.py on the tuning environments only
# (results/tuning/tuning.md, docs/fidelity.md); the literal readings are in configs/methods/literal/.
name: FP-AW
kind: fp-aw
description: surrogate of five basis functions, weights fitted online, planned with Adam, Lyapunov controller
planner:
  basis:
    - {name: proximity}
    # tuned among text-consistent readings (literal: all; the privileged `assigned` is the study's oracle)
    - {name: protection, neighbours: {kind: within_radius, radius_m: 0.5, cutoff_width_m: 0.2}}
    - {name: obstacle, zeta_per_m2: 10}
    - {name: agent_avoidance, zeta_per_m2: 50}            # tuned (literal: 10)
    - {name: payload_avoidance, zeta_per_m2: 50}          # tuned (literal: 10)
  # tuned: a fixed 100 steps, since no stopping tolerance passes the rule under these readings
  # (docs/notes/adam_stopping.md); the start and moments by docs/notes/adam_warm_start.md
  adam: {learning_rate: 0.005, iterations: 100, tolerance_m: 0, warm_start: previous_plan, moments: reset}
  arena_margin_m: 0.1
adaptive_weights:
  fit: affine                # tuned (literal: simplex, the printed problem); re-tuned with the fixed Adam count
  weights_solver: exact
  weight_lower_bound: 0.1    # tuned (literal: 0.001); re-tuned with the fixed Adam count
  tau_c: 0.0001
  tau_x_m: 0.005
  tau_e: 0.01
  forgetting: 0.99
  forgetting_range: [0.95, 1.0]
  tau_x_range_m: [0.001, 0.01]
  validation: next_state     # tuned (literal: plan)
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
