# The calibrated world (docs/calibration.md, results/calibration/round2/choice.json): configs/methods/fs.yaml
# with the calibrated box (0.35 m) and the world's controller gain (0.5 /s).
# tests/scripts/calibrated_world_test.py checks that nothing else differs.
name: FS
kind: fs
description: box shape, Lyapunov formation controller, barrier certificate with walls and obstacle rows
box: {half_length_m: 0.35, half_width_m: 0.35, orientation: world_fixed}   # calibrated (today's: 0.15, tuned)
controller: {gain_per_s: 0.5, speed_limit_m_s: 0.2, agent_agent_edges: true}
barrier_certificate:
  enabled: true
  barrier_gain: 100
  safety_radius_m: 0.17
  magnitude_limit_m_s: 0.2
  boundary: true
  obstacle_rows: true
  obstacle_safety_radius_m: 0.17
  on_infeasible: stop
