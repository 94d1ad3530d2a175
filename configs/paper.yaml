# The paper's experiment: 4 environments x {FP-AW, FP, FS, AF} x 5 trials x 3000 steps,
# scored on the protection, obstacle and violation true costs (Tables 1 and 2), under the readings
# chosen on the tuning environments (docs/fidelity.md; the literal ones: configs/paper-literal.yaml).
name: paper
seed: 2026
steps: 3000
trials: 5
environments: [../environments/env1.yaml, ../environments/env2.yaml, ../environments/env3.yaml, ../environments/env4.yaml]
methods: [methods/fp-aw.yaml, methods/fp.yaml, methods/fs.yaml, methods/af.yaml]
# The true costs as printed (eqs. protection_cost, obstacle_cost, violation_cost); the study varies
# the obstacle cost's reading (configs/study/plan.yaml).
true_costs: [protection, obstacle, violation]
output: ../results/paper
