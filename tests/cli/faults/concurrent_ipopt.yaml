# Two jobs solving Ipopt weight fits at the same time (tests/cli/faults_test.cpp).
name: concurrent-ipopt
seed: 5
steps: 50
trials: 2
environments: [../../../environments/env1.yaml]
methods: [fp-aw-ipopt-solver.yaml]
true_costs: [protection, obstacle]
output: ../../../results/concurrent-ipopt
