# CI-sized experiment: one environment, all four methods, 300 steps, 2 trials.
# Its tables are the committed regression baseline (tests/baselines/smoke/tables.csv).
name: smoke
seed: 7
steps: 300
trials: 2
environments: [../environments/env1.yaml]
methods: [methods/fp-aw.yaml, methods/fp.yaml, methods/fs.yaml, methods/af.yaml]
# The obstacle cost read as "obstacles within 0.5 m" (docs/fidelity.md); the printed all-pairs
# sum is `obstacle` (configs/paper-literal.yaml).
true_costs: [protection, obstacle_within_radius, violation]
output: ../results/smoke
