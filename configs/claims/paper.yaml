# The paper's four claims as checks on a result folder: `formbench claims RESULT_DIR` (this file is
# the default) or `formbench claims RESULT_DIR configs/claims/paper.yaml`. Format, the claim kinds
# and the claims.json it writes: docs/results.md.
#
# T1(M) = sum over environments of M's relative protection cost          (the paper's Table 1 total)
# T2(M) = sum over environments and every tabulated true cost of M's relative cost
#         (the paper's Table 2 "Total Sum"; the ALL,TOTAL rows of tables.csv)
# Relative cost = mean over trials / the best method's mean in that environment and true cost.
#
# Where the paper states a direction (which method is lower) and a magnitude (by how much), they
# are two claims with their own verdicts. A band is chosen from the paper's words alone, and each
# one's reason is beside it; fed the paper's own Tables 1 and 2 (paper_tables.yaml), every claim
# holds (tests/experiment/claims_test.cpp). Every claim is required: `formbench claims` exits 1
# when one fails.

bootstrap:
  resamples: 2000   # trial level: trials redrawn within each environment; environment level:
  seed: 1           # environments redrawn, then their trials (docs/results.md)
  level: 0.95       # central percentile interval

# The paper's rule: the best method of a row is 1.00; a mean below one event per trial counts as
# that resolution (docs/results.md, "The zero rule"). lowest_positive is formbench.tables/1's rule.
zero_rule: resolution_floor

# The paper's printed tables: every folder is also compared with them row by row.
paper_tables: paper_tables.yaml

claims:
  # (a) "Relative to static and affine formation shapes, formation planning reduces the protection
  # cost by 75%" (abstract and conclusion: "over 75%", "75% lower").
  # Direction: min over (P, S) in {FP-AW, FP} x {FS, AF} of 1 - T1(P) / T1(S) > 0, i.e. both
  # planners below both shapes.
  - id: a-direction
    aspect: direction
    text: "Formation planning (FP-AW and FP) has a lower protection total than the static and affine shapes (FS and AF)."
    kind: least_reduction
    parameters: {true_cost: protection, methods: [FP-AW, FP], baselines: [FS, AF]}
    holds_if: {above: 0}
    required: true

  # Magnitude: the mean over the four pairs of 1 - T1(P) / T1(S) within [0.65, 0.85]. "75%" is a
  # round figure stated to the tens: a result of 60% or 90% would have been printed as such. The
  # band is 75% +- 10 points, which is also the spread of the paper's own four pairs
  # (0.67, 0.83, 0.72, 0.86 around their mean 0.77).
  - id: a-magnitude
    aspect: magnitude
    text: "Relative to static and affine formation shapes, formation planning reduces the protection cost by 75%."
    kind: mean_reduction
    parameters: {true_cost: protection, methods: [FP-AW, FP], baselines: [FS, AF]}
    holds_if: {within: [0.65, 0.85]}
    required: true

  # (b) "The FP-AW method has the lowest relative true cost"; "the total relative cost of using a
  # formation system with a formation planner can be 20-40% lower than ... without a formation
  # planner".
  # Direction: min over M != FP-AW of 1 - T2(FP-AW) / T2(M) > 0 (FP-AW lowest of all four).
  - id: b-direction
    aspect: direction
    text: "The FP-AW method has the lowest relative true cost (Table 2 total)."
    kind: lead_margin
    parameters: {true_cost: ALL, method: FP-AW}
    holds_if: {above: 0}
    required: true

  # Magnitude: FP-AW's margin over the systems without a planner, read against the better of them
  # (min over FS, AF of 1 - T2(FP-AW) / T2(M)): "lower than without a planner" is only as strong as
  # its margin over the strongest system without one, and a margin over a weaker one adds nothing.
  # The band is the printed range, [0.20, 0.40], both ends. The paper's own margins are 0.33 over
  # AF (the better) and 0.42 over FS.
  - id: b-magnitude
    aspect: magnitude
    text: "The total relative cost with a formation planner (FP-AW) can be 20-40% lower than without one (FS, AF)."
    kind: lead_margin
    parameters: {true_cost: ALL, method: FP-AW, others: [FS, AF]}
    holds_if: {within: [0.20, 0.40]}
    required: true

  # (c) "The FP method performs the worst according to relative costs in Table 2": a direction
  # only. T2(FP) / max over M != FP of T2(M) > 1.
  - id: c
    aspect: direction
    text: "The FP method performs the worst according to relative costs in Table 2."
    kind: worst_ratio
    parameters: {true_cost: ALL, method: FP}
    holds_if: {above: 1.0}
    required: true

  # (d) "FP-AW performs on par with FP according to Table 1": T1(FP-AW) / T1(FP) in [0.8, 1.25],
  # within 25% either way on a ratio scale (0.8 = 1 / 1.25), the usual two-sided equivalence margin
  # (the 80-125% rule of bioequivalence). "On par" is two-sided: FP-AW four times better than FP
  # is not on par. The paper's own tables give 1.19.
  - id: d
    aspect: magnitude
    text: "FP-AW performs on par with FP according to Table 1."
    kind: ratio
    parameters: {true_cost: protection, method: FP-AW, reference: FP}
    holds_if: {within: [0.8, 1.25]}
    required: true
