# The world calibration (scripts/calibrate.py, docs/calibration.md) runs this on the calibration
# environments only (environments/calibration/, seeds 3001-3008, never reported), with FS and AF
# only: they have no planner settings a calibration could favour, and FP and FP-AW are never run
# for it. The script swaps in the scenes of each generator setting and the world's other keys
# with --set.
name: calibration
seed: 3000
steps: 3000
trials: 3
environments: [../environments/calibration/cal1.yaml, ../environments/calibration/cal2.yaml, ../environments/calibration/cal3.yaml, ../environments/calibration/cal4.yaml, ../environments/calibration/cal5.yaml, ../environments/calibration/cal6.yaml, ../environments/calibration/cal7.yaml, ../environments/calibration/cal8.yaml]
methods: [methods/fs.yaml, methods/af.yaml]
# O is read as obstacle_within_radius (docs/calibration.md); the printed obstacle sum is recorded in every run too.
true_costs: [protection, obstacle_within_radius, violation]
output: ../results/calibration/runs/today
