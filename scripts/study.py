#!/usr/bin/env python3
"""The fidelity study (docs/fidelity.md): every claim of the paper under every defensible reading.

One factor at a time around the chosen readings (configs/methods/, chosen by scripts/tune.py on
the tuning environments): for each reading of the text (READINGS below), every value that was not
chosen; the FS and AF box half-size from 0.15 to 0.75 m; the three obstacle costs; and the
all-literal readings (configs/methods/literal/ with the printed obstacle cost). Each row runs on
the paper's four environments (configs/study/paper.yaml) and on the 20 evaluation environments
(configs/study/evaluation.yaml), 20 trials each, and is checked with `formbench claims`. Runs are
shared through one run cache, so a row simulates only the runs its reading changes.

  scripts/study [--out DIR] [--jobs N] [--rows LABEL,...] [--trials N]
writes one folder per set and row under DIR (tables, claims.json; runs/ are not committed) and
the rows x claims table as robustness.md and robustness.json in DIR, default DIR = results/study.
"""
import argparse
import csv
import glob
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import tune  # noqa: E402  (the coordinates and their candidates: one place)

SETS = {"paper": "configs/study/paper.yaml", "evaluation": "configs/study/evaluation.yaml"}
PLANNERS = tune.PLANNERS
LITERAL_METHODS = "[../methods/literal/fp-aw.yaml, ../methods/literal/fp.yaml, ../methods/literal/fs.yaml, ../methods/literal/af.yaml]"
OBSTACLE_COSTS = ["obstacle_within_radius", "obstacle", "obstacle_nearest"]  # the chosen one first
BOX_SIZES = [0.15, 0.25, 0.5, 0.75]
# The readings of what the paper leaves open. zeta and the weight floor were tuned too, but they
# are numerical choices, not readings of the text; their effect is in results/tuning/tuning.md.
READINGS = ["protection neighbours", "validation point", "weight fit"]


def rows(choice):
    """(label, coordinate, --set list) of every row, the chosen readings first."""
    out = [("chosen readings", "-", [])]
    for name, methods, _, candidates in tune.COORDINATES:
        if name not in READINGS:
            continue  # the boxes are varied together below
        for k, (label, keys) in enumerate(candidates):
            if label == choice[name]:
                continue
            explicit = keys if k > 0 else tune.LITERAL_KEYS[name]
            out.append((f"{name} = {label}", name, [f"methods.{m}.{key}" for m in methods for key in explicit]))
    chosen_box = {choice["FS box half-size"], choice["AF box half-size"]}
    for h in BOX_SIZES:
        if chosen_box == {f"{h} m"}:
            continue  # the chosen readings' row
        out.append((f"FS and AF box half-size = {h} m", "box half-size",
                    [f"methods.{m}.box.half_{side}_m={h}" for m in ("FS", "AF") for side in ("length", "width")]))
    for cost in OBSTACLE_COSTS[1:]:
        out.append((f"obstacle cost = {cost}", "obstacle cost",
                    [f"true_costs=[protection, {cost}, violation]"]))
    out.append(("all literal readings", "literal",
                [f"methods={LITERAL_METHODS}", "true_costs=[protection, obstacle, violation]"]))
    return out


def slug(label):
    return re.sub(r"[^A-Za-z0-9.]+", "-", label).strip("-")


def safety(folder):
    """Mean Robotarium collision count per run, per method."""
    counts = {}
    for path in glob.glob(os.path.join(folder, "runs", "*.json")):
        with open(path) as f:
            record = json.load(f)
        if record.get("status") == "ok":  # a failed run has no counts (tables.csv counts failures)
            counts.setdefault(record["method"], []).append(record["safety"]["collision"])
    return {m: sum(v) / len(v) for m, v in counts.items()}


def totals(folder):
    """Table 1 (protection) and Table 2 (ALL) totals per method, from tables.csv."""
    t1, t2 = {}, {}
    with open(os.path.join(folder, "tables.csv")) as f:
        for row in csv.DictReader(f):
            if row["environment"] != "TOTAL" or row["relative"] == "":
                continue
            if row["true_cost"] == "protection":
                t1[row["method"]] = float(row["relative"])
            elif row["true_cost"] == "ALL":
                t2[row["method"]] = float(row["relative"])
    return t1, t2


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "results/study"))
    parser.add_argument("--jobs", type=int, default=0)
    parser.add_argument("--trials", type=int, default=0, help="override the sets' 20 trials (for a quick look)")
    parser.add_argument("--rows", default="", help="comma-separated row labels (default: all)")
    parser.add_argument("--runs-only", action="store_true",
                        help="only run the simulations (a later call without it reads them back)")
    parser.add_argument("--choice", default=os.path.join(ROOT, "results/tuning/choice.json"))
    args = parser.parse_args()
    binary = tune.binary()
    with open(args.choice) as f:
        choice = json.load(f)["choice"]
    selected = [r for r in rows(choice) if not args.rows or r[0] in args.rows.split(",")]
    cache = os.path.join(args.out, "cache")
    summary = []
    started = time.time()
    for label, coordinate, sets in selected:
        entry = {"row": label, "coordinate": coordinate, "overrides": sets, "sets": {}}
        for set_name, config in SETS.items():
            # A quick look with --trials gets folders of its own (a folder holds one config).
            folder = os.path.join(args.out, set_name, slug(label) + (f"-trials{args.trials}" if args.trials else ""))
            cmd = [binary, "run", os.path.join(ROOT, config), "--quiet", "--out", folder, "--cache", cache]
            if args.jobs:
                cmd.append(f"--jobs={args.jobs}")
            if args.trials:
                cmd.append(f"--set=trials={args.trials}")
            cmd += [f"--set={s}" for s in sets]
            t0 = time.time()
            subprocess.run(cmd, check=True)
            if args.runs_only:
                print(f"{label:45s} {set_name:10s} {time.time() - t0:6.1f} s (runs only)", flush=True)
                continue
            claims = subprocess.run([binary, "claims", folder], capture_output=True, text=True)
            if claims.returncode not in (0, 1):
                sys.exit(f"study: formbench claims failed on {folder}:\n{claims.stderr}")
            with open(os.path.join(folder, "claims.json")) as f:
                verdicts = json.load(f)
            t1, t2 = totals(folder)
            entry["sets"][set_name] = {"folder": os.path.relpath(folder, args.out), "claims": verdicts,
                                       "protection_total": t1, "all_total": t2,
                                       "collisions_per_run": safety(folder),
                                       "wall_s": round(time.time() - t0, 1)}
            print(f"{label:45s} {set_name:10s} {time.time() - t0:6.1f} s", flush=True)
        summary.append(entry)
    elapsed = time.time() - started
    if args.runs_only:
        print(f"study: runs of {len(summary)} rows in {elapsed:.0f} s")
        return
    with open(os.path.join(args.out, "robustness.json"), "w") as f:
        json.dump({"rows": summary, "wall_s": round(elapsed, 1), "jobs": args.jobs}, f, indent=1)
        f.write("\n")
    write_markdown(summary, elapsed, args)
    print(f"study: {len(summary)} rows in {elapsed:.0f} s")


def claim_cell(claim):
    """'holds 0.81 [0.74, 0.86] r:holds' from one claim of claims.json (docs/results.md)."""
    def number(x):
        return "undefined" if x is None else f"{x:.2f}"  # claims.json writes null when undefined
    interval = claim["interval"]
    sure = "" if claim.get("confident", True) else "?"
    rank = claim.get("rank_opinion", {}).get("verdict", "-")
    return (f"{claim['verdict']}{sure} {number(claim['value'])} [{number(interval['low'])}, "
            f"{number(interval['high'])}] r:{rank}")


def write_markdown(summary, elapsed, args):
    lines = ["# Claims under every reading (scripts/study)", "",
             "Each cell: verdict of `formbench claims` (a `?` when the bootstrap 95% interval crosses the",
             "threshold), the claim's value, its interval, and `r:` the mean-rank second opinion. Claims (configs/claims/paper.yaml): (a) planning",
             "cuts protection by about 75% against FS and AF; (b) FP-AW lowest Table 2 total, >= 20% below every",
             "other; (c) FP worst on Table 2; (d) FP-AW on par with FP on protection. Targets of issue 12:",
             "T1 ratio = FP-AW's protection total / min(FS's, AF's) (target <= 0.5); collisions = mean",
             "Robotarium collision count per run of FP-AW / FP.", ""]
    for set_name in SETS:
        lines += [f"## {set_name} environments", "",
                  "| reading | (a) | (b) | (c) | (d) | T1 ratio | collisions FP-AW / FP |",
                  "|---|---|---|---|---|---:|---:|"]
        for entry in summary:
            s = entry["sets"][set_name]
            claims = {c["id"]: c for c in s["claims"]["claims"]}
            cells = [claim_cell(claims[k]) if k in claims else "-" for k in ("a", "b", "c", "d")]
            t1 = s["protection_total"]
            best_shape = min(t1.get("FS", 0.0), t1.get("AF", 0.0))
            ratio = t1.get("FP-AW", float("nan")) / best_shape if best_shape > 0 else float("nan")
            col = s["collisions_per_run"]
            lines.append(f"| {entry['row']} | " + " | ".join(cells) +
                         f" | {ratio:.2f} | {col.get('FP-AW', 0):.0f} / {col.get('FP', 0):.0f} |")
        lines.append("")
    lines += [f"Wall time of the call that wrote this table: {elapsed:.0f} s with --jobs {args.jobs or 'all cores'} "
              "(runs already in the shared run cache are read, not simulated; a cold study's time is in "
              "docs/fidelity.md).", ""]
    with open(os.path.join(args.out, "robustness.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
