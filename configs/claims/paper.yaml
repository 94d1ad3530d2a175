# The paper's four claims as checks on a result folder: `formbench claims RESULT_DIR` (this file is
# the default) or `formbench claims RESULT_DIR configs/claims/paper.yaml`. Format, the claim kinds
# and the claims.json it writes: docs/results.md.
#
# T1(M) = sum over environments of M's relative protection cost          (the paper's Table 1 total)
# T2(M) = sum over environments and every tabulated true cost of M's relative cost
#         (the paper's Table 2 "Total Sum"; the ALL,TOTAL rows of tables.csv)
# Relative cost = mean over trials / the best method's mean in that environment and true cost.
# Second opinion: R(M), M's mean rank by mean cost over the same cells (1 = best, ties averaged).
#
# The paper's own tables give (a) 0.77, (b) 0.33, (c) 1.79, (d) 1.19 (tests/experiment/claims_test.cpp).
# Every claim is required: `formbench claims` exits 1 when one fails, on today's results too.

bootstrap:
  resamples: 2000   # trials redrawn with replacement within each (true cost, environment, method) cell
  seed: 1
  level: 0.95       # central percentile interval

claims:
  # value = mean over (P, S) in {FP-AW, FP} x {FS, AF} of 1 - T1(P) / T1(S); holds when >= 0.65
  # ("about 75%": within ten points).
  - id: a
    text: "Relative to static and affine formation shapes, formation planning reduces the protection cost by 75%."
    kind: mean_reduction
    parameters: {true_cost: protection, methods: [FP-AW, FP], baselines: [FS, AF]}
    threshold: 0.65
    holds_if: at_least
    required: true

  # value = min over M != FP-AW of 1 - T2(FP-AW) / T2(M); holds when >= 0.20 (20-40% or more below
  # every other method).
  - id: b
    text: "The FP-AW method has the lowest relative true cost: the total relative cost with a formation planner can be 20-40% lower than without."
    kind: lead_margin
    parameters: {true_cost: ALL, method: FP-AW}
    threshold: 0.20
    holds_if: at_least
    required: true

  # value = T2(FP) / max over M != FP of T2(M); holds when > 1 (FP has the highest Table 2 total).
  - id: c
    text: "The FP method performs the worst according to relative costs in Table 2."
    kind: worst_ratio
    parameters: {true_cost: ALL, method: FP}
    threshold: 1.0
    holds_if: above
    required: true

  # value = T1(FP-AW) / T1(FP); holds when <= 1.25 ("on par": at most 25% above FP; lower counts
  # too). Second opinion: |R(FP-AW) - R(FP)| <= 0.5 over the protection cells.
  - id: d
    text: "FP-AW performs on par with FP according to Table 1."
    kind: ratio
    parameters: {true_cost: protection, method: FP-AW, reference: FP, rank_tolerance: 0.5}
    threshold: 1.25
    holds_if: at_most
    required: true
