# The world calibrated on the baselines (docs/calibration.md; scripts/calibrate.py chose it on the
# calibration environments with FS and AF only: results/calibration/round2/choice.json). The world is
# these scenes (6 threats 0.05-0.3 m from the route, 2 obstacles at least 0.5 m from it), the
# leader's speed below, and configs/methods/calibrated/ (FS and AF box 0.35 m, every controller's
# gain 0.5 /s); the methods' readings are those of configs/methods/. Vary a reading with --set
# exactly as on configs/study/{paper,evaluation}.yaml.
# Report set: the 20 calibrated-world evaluation environments (seeds 3201-3220), 20 trials, 3000 steps.
name: study-calibrated-evaluation
seed: 2028
steps: 3000
trials: 20
environments: [../../environments/calibrated/ceval01.yaml, ../../environments/calibrated/ceval02.yaml, ../../environments/calibrated/ceval03.yaml, ../../environments/calibrated/ceval04.yaml, ../../environments/calibrated/ceval05.yaml, ../../environments/calibrated/ceval06.yaml, ../../environments/calibrated/ceval07.yaml, ../../environments/calibrated/ceval08.yaml, ../../environments/calibrated/ceval09.yaml, ../../environments/calibrated/ceval10.yaml, ../../environments/calibrated/ceval11.yaml, ../../environments/calibrated/ceval12.yaml, ../../environments/calibrated/ceval13.yaml, ../../environments/calibrated/ceval14.yaml, ../../environments/calibrated/ceval15.yaml, ../../environments/calibrated/ceval16.yaml, ../../environments/calibrated/ceval17.yaml, ../../environments/calibrated/ceval18.yaml, ../../environments/calibrated/ceval19.yaml, ../../environments/calibrated/ceval20.yaml]
methods: [../methods/calibrated/fp-aw.yaml, ../methods/calibrated/fp.yaml, ../methods/calibrated/fs.yaml, ../methods/calibrated/af.yaml]
true_costs: [protection, obstacle, violation]
leader: {speed_limit_m_s: 0.2}
output: ../../results/study/calibrated-evaluation
