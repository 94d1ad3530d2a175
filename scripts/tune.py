#!/usr/bin/env python3
"""The tuning protocol that chose the readings of configs/methods/*.yaml (docs/fidelity.md).

It starts from the literal readings (configs/methods/literal/*.yaml, through configs/tuning.yaml)
and runs ONLY on the tuning environments (environments/tuning/), which are never reported. It does
coordinate descent over the coordinates below, in this order (the two that act on collisions
first), keeping the best value of each coordinate before moving to the next, and repeats the pass
until one changes nothing (at most 3 passes). Only text-consistent readings are candidates (the
privileged `assigned` neighbours are not, see PRIVILEGED). The rule:

  admissible  a candidate whose FP-AW and FP mean Robotarium collision counts per run are both at
              most 10% of the literal reading's (the safety target of issue 12);
  score       the sum over the listed methods, environments and true costs of the method's mean
              cost divided by a fixed reference: that cell's mean over the four methods under the
              literal readings (the first candidate). The paper's relative cost divides by the
              best mean of the candidate's own table, which explodes when one method's mean is
              near 0 (a violation count), so one cell would decide; a fixed reference does not,
              and a method's score depends on its own costs only;
  choice      the admissible candidate with the lowest score; when none is admissible, the one with
              the fewest collisions (safety first): the sum, over the planners the coordinate acts
              on, of the collision count relative to the literal's.

Shared surrogate readings (the basis functions, used by FP and FP-AW alike) are scored on FP-AW + FP
together, so no reading is chosen for making FP-AW beat FP; FP-AW's own keys on FP-AW; each
shape's box on that shape's own total. The true costs' readings are not tuned: a metric chosen by
which method it favours would decide the verdict (docs/fidelity.md says how they were chosen).

  scripts/tune.py [--out DIR] [--trials N] [--jobs N]
writes tuning.md (every candidate's score, collisions and the choice) and choice.json into DIR
(the chosen --set overrides), default DIR = results/tuning.
"""
import argparse
import csv
import glob
import hashlib
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import run_common  # noqa: E402
PLANNERS = ["FP-AW", "FP"]

# (coordinate, methods the keys apply to, methods whose ALL totals score it, candidates).
# A candidate is (label, [method-relative "key=value"]); the first one is the literal reading.
COORDINATES = [
    ("avoidance zeta (f4, f5)", PLANNERS, PLANNERS, [
        ("10", []),
        ("25", ["planner.basis[agent_avoidance].zeta_per_m2=25", "planner.basis[payload_avoidance].zeta_per_m2=25"]),
        ("50", ["planner.basis[agent_avoidance].zeta_per_m2=50", "planner.basis[payload_avoidance].zeta_per_m2=50"]),
    ]),
    ("weight lower bound", ["FP-AW"], ["FP-AW"], [
        ("0.001", []),
        ("0.05", ["adaptive_weights.weight_lower_bound=0.05"]),
        ("0.1", ["adaptive_weights.weight_lower_bound=0.1"]),
    ]),
    ("protection neighbours", PLANNERS, PLANNERS, [
        ("all", []),
        ("within_radius 0.5 m", ["planner.basis[protection].neighbours={kind: within_radius, radius_m: 0.5, cutoff_width_m: 0.2}"]),
        ("within_radius 1.0 m", ["planner.basis[protection].neighbours={kind: within_radius, radius_m: 1.0, cutoff_width_m: 0.3}"]),
        ("within_radius 1.5 m", ["planner.basis[protection].neighbours={kind: within_radius, radius_m: 1.5, cutoff_width_m: 0.3}"]),
        ("nearest k=1", ["planner.basis[protection].neighbours.kind=nearest"]),
    ]),
    ("validation point", ["FP-AW"], ["FP-AW"], [
        ("plan", []),
        ("next_state", ["adaptive_weights.validation=next_state"]),
    ]),
    ("weight fit", ["FP-AW"], ["FP-AW"], [
        ("simplex", []),
        ("affine", ["adaptive_weights.fit=affine"]),
        ("scaled", ["adaptive_weights.fit=scaled"]),
    ]),
] + [
    (f"{shape} box half-size", [shape], [shape], [
        (f"{h} m", [] if h == 0.25 else [f"box.half_length_m={h}", f"box.half_width_m={h}"])
        for h in (0.25, 0.15, 0.35, 0.5)
    ])
    for shape in ("FS", "AF")
]

# Readings that are candidates of no tuning: `assigned` builds f2's neighbour sets by an assignment
# whose cost is c1's own term (1 + los), one threat per agent, so f2 puts back the min that the
# paper says f2 removes, and uses the true cost's structure, which the planner is said not to have
# (docs/fidelity.md, "Reading classes"). It is the study's labelled oracle (configs/study/plan.yaml).
PRIVILEGED = {"protection neighbours": {"assigned": ["planner.basis[protection].neighbours.kind=assigned"]}}

# The literal candidates' keys written out, for going back to a literal value from the chosen
# files (scripts/study.py); here the literal files already hold them.
LITERAL_KEYS = {
    "avoidance zeta (f4, f5)": ["planner.basis[agent_avoidance].zeta_per_m2=10", "planner.basis[payload_avoidance].zeta_per_m2=10"],
    "weight lower bound": ["adaptive_weights.weight_lower_bound=0.001"],
    "protection neighbours": ["planner.basis[protection].neighbours.kind=all"],
    "validation point": ["adaptive_weights.validation=plan"],
    "weight fit": ["adaptive_weights.fit=simplex"],
    "FS box half-size": ["box.half_length_m=0.25", "box.half_width_m=0.25"],
    "AF box half-size": ["box.half_length_m=0.25", "box.half_width_m=0.25"],
}


def evaluate(folder, sets, args):
    """Run configs/tuning.yaml with `sets`; return ({(method, env, cost): mean}, mean collisions per run)."""
    cmd = [run_common.binary(), "run", os.path.join(ROOT, "configs/tuning.yaml"), "--quiet", "--out", folder,
           "--cache", os.path.join(args.out, "cache"), f"--set=trials={args.trials}"]
    if args.jobs:
        cmd.append(f"--jobs={args.jobs}")
    cmd += [f"--set={s}" for s in sets]
    subprocess.run(cmd, check=True)
    means = {}
    with open(os.path.join(folder, "tables.csv")) as f:
        for row in csv.DictReader(f):
            if row["true_cost"] != "ALL" and row["environment"] != "TOTAL" and row["mean"] != "":
                means[(row["method"], row["environment"], row["true_cost"])] = float(row["mean"])
    collisions, failed = {}, []
    for path in glob.glob(os.path.join(folder, "runs", "*.json")):
        with open(path) as f:
            record = json.load(f)
        if record.get("status") != "ok":
            failed.append(record["id"])  # a failed run has no counts: it must not look safe
            continue
        collisions.setdefault(record["method"], []).append(record["safety"]["collision"])
    if failed:
        sys.exit(f"tune.py: {len(failed)} run(s) failed in {folder} (e.g. {failed[0]}): the protocol "
                 "compares complete tables only")
    return means, {m: sum(v) / len(v) for m, v in collisions.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "results/tuning"))
    parser.add_argument("--trials", type=int, default=5)
    parser.add_argument("--jobs", type=int, default=0)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    choice = [0] * len(COORDINATES)  # per coordinate, the chosen candidate (0 = literal)

    def overrides(skip=None, extra=()):
        out = []
        for i, (_, methods, _, candidates) in enumerate(COORDINATES):
            keys = extra if i == skip else candidates[choice[i]][1]
            out += [f"methods.{m}.{k}" for m in methods for k in keys]
        return out

    literal_collisions = None
    reference = None  # (env, cost) -> mean over methods under the literal readings
    report = ["# Tuning protocol (scripts/tune.py) on environments/tuning/", "",
              f"{args.trials} trials per environment; formbench {run_common.version()}.",
              "Score: the sum over the scored methods, environments and true costs of mean / (that cell's mean",
              "over the four methods under the literal readings); lower is better. Collisions: mean",
              "Robotarium collision count per run of FP-AW / FP. Admissible: both at most 10% of the literal's.", ""]
    for sweep in range(1, 4):
        changed = False
        for index, (name, methods, scored, candidates) in enumerate(COORDINATES):
            report += [f"## Pass {sweep}: {name} (keys on {', '.join(methods)}; scored on {' + '.join(scored)})", "",
                       "| candidate | score | FP-AW collisions | FP collisions | admissible |", "|---|---:|---:|---:|---|"]
            results = []
            for label, keys in candidates:
                sets = overrides(index, keys)
                # A point's folder is named by its overrides, so a rerun finds it again.
                # (--trials joins the name unless it is the default 5 of results/tuning.)
                named = sets + ([f"trials={args.trials}"] if args.trials != 5 else [])
                point = hashlib.sha1("\n".join(named).encode()).hexdigest()[:12]
                folder = os.path.join(args.out, "runs", point)
                means, collisions = evaluate(folder, sets, args)
                if literal_collisions is None:
                    literal_collisions = {m: collisions[m] for m in PLANNERS}
                    cells = {(e, c) for (_, e, c) in means}
                    reference = {cell: sum(v for (m, e, c), v in means.items() if (e, c) == cell) /
                                 sum(1 for (m, e, c) in means if (e, c) == cell) for cell in cells}
                # Only the planners crash (the shapes have a certificate): a shape's coordinate is
                # scored on its total alone.
                touches_planners = any(m in PLANNERS for m in methods)
                ok = not touches_planners or all(collisions[m] <= 0.1 * literal_collisions[m] for m in PLANNERS)
                score = sum(v / reference[(e, c)] for (m, e, c), v in means.items()
                            if m in scored and reference[(e, c)] > 0)
                # Safety of the planners this coordinate acts on (a coordinate of FP-AW alone
                # cannot change FP's count, so FP's would tie every candidate).
                acted = [m for m in methods if m in PLANNERS] or PLANNERS
                worst = sum(collisions[m] / max(literal_collisions[m], 1e-9) for m in acted)
                results.append((label, score, collisions, ok, worst))
                print(f"pass {sweep} {name:26s} {label:22s} score {score:8.3f}  collisions FP-AW "
                      f"{collisions['FP-AW']:8.1f} FP {collisions['FP']:8.1f}  {'admissible' if ok else ''}", flush=True)
            admissible = [i for i, r in enumerate(results) if r[3]]
            best = (min(admissible, key=lambda i: results[i][1]) if admissible
                    else min(range(len(results)), key=lambda i: results[i][4]))
            for i, (label, score, collisions, ok, _) in enumerate(results):
                mark = " **chosen**" if i == best else ""
                report.append(f"| {label}{mark} | {score:.3f} | {collisions['FP-AW']:.1f} | {collisions['FP']:.1f} | {'yes' if ok else 'no'} |")
            report += ["", f"Chosen: **{results[best][0]}**" + ("" if admissible else " (no candidate admissible: fewest collisions)"), ""]
            changed |= best != choice[index]
            choice[index] = best
        if not changed:
            report += [f"Pass {sweep} changed nothing: done.", ""]
            break
    chosen = overrides()
    report += ["## The choice", ""] + [f"- {name}: **{c[choice[i]][0]}**" for i, (name, _, _, c) in enumerate(COORDINATES)] + [""]
    report += ["## The chosen overrides (on top of configs/methods/literal/)", "", "```"] + chosen + ["```", ""]
    run_common.write_markdown(args.out, "tuning.md", report)
    run_common.write_json(args.out, "choice.json",
                          {"overrides": chosen, "trials": args.trials,
                           "choice": {name: c[choice[i]][0] for i, (name, _, _, c) in enumerate(COORDINATES)}})
    print("\n".join(chosen))


if __name__ == "__main__":
    main()
