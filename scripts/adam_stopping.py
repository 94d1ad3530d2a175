#!/usr/bin/env python3
"""Choose Adam's stopping rule on the tuning environments (docs/notes/adam_stopping.md).

The rule, fixed in that note before this script ran: for each candidate tolerance and each cell
(reading set, planner, environment, quantity) z = (mean_c - mean_r) / sqrt(se_c^2 + se_r^2) against
the fixed 100-step reference; admissible when mean |z| <= 1.0 and max |z| <= 4; the admissible
candidate with the fewest Adam steps per plan wins, else the reference stays.

  scripts/adam_stopping.py [--out DIR] [--trials N] [--jobs N]
writes adam_stopping.md and adam_stopping.json into DIR (default results/tuning/adam_stopping);
the runs go to DIR/runs (not committed).
"""
import argparse
import csv
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import run_common  # noqa: E402

PLANNERS = ["FP-AW", "FP"]
READING_SETS = {"readings of the day": "methods", "literal readings": "methods/literal"}
TOLERANCES_MM = [0.1, 0.25, 0.5, 1.0, 2.0]
PATIENCE = 3
CAP = 100
TRUE_COSTS = ["protection", "obstacle_within_radius", "violation"]
MEAN_Z_MAX, CELL_Z_MAX = 1.0, 4.0


def experiment(out, reading_dir):
    """An experiment file of the two planners on the tuning environments (configs/tuning.yaml's)."""
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)  # absolute paths: not committed
    path = os.path.join(out, "runs", f"experiment-{reading_dir.replace('/', '-')}.yaml")
    envs = ", ".join(os.path.join(ROOT, "environments/tuning", f"tune{k}.yaml") for k in range(1, 5))
    methods = ", ".join(os.path.join(ROOT, "configs", reading_dir, f"{m}.yaml") for m in ("fp-aw", "fp"))
    with open(path, "w") as f:
        f.write(f"name: adam-stopping\nseed: 99\nsteps: 3000\ntrials: 10\nenvironments: [{envs}]\n"
                f"methods: [{methods}]\ntrue_costs: [{', '.join(TRUE_COSTS)}]\noutput: out\n")
    return path


def candidate_sets(tolerance_mm):
    if tolerance_mm is None:
        return [f"methods.{m}.planner.adam.tolerance_m=0" for m in PLANNERS]
    return [s for m in PLANNERS for s in (f"methods.{m}.planner.adam.tolerance_m={tolerance_mm / 1000}",
                                          f"methods.{m}.planner.adam.patience={PATIENCE}",
                                          f"methods.{m}.planner.adam.iterations={CAP}")]


def run(config, folder, sets, args, extra=()):
    cmd = [run_common.binary(), "run", config, "--quiet", "--out", folder, f"--set=trials={args.trials}"]
    if args.jobs:
        cmd.append(f"--jobs={args.jobs}")
    cmd += [f"--set={s}" for s in list(sets) + list(extra)]
    started = time.time()
    subprocess.run(cmd, check=True)
    return time.time() - started


def per_trial(folder):
    """{(planner, env, quantity): [values per trial]} and the Adam steps per plan over all runs."""
    cells, steps, plans = {}, 0.0, 0
    p95 = []
    for path in sorted(glob.glob(os.path.join(folder, "runs", "*.json"))):
        with open(path) as f:
            r = json.load(f)
        if r["status"] != "ok":
            sys.exit(f"adam_stopping.py: run {r['id']} failed ({r.get('reason')}): the rule compares complete runs")
        m, e = r["method"], r["environment"]
        scored = [r["true_cost"]] if r["true_cost"] != "all" else TRUE_COSTS
        for cost in scored:
            cells.setdefault((m, e, cost), []).append(r["means"][cost])
        if r["true_cost"] in ("all", "protection"):  # one collision count per trajectory
            cells.setdefault((m, e, "collisions"), []).append(r["safety"]["collision"])
        a = r["method_summary"]["adam_iterations"]
        n = r["method_summary"]["plans"]
        steps += a["mean"] * n
        plans += n
        p95.append(a["p95"])
    return cells, steps / plans, max(p95)


def z_score(c, r):
    se2 = statistics.variance(c) / len(c) + statistics.variance(r) / len(r)
    diff = statistics.fmean(c) - statistics.fmean(r)
    if se2 == 0:
        return 0.0 if diff == 0 else math.inf
    return diff / math.sqrt(se2)


def probe(config, folder, sets, args):
    """Along one FP-AW (observing protection) and one FP trial per environment: the probe's figures."""
    run(config, folder, sets, args, [f"methods.{m}.planner.convergence_probe_iterations={CAP}" for m in PLANNERS]
        + ["trials=1", "true_costs=[protection]"])
    out = {}
    for planner in PLANNERS:
        distances, gaps = [], []
        for env in range(1, 5):
            subprocess.run([run_common.binary(), "trial", "--from", folder, "--run", f"tune{env}__{planner}__"
                            + ("protection" if planner == "FP-AW" else "all") + "__t0",
                            "--trace", os.path.join(folder, f"trace-{planner}-{env}.csv")], check=True,
                           stdout=subprocess.DEVNULL)
            with open(os.path.join(folder, f"trace-{planner}-{env}.csv")) as f:
                for row in csv.DictReader(f):
                    distances.append(float(row["probe_distance_m"]))
                    gaps.append(float(row["probe_surrogate_gap"]))
        distances.sort()
        out[planner] = {"plans": len(distances),
                        "distance_mean_mm": 1000 * statistics.fmean(distances),
                        "distance_p95_mm": 1000 * distances[int(0.95 * (len(distances) - 1))],
                        "distance_max_mm": 1000 * distances[-1],
                        "surrogate_gap_mean": statistics.fmean(gaps),
                        "surrogate_gap_max": max(gaps)}
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "results/tuning/adam_stopping"))
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=0)
    parser.add_argument("--no-probe", action="store_true", help="skip the reported-only probe runs")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    candidates = [None] + TOLERANCES_MM
    label = lambda t: "fixed 100 steps (reference)" if t is None else f"tolerance {t} mm, patience {PATIENCE}"
    data = {}
    for name, reading_dir in READING_SETS.items():
        config = experiment(args.out, reading_dir)
        for t in candidates:
            folder = os.path.join(args.out, "runs", f"{reading_dir.replace('/', '-')}-{'ref' if t is None else t}")
            wall = run(config, folder, candidate_sets(t), args)
            cells, mean_steps, p95 = per_trial(folder)
            entry = {"cells": cells, "mean_steps": mean_steps, "p95": p95, "wall_s": wall}
            if not args.no_probe:
                entry["probe"] = probe(config, folder + "-probe", candidate_sets(t), args)
            data[(name, t)] = entry
            print(f"{name:20s} {label(t):32s} Adam steps/plan {mean_steps:6.1f} (p95 max {p95:3d}) wall {wall:6.1f} s",
                  flush=True)
    verdicts = []
    for t in candidates[1:]:
        zs = {}
        for name in READING_SETS:
            ref, cand = data[(name, None)]["cells"], data[(name, t)]["cells"]
            for key in ref:
                zs[(name,) + key] = z_score(cand[key], ref[key])
        mean_abs = statistics.fmean(abs(z) for z in zs.values())
        worst_key = max(zs, key=lambda k: abs(zs[k]))
        steps = statistics.fmean(data[(n, t)]["mean_steps"] for n in READING_SETS)
        ok = mean_abs <= MEAN_Z_MAX and abs(zs[worst_key]) <= CELL_Z_MAX
        verdicts.append({"tolerance_mm": t, "mean_abs_z": mean_abs, "max_abs_z": abs(zs[worst_key]),
                         "worst_cell": list(worst_key), "mean_steps": steps, "admissible": ok,
                         "cells": len(zs)})
    admissible = [v for v in verdicts if v["admissible"]]
    choice = min(admissible, key=lambda v: v["mean_steps"]) if admissible else None

    lines = ["# Adam's stopping rule on the tuning environments (scripts/adam_stopping.py)", "",
             f"formbench {run_common.version()}; "
             f"{args.trials} trials, 3000 steps, environments/tuning/, FP-AW and FP; the rule: docs/notes/adam_stopping.md.", "",
             "| reading set | candidate | Adam steps per plan (mean) | p95 (largest over runs) | wall [s] |",
             "|---|---|---:|---:|---:|"]
    for (name, t), e in data.items():
        lines.append(f"| {name} | {label(t)} | {e['mean_steps']:.1f} | {e['p95']} | {e['wall_s']:.1f} |")
    lines += ["", "| candidate | mean abs z | max abs z (cell) | Adam steps per plan | admissible |", "|---|---:|---|---:|---|"]
    for v in verdicts:
        mark = " **chosen**" if choice is v else ""
        lines.append(f"| tolerance {v['tolerance_mm']} mm{mark} | {v['mean_abs_z']:.2f} | {v['max_abs_z']:.2f} "
                     f"({', '.join(v['worst_cell'])}) | {v['mean_steps']:.1f} | {'yes' if v['admissible'] else 'no'} |")
    lines += ["", "Chosen: " + (f"**tolerance_m = {choice['tolerance_mm'] / 1000}, patience {PATIENCE}, cap {CAP}**"
                                 if choice else "**none admissible: the fixed 100 steps stay**"), ""]
    if not args.no_probe:
        lines += ["## Reported only: the probe (distance to the 100-step plan from the same start)", "",
                  "| reading set | candidate | planner | plans | distance mean / p95 / max [mm] | surrogate gap mean / max |",
                  "|---|---|---|---:|---|---|"]
        for (name, t), e in data.items():
            for planner, p in e["probe"].items():
                lines.append(f"| {name} | {label(t)} | {planner} | {p['plans']} | {p['distance_mean_mm']:.3f} / "
                             f"{p['distance_p95_mm']:.3f} / {p['distance_max_mm']:.3f} | {p['surrogate_gap_mean']:.3g} / "
                             f"{p['surrogate_gap_max']:.3g} |")
        lines.append("")
    run_common.write_markdown(args.out, "adam_stopping.md", lines)
    run_common.write_json(args.out, "adam_stopping.json", {
        "rule": "docs/notes/adam_stopping.md", "trials": args.trials, "verdicts": verdicts,
        "choice": None if choice is None else {"tolerance_m": choice["tolerance_mm"] / 1000,
                                               "patience": PATIENCE, "iterations": CAP},
        "candidates": [{"reading_set": n, "tolerance_mm": t, "mean_steps": e["mean_steps"], "p95": e["p95"],
                        "wall_s": e["wall_s"], "probe": e.get("probe")} for (n, t), e in data.items()]})
    print("\n".join(lines))


if __name__ == "__main__":
    main()
