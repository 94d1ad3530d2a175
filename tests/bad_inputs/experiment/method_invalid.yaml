name: bad
seed: 7
steps: 20
trials: 1
environments: [../../../environments/env1.yaml]
methods: [../method/unknown_basis_name.yaml]
true_costs: [protection, obstacle, violation]
output: never-written
