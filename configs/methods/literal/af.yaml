# AF: affine formation control (Zhao 2018) on the box, barrier certificate (docs/design/affine_formation.md).
# The literal readings, as before the tuning protocol (docs/fidelity.md); configs/methods/ holds
# the chosen ones. Used by configs/paper-literal.yaml and as the start of scripts/tune.py.
name: AF
kind: af
description: affine formation control with leaders L, FL, FR and followers RR, RL, barrier certificate
box: {half_length_m: 0.25, half_width_m: 0.25, orientation: world_fixed}
affine: {follower_gain_per_s: 1.0, leader_gain_per_s: 1.0, speed_limit_m_s: 0.2, leader_frame: leader_heading, graph: complete}
barrier_certificate:
  enabled: true
  barrier_gain: 100
  safety_radius_m: 0.17
  magnitude_limit_m_s: 0.2
  boundary: true
  obstacle_rows: true
  obstacle_safety_radius_m: 0.17
  on_infeasible: stop
