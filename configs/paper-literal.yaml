# The paper's experiment under the literal readings (docs/fidelity.md): the method files as they
# stood before the tuning protocol (configs/methods/literal/) and the printed obstacle cost.
# Kept beside configs/paper.yaml so the literal and the chosen readings can be compared.
name: paper-literal
seed: 2026
steps: 3000
trials: 5
environments: [../environments/env1.yaml, ../environments/env2.yaml, ../environments/env3.yaml, ../environments/env4.yaml]
methods: [methods/literal/fp-aw.yaml, methods/literal/fp.yaml, methods/literal/fs.yaml, methods/literal/af.yaml]
true_costs: [protection, obstacle, violation]
output: ../results/paper-literal
