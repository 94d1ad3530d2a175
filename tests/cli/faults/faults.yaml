# Fault injection inside a run (tests/cli/faults_test.cpp): four methods fail on purpose, the
# real ones must finish ok. The test overrides steps, trials and output with --set.
name: faults
seed: 11
steps: 3000
trials: 5
environments: [../../../environments/env1.yaml]
methods: [fp-aw-nan.yaml, fp-aw-ipopt.yaml, fs-infeasible.yaml, af-throw.yaml,
          ../../../configs/methods/fp-aw.yaml, ../../../configs/methods/fp.yaml,
          ../../../configs/methods/fs.yaml, ../../../configs/methods/af.yaml]
true_costs: [protection, obstacle]
output: ../../../results/faults
