# The world calibrated on the baselines (docs/calibration.md; scripts/calibrate.py chose it on the
# calibration environments with FS and AF only: results/calibration/round2/choice.json). The world is
# these scenes (6 threats 0.05-0.3 m from the route, 2 obstacles at least 0.5 m from it), the
# leader's speed below, and configs/methods/calibrated/ (FS and AF box 0.35 m, every controller's
# gain 0.5 /s); the methods' readings are those of configs/methods/. Vary a reading with --set
# exactly as on configs/study/{paper,evaluation}.yaml.
# Report set: the 4 calibrated-world environments (seeds 3101-3104), 20 trials, 3000 steps.
name: study-calibrated-paper
seed: 2026
steps: 3000
trials: 20
environments: [../../environments/calibrated/cenv1.yaml, ../../environments/calibrated/cenv2.yaml, ../../environments/calibrated/cenv3.yaml, ../../environments/calibrated/cenv4.yaml]
methods: [../methods/calibrated/fp-aw.yaml, ../methods/calibrated/fp.yaml, ../methods/calibrated/fs.yaml, ../methods/calibrated/af.yaml]
true_costs: [protection, obstacle, violation]
leader: {speed_limit_m_s: 0.2}
output: ../../results/study/calibrated-paper
