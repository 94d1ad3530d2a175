# FS: fixed box (agents at the corners, the leader in the middle), Lyapunov controller + barrier certificate.
# The literal readings, as before the tuning protocol (docs/fidelity.md); configs/methods/ holds
# the chosen ones. Used by configs/paper-literal.yaml and as the start of scripts/tune.py.
name: FS
kind: fs
description: box shape, Lyapunov formation controller, barrier certificate with walls and obstacle rows
box: {half_length_m: 0.25, half_width_m: 0.25, orientation: world_fixed}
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
