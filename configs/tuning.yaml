# Parameter selection runs on environments that are never reported (docs/reproduction.md).
name: tuning
seed: 99
steps: 3000
trials: 3
environments: [../environments/tuning/tune1.yaml, ../environments/tuning/tune2.yaml, ../environments/tuning/tune3.yaml, ../environments/tuning/tune4.yaml]
methods: [methods/fp-aw.yaml, methods/fp.yaml, methods/fs.yaml, methods/af.yaml]
true_costs: [protection, obstacle, violation]
output: ../results/tuning
