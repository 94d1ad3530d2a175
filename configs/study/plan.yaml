# The pre-registered factorial study (issue 24; docs/fidelity.md says how to read its results).
# This file is committed before any of its runs. scripts/study records its digest (the first 16
# hex digits of the SHA-256 of this file's bytes) as `study_plan` in every result folder's
# manifest, and refuses to report a verdict from a folder whose runs were made under another
# digest. Changing anything here is a new study: its runs are made again (the run cache keeps
# what no change touched).
name: factorial
claims: ../claims/paper.yaml      # the claims, their bands and the bootstrap (both levels)
steps: 3000
# Trials per (environment, method, true cost) on each report set: the 4 reported scenes of a
# world get the paper's 5, its 20 evaluation scenes 2 (the environment-level interval needs
# scenes more than trials; FS and AF are nearly deterministic within a scene). Set for cost: 10 and
# 5 would take about 36 min per world on 2 cores (timed on a pipeline check at 0.4 of them, run
# under its own digest suffix and not reported).
trials: {reported: 5, evaluation: 2}

# The worlds: experiment files of configs/study/ (their seed, scenes and shapes), and --set
# overrides on top. `today` is the world of every earlier session; `calibrated` was fitted to the
# paper's FS and AF raw means on calibration scenes only (docs/fidelity.md, "A world calibrated on
# the baselines"). The planners' settings are the same in both.
worlds:
  today: {reported: paper.yaml, evaluation: evaluation.yaml, sets: []}
  calibrated: {reported: calibrated-paper.yaml, evaluation: calibrated-evaluation.yaml, sets: []}

# The crossed factors (every combination in every world). `class` is the reading's class
# (docs/fidelity.md, "Reading classes"): literal = the printed text; text-consistent = the
# paper's words allow it; privileged = it uses what the paper says the planner does not have.
# `methods` lists the methods a factor's keys act on; keys are method-relative --set paths.
factors:
  neighbours:
    methods: [FP-AW, FP]
    levels:
      - {label: all, class: literal, sets: ["planner.basis[protection].neighbours.kind=all"]}
      - {label: within_radius 0.5 m, class: text-consistent,
         sets: ["planner.basis[protection].neighbours={kind: within_radius, radius_m: 0.5, cutoff_width_m: 0.2}"]}
      - {label: within_radius 1.0 m, class: text-consistent,
         sets: ["planner.basis[protection].neighbours={kind: within_radius, radius_m: 1.0, cutoff_width_m: 0.3}"]}
      - {label: nearest k=1, class: text-consistent, sets: ["planner.basis[protection].neighbours.kind=nearest"]}
      - {label: assigned (oracle), class: privileged, sets: ["planner.basis[protection].neighbours.kind=assigned"]}
  weight_fit:
    methods: [FP-AW]
    levels:
      - {label: simplex, class: literal, sets: ["adaptive_weights.fit=simplex"]}
      - {label: scaled, class: text-consistent, sets: ["adaptive_weights.fit=scaled"]}
      - {label: affine, class: text-consistent, sets: ["adaptive_weights.fit=affine"]}
  validation:
    methods: [FP-AW]
    levels:
      - {label: plan, class: literal, sets: ["adaptive_weights.validation=plan"]}
      - {label: next_state, class: text-consistent, sets: ["adaptive_weights.validation=next_state"]}

# The default cell: the readings of configs/methods/ (chosen by scripts/tune.py on the tuning
# scenes only, among text-consistent readings; results/tuning/tuning.md). Its levels must be
# levels above. Amended in session 11 (the plan's only change after its runs): the tuning, run
# again once Adam's fixed count returned (docs/notes/adam_stopping.md), chose the affine fit, so
# the default cell follows it as this comment defines; it was `weight_fit: simplex` (digest
# 0c1da4594d7d895c, committed in b7a335a).
default: {neighbours: within_radius 0.5 m, weight_fit: affine, validation: next_state}

# Each world's fully literal cell: configs/methods/literal/ with the printed simplex fit, `all`
# neighbours, validation at the plan, zeta 10, weight floor 0.001 and the printed obstacle cost.
literal:
  methods: [../methods/literal/fp-aw.yaml, ../methods/literal/fp.yaml, ../methods/literal/fs.yaml, ../methods/literal/af.yaml]
  sets: ["true_costs=[protection, obstacle, violation]"]

# One factor at a time around each world's default cell (experiment-level or method-relative
# keys, as --set takes them).
one_at_a_time:
  - label: obstacle cost within 0.3 m
    sets: ["true_costs=[protection, obstacle_within_radius, violation]", "true_cost_parameters.obstacle_radius_m=0.3"]
  - label: obstacle cost within 0.5 m
    sets: ["true_costs=[protection, obstacle_within_radius, violation]", "true_cost_parameters.obstacle_radius_m=0.5"]
  - label: obstacle cost within 0.8 m
    sets: ["true_costs=[protection, obstacle_within_radius, violation]", "true_cost_parameters.obstacle_radius_m=0.8"]
  - label: avoidance zeta 10
    sets: ["methods.FP-AW.planner.basis[agent_avoidance].zeta_per_m2=10", "methods.FP-AW.planner.basis[payload_avoidance].zeta_per_m2=10",
           "methods.FP.planner.basis[agent_avoidance].zeta_per_m2=10", "methods.FP.planner.basis[payload_avoidance].zeta_per_m2=10"]
  - label: weight floor 0.001
    sets: ["methods.FP-AW.adaptive_weights.weight_lower_bound=0.001"]
  - label: box half-size 0.25 m
    sets: ["methods.FS.box.half_length_m=0.25", "methods.FS.box.half_width_m=0.25", "methods.AF.box.half_length_m=0.25", "methods.AF.box.half_width_m=0.25"]
  - label: box half-size 0.5 m
    sets: ["methods.FS.box.half_length_m=0.5", "methods.FS.box.half_width_m=0.5", "methods.AF.box.half_length_m=0.5", "methods.AF.box.half_width_m=0.5"]

# What is reported (scripts/study writes results/study/verdicts.md and .json):
# - every cell's claims (direction and magnitude verdicts, the value, the trial-level and the
#   environment-level intervals) on each report set;
# - the verdict matrix: claim x world x {fully literal cell, default cell, oracle cell (the default
#   with assigned neighbours)}, on the evaluation set (20 scenes) with the reported set beside it;
# - for each claim and world, in how many text-consistent cells of the factorial it holds (a
#   count, not a choice: no cell is picked by its verdict).
report_sets: [reported, evaluation]
