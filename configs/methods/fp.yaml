# FP: the FP-AW planner with weights drawn once per trial uniformly on the simplex.
# The readings marked 'tuned' were chosen by scripts/tune.py on the tuning environments only
# (results/tuning/tuning.md, docs/fidelity.md); the literal readings are in configs/methods/literal/.
name: FP
kind: fp
description: surrogate of five basis functions with random static weights, planned with Adam, Lyapunov controller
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
static_weights: {weights: uniform_simplex}
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
