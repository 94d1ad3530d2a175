name: bad
seed: 7
steps: 20
trials: 1
environments: [../../../environments/env1.yaml]
methods: [../../../configs/methods/fs.yaml, ../../../configs/methods/af.yaml]
true_costs: [protection, obstacle, violation]
output: "never-writtenÿ"
