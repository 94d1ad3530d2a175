# FS: fixed box (agents at the corners, the leader in the middle), Lyapunov controller + barrier certificate.
# The readings marked 'tuned' were chosen by scripts/tune.py on the tuning environments only
# (results/tuning/tuning.md, docs/fidelity.md); the literal readings are in configs/methods/literal/.
name: FS
kind: fs
description: box shape, Lyapunov formation controller, barrier certificate with walls and obstacle rows
box: {half_length_m: 0.15, half_width_m: 0.15, orientation: world_fixed}   # tuned (literal: 0.25)
controller: {gain_per_s: 1.0, speed_limit_m_s: 0.2, agent_agent_edges: true}
barrier_certificate:
  enabled: true
  barrier_gain: 100
  safety_radius_m: 0.17
  magnitude_limit_m_s: 0.2
  boundary: true
  obstacle_rows: true
  obstacle_safety_radius_m: 0.17
  on_infeasible: stop
