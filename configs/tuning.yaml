# The tuning protocol (scripts/tune.py, docs/fidelity.md) runs this on environments that are never
# reported, starting from the literal readings (configs/methods/literal/) and adding --set overrides.
name: tuning
seed: 99
steps: 3000
trials: 3
environments: [../environments/tuning/tune1.yaml, ../environments/tuning/tune2.yaml, ../environments/tuning/tune3.yaml, ../environments/tuning/tune4.yaml]
methods: [methods/literal/fp-aw.yaml, methods/literal/fp.yaml, methods/literal/fs.yaml, methods/literal/af.yaml]
# The obstacle cost read as "obstacles within 0.5 m" (docs/notes/readings.md), fixed before tuning.
true_costs: [protection, obstacle_within_radius, violation]
output: ../results/tuning
