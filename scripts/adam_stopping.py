#!/usr/bin/env python3
"""Choose Adam's stopping rule or its start on the tuning environments (docs/notes/adam_stopping.md,
docs/notes/adam_warm_start.md).

The rule, fixed in those notes before this script ran: for each candidate and each cell (reading
set, planner, environment, quantity) z = (mean_c - mean_r) / sqrt(se_c^2 + se_r^2) against the
fixed 100-step reference; admissible when mean |z| <= 1.0 and max |z| <= 4; the admissible
candidate with the fewest Adam steps per plan wins, else the protocol's fallback stays.

  scripts/adam_stopping.py [--protocol stopping|warm_start] [--out DIR] [--trials N] [--jobs N]
writes <protocol>.md and <protocol>.json into DIR (default results/tuning/adam_stopping or
results/tuning/adam_warm_start); the runs go to DIR/runs (not committed).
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


class Candidate:
    """A setting of planner.adam for both planners: a label, a file-name key and its --set values."""

    def __init__(self, key, label, adam):
        self.key, self.label, self.adam = key, label, adam

    def sets(self):
        return [f"methods.{m}.planner.adam.{k}={v}" for m in PLANNERS for k, v in self.adam.items()]


REFERENCE = Candidate("ref", "fixed 100 steps (reference)",
                      {"tolerance_m": 0, "iterations": CAP, "warm_start": "previous_plan", "moments": "reset"})


def stopping_candidates():
    return [Candidate(str(t), f"tolerance {t} mm, patience {PATIENCE}",
                      {"tolerance_m": t / 1000, "patience": PATIENCE, "iterations": CAP}) for t in TOLERANCES_MM]


def warm_start_candidates():
    out = []
    for start in ("previous_plan", "previous_plan_shifted"):
        for moments in ("reset", "carried"):
            out.append(Candidate(f"{start}-{moments}", f"{start}, moments {moments}",
                                 {"tolerance_m": 0.0005, "patience": PATIENCE, "iterations": CAP,
                                  "warm_start": start, "moments": moments}))
    return out


PROTOCOLS = {
    "stopping": {"note": "docs/notes/adam_stopping.md", "candidates": stopping_candidates,
                 "title": "Adam's stopping rule", "fallback": "none admissible: the fixed 100 steps stay"},
    "warm_start": {"note": "docs/notes/adam_warm_start.md", "candidates": warm_start_candidates,
                   "title": "Where Adam starts",
                   "fallback": "none admissible: today's start (previous_plan, moments reset) stays"},
}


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
    parser.add_argument("--protocol", choices=sorted(PROTOCOLS), default="stopping")
    parser.add_argument("--out", help="default: results/tuning/adam_<protocol> (adam_stopping, adam_warm_start)")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=0)
    parser.add_argument("--no-probe", action="store_true", help="skip the reported-only probe runs")
    args = parser.parse_args()
    protocol = PROTOCOLS[args.protocol]
    stem = f"adam_{args.protocol}"
    args.out = args.out or os.path.join(ROOT, "results/tuning", stem)
    os.makedirs(args.out, exist_ok=True)
    candidates = protocol["candidates"]()
    data = {}
    for name, reading_dir in READING_SETS.items():
        config = experiment(args.out, reading_dir)
        for c in [REFERENCE] + candidates:
            folder = os.path.join(args.out, "runs", f"{reading_dir.replace('/', '-')}-{c.key}")
            wall = run(config, folder, c.sets(), args)
            cells, mean_steps, p95 = per_trial(folder)
            entry = {"cells": cells, "mean_steps": mean_steps, "p95": p95, "wall_s": wall}
            if not args.no_probe:
                entry["probe"] = probe(config, folder + "-probe", c.sets(), args)
            data[(name, c.key)] = entry
            print(f"{name:20s} {c.label:40s} Adam steps/plan {mean_steps:6.1f} (p95 max {p95:3d}) wall {wall:6.1f} s",
                  flush=True)
    verdicts = []
    for c in candidates:
        zs = {}
        for name in READING_SETS:
            ref, cand = data[(name, REFERENCE.key)]["cells"], data[(name, c.key)]["cells"]
            for key in ref:
                zs[(name,) + key] = z_score(cand[key], ref[key])
        mean_abs = statistics.fmean(abs(z) for z in zs.values())
        worst_key = max(zs, key=lambda k: abs(zs[k]))
        steps = statistics.fmean(data[(n, c.key)]["mean_steps"] for n in READING_SETS)
        ok = mean_abs <= MEAN_Z_MAX and abs(zs[worst_key]) <= CELL_Z_MAX
        verdicts.append({"candidate": c.label, "adam": c.adam, "mean_abs_z": mean_abs, "max_abs_z": abs(zs[worst_key]),
                         "worst_cell": list(worst_key), "mean_steps": steps, "admissible": ok, "cells": len(zs)})
    admissible = [v for v in verdicts if v["admissible"]]
    choice = min(admissible, key=lambda v: v["mean_steps"]) if admissible else None
    labels = {c.key: c.label for c in [REFERENCE] + candidates}

    lines = [f"# {protocol['title']} on the tuning environments (scripts/adam_stopping.py --protocol {args.protocol})", "",
             f"formbench {run_common.version()}; "
             f"{args.trials} trials, 3000 steps, environments/tuning/, FP-AW and FP; the rule: {protocol['note']}.", "",
             "| reading set | candidate | Adam steps per plan (mean) | p95 (largest over runs) | wall [s] |",
             "|---|---|---:|---:|---:|"]
    for (name, key), e in data.items():
        lines.append(f"| {name} | {labels[key]} | {e['mean_steps']:.1f} | {e['p95']} | {e['wall_s']:.1f} |")
    lines += ["", "| candidate | mean abs z | max abs z (cell) | Adam steps per plan | admissible |", "|---|---:|---|---:|---|"]
    for v in verdicts:
        mark = " **chosen**" if choice is v else ""
        lines.append(f"| {v['candidate']}{mark} | {v['mean_abs_z']:.2f} | {v['max_abs_z']:.2f} "
                     f"({', '.join(v['worst_cell'])}) | {v['mean_steps']:.1f} | {'yes' if v['admissible'] else 'no'} |")
    chosen = ", ".join(f"{k} = {val}" for k, val in choice["adam"].items()) if choice else ""
    lines += ["", "Chosen: " + (f"**{chosen}**" if choice else f"**{protocol['fallback']}**"), ""]
    if not args.no_probe:
        lines += ["## Reported only: the probe (distance to the 100-step plan from the same start)", "",
                  "| reading set | candidate | planner | plans | distance mean / p95 / max [mm] | surrogate gap mean / max |",
                  "|---|---|---|---:|---|---|"]
        for (name, key), e in data.items():
            for planner, p in e["probe"].items():
                lines.append(f"| {name} | {labels[key]} | {planner} | {p['plans']} | {p['distance_mean_mm']:.3f} / "
                             f"{p['distance_p95_mm']:.3f} / {p['distance_max_mm']:.3f} | {p['surrogate_gap_mean']:.3g} / "
                             f"{p['surrogate_gap_max']:.3g} |")
        lines.append("")
    run_common.write_markdown(args.out, f"{stem}.md", lines)
    run_common.write_json(args.out, f"{stem}.json", {
        "rule": protocol["note"], "trials": args.trials, "verdicts": verdicts,
        "choice": None if choice is None else choice["adam"],
        "candidates": [{"reading_set": n, "candidate": labels[key], "mean_steps": e["mean_steps"], "p95": e["p95"],
                        "wall_s": e["wall_s"], "probe": e.get("probe")} for (n, key), e in data.items()]})
    print("\n".join(lines))


if __name__ == "__main__":
    main()
