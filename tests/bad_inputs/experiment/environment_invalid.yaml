name: bad
seed: 7
steps: 20
trials: 1
environments: [../env/arena_nan.yaml]
methods: [../../../configs/methods/fs.yaml, ../../../configs/methods/af.yaml]
true_costs: [protection, obstacle, violation]
output: never-written
