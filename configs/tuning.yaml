# The tuning protocol (scripts/tune.py, docs/fidelity.md) runs this on environments that are never
# reported, starting from the literal readings (configs/methods/literal/) and adding --set overrides.
name: tuning
seed: 99
steps: 3000
trials: 3
environments: [../environments/tuning/tune1.yaml, ../environments/tuning/tune2.yaml, ../environments/tuning/tune3.yaml, ../environments/tuning/tune4.yaml]
methods: [methods/literal/fp-aw.yaml, methods/literal/fp.yaml, methods/literal/fs.yaml, methods/literal/af.yaml]
# The true costs as printed (eqs. protection_cost, obstacle_cost, violation_cost), fixed before
# tuning: a metric is not a reading to tune (docs/fidelity.md).
true_costs: [protection, obstacle, violation]
output: ../results/tuning
