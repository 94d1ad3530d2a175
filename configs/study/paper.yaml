# The study's report set on the paper's four environments (scripts/study, docs/fidelity.md):
# the chosen readings (configs/methods/), 20 trials, 3000 steps, the seed of configs/paper.yaml (its
# 5 trials are the first 5 here). The study varies one reading at a
# time with --set.
name: study-paper
seed: 2026
steps: 3000
trials: 20
environments: [../../environments/env1.yaml, ../../environments/env2.yaml, ../../environments/env3.yaml, ../../environments/env4.yaml]
methods: [../methods/fp-aw.yaml, ../methods/fp.yaml, ../methods/fs.yaml, ../methods/af.yaml]
true_costs: [protection, obstacle, violation]
output: ../../results/study/paper
