# CI-sized experiment: one environment, all four methods, 300 steps, 2 trials.
# Its tables are the committed regression baseline (tests/baselines/smoke/tables.csv).
name: smoke
seed: 7
steps: 300
trials: 2
environments: [../environments/env1.yaml]
methods: [methods/fp-aw.yaml, methods/fp.yaml, methods/fs.yaml, methods/af.yaml]
# The printed obstacle cost (configs/paper.yaml tabulates obstacle_within_radius): the smoke
# baseline checks that the printed sum does not move either.
true_costs: [protection, obstacle, violation]
output: ../results/smoke
