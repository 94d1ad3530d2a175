# The paper's printed tables, in one place: `formbench claims` compares a folder with them cell by
# cell (configs/claims/paper.yaml names this file), and the tests feed them to the claims
# (tests/experiment/claims_test.cpp). Values as printed in the paper's LaTeX source
# ("Relative Protection Cost of Different Formation Systems", "Relative Cost of Different Formation
# Systems" and the commented-out "Average True Cost"); format in docs/results.md.

# Column order of every row below, by our method names.
methods: [FP-AW, FP, FS, AF]
# Our names of the paper's Env 1..4 (environments/env1.yaml .. env4.yaml): a folder's environment
# of the same name is compared with the paper's row.
environments: [env1, env2, env3, env4]
# Table 2's rows per environment: P, O and V, and the true costs of a folder each one matches (the
# first of them the folder has): O is the paper's obstacle cost, printed as the all-pairs sum and
# read otherwise by two other costs (docs/fidelity.md).
true_costs:
  - {label: P, names: [protection]}
  - {label: O, names: [obstacle, obstacle_within_radius, obstacle_nearest]}
  - {label: V, names: [violation]}
# Two decimals: the resolution of a printed relative cost (the zero rule's floor for these tables).
printed_precision: 0.01

# Table 1: relative protection cost (its rows are Table 2's P rows).
table1:
  true_cost: P
  rows:
    env1: [1.00, 1.22, 3.59, 5.69]
    env2: [1.80, 1.00, 4.21, 11.40]
    env3: [1.18, 1.00, 3.12, 7.76]
    env4: [1.04, 1.00, 4.26, 4.85]
  total_sum: [5.02, 4.22, 15.18, 29.71]

# Table 2: relative cost over the three true costs, as printed.
table2:
  rows:
    env1: {P: [1.00, 1.22, 3.59, 5.69], O: [1.00, 16.65, 6.20, 1.41], V: [1.00, 1.12, 1.24, 1.24]}
    env2: {P: [1.80, 1.00, 4.21, 11.40], O: [3.73, 14.52, 4.73, 1.00], V: [1.07, 1.00, 1.17, 2.03]}
    env3: {P: [1.18, 1.00, 4.21, 11.40], O: [2.29, 15.51, 2.59, 1.00], V: [1.30, 1.00, 1.01, 1.52]}
    env4: {P: [1.04, 1.00, 4.26, 4.85], O: [10.59, 27.21, 12.75, 1.00], V: [1.00, 1.75, 1.49, 1.32]}
  total_sum: [27.00, 82.98, 46.36, 40.23]

# Printed values the tables replace, with the reason.
corrections:
  - table: table2
    environment: env3
    true_cost: P
    use: table1
    why: >-
      Table 2's Env 3 P row repeats Env 2's FS and AF values (4.21, 11.40); its Total Sum row adds
      Table 1's Env 3 row (3.12, 7.76): FS 46.36 and AF 40.23 with it, 47.45 and 43.86 with the
      printed row.

# The LaTeX source's commented-out "Average True Cost" table: raw means per step, of an earlier
# run (its ratios are not those of Tables 1 and 2). Its columns are printed as FP, FP-R, FS, AF:
# FP-R is FP (the text's FP draws a Random set of static weights), and the draft's FP, the planner
# without that suffix, is FP-AW.
average_true_cost:
  printed_columns: [FP, FP-R, FS, AF]
  methods: [FP-AW, FP, FS, AF]
  rows:
    env1: {P: [0.05, 0.10, 0.45, 0.46], O: [0.22, 0.29, 0.12, 0.18], V: [3.03, 3.99, 2.51, 2.67]}
    env2: {P: [0.07, 0.08, 0.42, 0.67], O: [0.21, 0.25, 0.11, 0.14], V: [2.60, 2.96, 2.53, 3.69]}
    env3: {P: [0.13, 0.04, 0.57, 0.41], O: [0.21, 0.25, 0.07, 0.16], V: [2.83, 6.29, 2.93, 3.09]}
    env4: {P: [0.09, 0.05, 0.40, 0.50], O: [0.23, 0.27, 0.13, 0.14], V: [2.75, 3.54, 2.93, 3.09]}
