# AF: affine formation control (Zhao 2018) on the box, barrier certificate (docs/design/affine_formation.md).
# The readings marked 'tuned' were chosen by scripts/tune.py on the tuning environments only
# (results/tuning/tuning.md, docs/fidelity.md); the literal readings are in configs/methods/literal/.
name: AF
kind: af
description: affine formation control with leaders L, FL, FR and followers RR, RL, barrier certificate
box: {half_length_m: 0.15, half_width_m: 0.15, orientation: world_fixed}   # tuned (literal: 0.25)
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
