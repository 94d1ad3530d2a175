#!/usr/bin/env python3
"""The world calibration of issue 24 (docs/calibration.md): which reading of the paper's *world*
brings the baselines FS and AF to the raw means of the commented-out "Average True Cost" table.

The rule of round 1, written and committed before it was run (its results: results/calibration/round1):

  data     FS and AF only (they have no planner settings to favour; FP and FP-AW are never run
           here), on the calibration environments only: the generator's scenes of seeds 3001-3008
           (environments/calibration/ holds today's generator's), 3 trials each, 3000 steps, the
           experiment configs/calibration.yaml with --set;
  target   the table's FS and AF ranges per step: P in [0.40, 0.67], O in [0.07, 0.18],
           V in [2.51, 3.69]; and its "some agents so far away they cannot be seen", measured as
           F = the mean over steps of the largest agent-leader distance (method_summary
           mean_max_leader_distance_m), which must be at least 0.5 m;
  measures P = protection under the candidate's protection normalisation, O =
           obstacle_within_radius (then the study's obstacle cost; the printed sum cannot be below
           0.265 per agent-obstacle pair in this arena, so the table's O is not it), V = violation;
  distance r(x) = (lo - x) / lo below a range, (x - hi) / hi above it, 0 inside; for F,
           max(0, (0.5 - F) / 0.5). D = the mean over FS and AF and the 8 environments of
           (r(P) + r(O) + r(V) + r(F)) / 4, each cell the mean over its trials;
  ties     D within 1e-9: the lower D_mid (the mean over the same cells of |x - mid| / mid for
           P, O and V, mid the middle of the range), then the fewer coordinates away from today's
           world, then the earlier candidate in the order below;
  search   stage 0 (reported, chooses nothing): every candidate of every coordinate with the others
           at today's world; stage 1: the full grid of GRID (every scene family, box and leader
           speed) under each protection normalisation; stage 2: coordinate descent from stage 1's
           choice over STAGE2 in that order, each coordinate's candidates with the others at the
           current choice, the incumbent kept on a tie, passes until one changes nothing (at most
           3). The choice is stage 2's last point.

Round 2 (written and committed after round 1's results, before it was run; docs/calibration.md
says why) keeps all of that but two things: every term of D and of D_mid is capped at 1, and its
grid (GRID_ROUND2) sets the threats' and the obstacles' distance from the route apart, with
obstacles also 0.5 m or more from it and 2 of them.

  scripts/calibrate.py [--round 1|2] [--out DIR] [--trials N] [--jobs N] [--lock FILE] [--smoke]
writes calibration.md (every candidate's distance and the choice), candidates.csv (every
candidate's means) and choice.json (the chosen world) into DIR, default
results/calibration/round<N> (round 2 by default). --smoke runs the mechanics on two scenes of
seeds 9001-9002 (never used for anything), 30 steps, 1 trial and two candidates per coordinate,
into DIR (for tests/scripts/calibrate_test.py).
  scripts/calibrate.py --write-world [--round 1|2] [--out DIR]
then generates environments/calibrated/ from choice.json's generator settings: cenv1-4 (seeds
3101-3104, the reported set) and ceval01-20 (seeds 3201-3220, the evaluation set).
  scripts/calibrate.py --transfer [--jobs N]
runs FS and AF of the calibrated world (configs/study/calibrated-*.yaml) on those fresh scenes,
3 trials, and writes transfer.md into DIR: how far the calibration carries. It chooses nothing.
"""
import argparse
import csv
import glob
import hashlib
import itertools
import json
import math
import os
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import run_common  # noqa: E402
METHODS = ["FS", "AF"]
SEEDS = list(range(3001, 3009))
SMOKE_SEEDS = [9001, 9002]
REPORTED_SEEDS = list(range(3101, 3105))
EVALUATION_SEEDS = list(range(3201, 3221))
TARGET = {"P": (0.40, 0.67), "O": (0.07, 0.18), "V": (2.51, 3.69)}
FAR_M = 0.5  # F must be at least this
TIE = 1e-9

# A coordinate: (name, candidates); a candidate: (label, generator options, --set keys). The first
# candidate is today's world. Generator options are `formbench env generate` flags; keys are
# --set overrides of configs/calibration.yaml ("methods.X" for FS and AF alike is written out).
BOTH = [f"methods.{m}." for m in METHODS]


def both(*keys):
    return [p + k for p in BOTH for k in keys]


def box(h):
    return both(f"box.half_length_m={h}", f"box.half_width_m={h}")


GRID = [
    ("threats", [("3", {"--threats": 3}, []), ("6", {"--threats": 6}, [])]),
    ("obstacles", [("3", {"--obstacles": 3}, []), ("6", {"--obstacles": 6}, [])]),
    ("distance from the route", [
        (">= 0.25 m", {"--clearance": 0.25}, []),
        (">= 0.05 m", {"--clearance": 0.05}, []),
        ("0.05-0.3 m", {"--clearance": 0.05, "--threat-max-distance": 0.3, "--obstacle-max-distance": 0.3}, []),
    ]),
    ("box half-size", [(f"{h} m", {}, box(h)) for h in (0.15, 0.25, 0.35, 0.5, 0.75)]),
    ("leader speed", [(f"{v} m/s", {}, [f"leader.speed_limit_m_s={v}"]) for v in (0.1, 0.15, 0.2)]),
]
NORMALISATION = ("protection normalisation", [
    ("mean_over_threats", {}, ["true_cost_parameters.protection_normalisation=mean_over_threats"]),
    ("sum_over_threats", {}, ["true_cost_parameters.protection_normalisation=sum_over_threats"]),
])
STAGE2 = [
    NORMALISATION,
    ("controller gains", [(f"{k} /s", {}, ["methods.FS.controller.gain_per_s=" + str(k),
                                           "methods.AF.affine.follower_gain_per_s=" + str(k),
                                           "methods.AF.affine.leader_gain_per_s=" + str(k)])
                          for k in (1.0, 0.5, 2.0)]),
    ("agents' speed limit", [(f"{v} m/s", {}, ["methods.FS.controller.speed_limit_m_s=" + str(v),
                                               "methods.AF.affine.speed_limit_m_s=" + str(v)] +
                              both(f"barrier_certificate.magnitude_limit_m_s={v}"))
                             for v in (0.2, 0.15, 0.1)]),
    ("certificate gain", [(f"{g}", {}, both(f"barrier_certificate.barrier_gain={g}",
                                            f"barrier_certificate.obstacle_gain={g}"))
                          for g in (100, 10, 1000)]),
    ("certificate safety radius", [(f"{r} m", {}, both(f"barrier_certificate.safety_radius_m={r}",
                                                      f"barrier_certificate.obstacle_safety_radius_m={r}"))
                                   for r in (0.17, 0.12, 0.22)]),
    ("leader when agents lag", [("drive", {}, []),
                                ("wait at 1.0 m", {}, ["leader.lag_policy=wait", "leader.lag_distance_m=1.0"])]),
]
GRID_ROUND1 = GRID
# Round 2 (docs/calibration.md, "Round 2"): the threats' and the obstacles' distance from the route
# apart, obstacles also farther than today and fewer, every distance term capped at 1.
GRID_ROUND2 = [
    ("threats", [("3", {"--threats": 3}, []), ("6", {"--threats": 6}, [])]),
    ("threats' distance from the route", [
        (">= 0.25 m", {"--clearance": 0.25}, []),
        (">= 0.05 m", {"--clearance": 0.05}, []),
        ("0.05-0.3 m", {"--clearance": 0.05, "--threat-max-distance": 0.3}, []),
    ]),
    ("obstacles", [("3", {"--obstacles": 3}, []), ("2", {"--obstacles": 2}, []), ("6", {"--obstacles": 6}, [])]),
    ("obstacles' distance from the route", [
        (">= 0.25 m", {"--obstacle-clearance": 0.25}, []),
        (">= 0.5 m", {"--obstacle-clearance": 0.5}, []),
    ]),
    ("box half-size", GRID[3][1]),
    ("leader speed", GRID[4][1]),
]
ROUND = 2
CAP = True  # round 2 caps every term of D and D_mid at 1


def select_round(n):
    global GRID, COORDINATES, NAMES, ROUND, CAP
    ROUND, CAP = n, n >= 2
    GRID = GRID_ROUND1 if n == 1 else GRID_ROUND2
    COORDINATES = GRID + STAGE2  # a world: one candidate index per coordinate
    NAMES = [name for name, _ in COORDINATES]


select_round(2)


class Calibration:
    def __init__(self, args):
        self.args = args
        self.seeds = SMOKE_SEEDS if args.smoke else SEEDS
        self.evaluated = {}  # run-deciding part of a world -> cells
        self.rows = []       # every candidate row of candidates.csv

    def command(self, cmd):
        if self.args.lock:
            cmd = ["flock", self.args.lock] + cmd
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)

    def candidate(self, world, name):
        index = NAMES.index(name)
        return COORDINATES[index][1][world[index]]

    def family(self, world):
        """The generator flags of a world (today's defaults left out) and its scene files."""
        flags = {}
        for i, (_, candidates) in enumerate(COORDINATES):
            flags.update(candidates[world[i]][1])
        key = ",".join(f"{k}={v}" for k, v in sorted(flags.items())) or "today"
        folder = os.path.join(self.args.out, "scenes", hashlib.sha1(key.encode()).hexdigest()[:10])
        files = []
        for k, seed in enumerate(self.seeds, start=1):
            path = os.path.join(folder, f"cal{k}.yaml")
            if not os.path.exists(path):
                os.makedirs(folder, exist_ok=True)
                cmd = [run_common.binary(), "env", "generate", "--seed", str(seed), "--name", f"cal{k}", "--out", path,
                       "--description", f"Calibration environment {k} of the world calibration "
                       "(scripts/calibrate.py, docs/calibration.md): FS and AF only, never reported"]
                for flag, value in sorted(flags.items()):
                    cmd += [flag, str(value)]
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            files.append(path)
        return key, files

    def sets(self, world):
        out = []
        for i, (_, candidates) in enumerate(COORDINATES):
            out += candidates[world[i]][2]
        return out

    def run_sets(self, world):
        """The --set keys that decide the runs (the normalisation is applied afterwards)."""
        norm = NAMES.index(NORMALISATION[0])
        return [s for i, (_, c) in enumerate(COORDINATES) if i != norm for s in c[world[i]][2]]

    def cells(self, world):
        """{(method, env): {"P_mean", "O", "V", "F", ...}} means over trials, from the run records."""
        family, files = self.family(world)
        sets = ["environments=[" + ", ".join(os.path.abspath(f) for f in files) + "]"] + self.run_sets(world)
        key = "\n".join([family] + sets)
        if key in self.evaluated:
            return self.evaluated[key]
        point = hashlib.sha1(key.encode()).hexdigest()[:12]
        folder = os.path.join(self.args.out, "runs", point)
        cmd = [run_common.binary(), "run", os.path.join(ROOT, "configs/calibration.yaml"), "--quiet", "--out", folder,
               "--cache", os.path.join(self.args.out, "cache"), f"--set=trials={self.args.trials}"]
        if self.args.smoke:
            cmd.append("--set=steps=30")
        if self.args.jobs:
            cmd.append(f"--jobs={self.args.jobs}")
        cmd += [f"--set={s}" for s in sets]
        self.command(cmd)
        cells = read_cells(folder, files)
        self.evaluated[key] = cells
        return cells

    def score(self, world):
        """(D, D_mid, per-method means, per-method ranges) of a world."""
        return score_cells(self.cells(world), self.candidate(world, NORMALISATION[0])[0])

    def record(self, stage, world, note=""):
        d, d_mid, means, ranges = self.score(world)
        row = {"stage": stage, "note": note, "D": d, "D_mid": d_mid,
               "changed": sum(1 for i in world if i != 0)}
        for i, (name, candidates) in enumerate(COORDINATES):
            row[name] = candidates[world[i]][0]
        for m in METHODS:
            for k in ("P", "O", "V", "F", "O_printed", "infeasible", "collisions"):
                row[f"{m} {k}"] = means[m][k]
            for k in ("P", "O", "V"):
                row[f"{m} {k} range"] = "%.3f-%.3f" % ranges[m][k]
        self.rows.append(row)
        print(f"{stage:8s} D {d:.4f} D_mid {d_mid:.4f}  " +
              "  ".join(f"{m} P {means[m]['P']:.3f} O {means[m]['O']:.3f} V {means[m]['V']:.2f} F {means[m]['F']:.2f}"
                        for m in METHODS) + "  " + world_label(world), flush=True)
        return row


def read_cells(folder, files):
    """{(method, env): {"P_mean", "P_sum", "O", "V", "F", ...}} means over trials, from the run records."""
    threats = {}
    for f in files:
        with open(f) as handle:
            scene = yaml.safe_load(handle)
        threats[scene["name"]] = len(scene["threats"])
    sums, failed = {}, []
    for path in glob.glob(os.path.join(folder, "runs", "*.json")):
        with open(path) as handle:
            record = json.load(handle)
        if record.get("status") != "ok":
            failed.append(record["id"])
            continue
        means, summary = record["means"], record["method_summary"]
        cell = sums.setdefault((record["method"], record["environment"]), {})
        values = {"P_mean": means["protection"], "O": means["obstacle_within_radius"],
                  "V": means["violation"], "F": summary["mean_max_leader_distance_m"],
                  "O_printed": means["obstacle"], "infeasible": summary["certificate"]["infeasible"],
                  "collisions": record["safety"]["collision"]}
        for k, v in values.items():
            cell[k] = cell.get(k, 0.0) + v
        cell["n"] = cell.get("n", 0) + 1
    if failed:
        sys.exit(f"calibrate.py: {len(failed)} run(s) failed in {folder} (e.g. {failed[0]}): the rule "
                 "compares complete sets of runs only")
    cells = {}
    for (m, e), cell in sums.items():
        n = cell.pop("n")
        cells[(m, e)] = {k: v / n for k, v in cell.items()}
        cells[(m, e)]["P_sum"] = cells[(m, e)]["P_mean"] * threats[e]
        cells[(m, e)]["T"] = threats[e]
    expected = len(METHODS) * len(files)
    if len(cells) != expected:
        sys.exit(f"calibrate.py: {folder} has {len(cells)} method x environment cells, expected {expected}")
    return cells


def score_cells(cells, normalisation):
    """(D, D_mid, per-method means, per-method ranges over the environments) of the cells."""
    p_key = "P_mean" if normalisation == "mean_over_threats" else "P_sum"
    d, d_mid, per_method = [], [], {}
    for (m, _), c in sorted(cells.items()):
        x = {"P": c[p_key], "O": c["O"], "V": c["V"]}
        r = []
        cap = 1.0 if CAP else math.inf
        for cost, (lo, hi) in TARGET.items():
            r.append(min(cap, (lo - x[cost]) / lo if x[cost] < lo else (x[cost] - hi) / hi if x[cost] > hi else 0.0))
            mid = 0.5 * (lo + hi)
            d_mid.append(min(cap, abs(x[cost] - mid) / mid))
        r.append(max(0.0, (FAR_M - c["F"]) / FAR_M))
        d.append(sum(r) / 4.0)
        acc = per_method.setdefault(m, {})
        for k, v in {**x, "F": c["F"], "O_printed": c["O_printed"], "infeasible": c["infeasible"],
                     "collisions": c["collisions"]}.items():
            acc.setdefault(k, []).append(v)
    means = {m: {k: sum(v) / len(v) for k, v in acc.items()} for m, acc in per_method.items()}
    ranges = {m: {k: (min(v), max(v)) for k, v in acc.items()} for m, acc in per_method.items()}
    return sum(d) / len(d), sum(d_mid) / len(d_mid), means, ranges


def world_label(world):
    return "; ".join(f"{name} {COORDINATES[i][1][world[i]][0]}" for i, name in enumerate(NAMES) if world[i] != 0) \
        or "today's world"


def better(a, b):
    """Is row a strictly preferred to row b (the rule's order, the earlier candidate wins ties)?"""
    if abs(a["D"] - b["D"]) > TIE:
        return a["D"] < b["D"]
    if abs(a["D_mid"] - b["D_mid"]) > TIE:
        return a["D_mid"] < b["D_mid"]
    return a["changed"] < b["changed"]


def smoke_coordinates():
    """Two candidates per coordinate (the mechanics, for the script's test)."""
    global COORDINATES, GRID, STAGE2, NAMES
    GRID = [(n, c[:2]) for n, c in GRID]
    STAGE2 = [(n, c[:2]) for n, c in STAGE2]
    COORDINATES = GRID + STAGE2
    NAMES = [name for name, _ in COORDINATES]


def table(rows, columns):
    out = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" if c in NAMES or c in ("stage", "note") else "---:"
                                                          for c in columns) + "|"]
    for r in rows:
        out.append("| " + " | ".join(("%.3f" % r[c]) if isinstance(r[c], float) else str(r[c]) for c in columns) + " |")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--round", type=int, choices=(1, 2), default=2)
    parser.add_argument("--out", default="", help="default results/calibration/round<N>")
    parser.add_argument("--trials", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=0)
    parser.add_argument("--lock", default="", help="hold this flock(1) lock around every formbench run")
    parser.add_argument("--smoke", action="store_true")
    parser.add_argument("--write-world", action="store_true")
    parser.add_argument("--transfer", action="store_true")
    args = parser.parse_args()
    select_round(args.round)
    args.out = args.out or os.path.join(ROOT, f"results/calibration/round{args.round}")
    if args.write_world:
        return write_world(args)
    if args.transfer:
        return transfer(args)
    if args.smoke:
        smoke_coordinates()
        args.trials = 1
    os.makedirs(args.out, exist_ok=True)
    cal = Calibration(args)
    today = [0] * len(COORDINATES)
    if not args.smoke:  # today's family must be the committed calibration scenes
        _, files = cal.family(today)
        for k, f in enumerate(files, start=1):
            with open(f) as a, open(os.path.join(ROOT, f"environments/calibration/cal{k}.yaml")) as b:
                if a.read() != b.read():
                    sys.exit(f"calibrate.py: {f} differs from environments/calibration/cal{k}.yaml")

    # Stage 0: one coordinate at a time from today's world (reported; it chooses nothing).
    stage0 = [cal.record("0", today, "today's world")]
    for i, (name, candidates) in enumerate(COORDINATES):
        for k in range(1, len(candidates)):
            world = list(today)
            world[i] = k
            stage0.append(cal.record("0", world, f"{name} = {candidates[k][0]}"))

    # Stage 1: the full grid (x the normalisations).
    stage1 = []
    norm = NAMES.index(NORMALISATION[0])
    for combo in itertools.product(*(range(len(c)) for _, c in GRID)):
        for n in range(len(NORMALISATION[1])):
            world = list(combo) + [0] * len(STAGE2)
            world[norm] = n
            stage1.append((cal.record("1", world), world))
    best_row, best = stage1[0]
    for row, world in stage1[1:]:
        if better(row, best_row):
            best_row, best = row, world

    s1_world, s1_best = list(best), best_row
    # Stage 2: coordinate descent over STAGE2 from stage 1's choice.
    stage2 = []
    for sweep in range(1, 4):
        changed = False
        for name, candidates in STAGE2:
            i = NAMES.index(name)
            rows = []
            for k in range(len(candidates)):
                world = list(best)
                world[i] = k
                row = cal.record(f"2.{sweep}", world, f"{name} = {candidates[k][0]}")
                rows.append((row, world, k))
                stage2.append((sweep, name, row, k == best[i]))
            chosen = next(r for r in rows if r[2] == best[i])  # the incumbent
            for r in rows:
                if better(r[0], chosen[0]):
                    chosen = r
            changed |= chosen[2] != best[i]
            best, best_row = chosen[1], chosen[0]
        if not changed:
            break
    write_report(cal, stage0, stage1, s1_world, s1_best, stage2, best, best_row, args)


def world_parts(world):
    """The chosen world as generator flags, experiment keys and method keys, where it is not today's."""
    flags, experiment, methods = {}, [], []
    for i, (_, candidates) in enumerate(COORDINATES):
        if world[i] == 0:
            continue
        _, f, keys = candidates[world[i]]
        flags.update(f)
        for k in keys:
            (methods if k.startswith("methods.") else experiment).append(k)
    return flags, experiment, methods


def write_report(cal, stage0, stage1, s1_world, s1_best, stage2, best, best_row, args):
    columns = ["D", "D_mid"] + [f"{m} {k}" for m in METHODS for k in ("P", "O", "V", "F")]
    version = run_common.version()
    capped = " Every term is capped at 1 (round 2)." if CAP else ""
    title = ("# World calibration (scripts/calibrate.py) on the calibration environments" if ROUND == 1 else
             f"# World calibration, round {ROUND} (scripts/calibrate.py --round {ROUND}) on the calibration environments")
    report = [title, "",
              f"FS and AF only; {len(cal.seeds)} environments (seeds {cal.seeds[0]}-{cal.seeds[-1]}), "
              f"{args.trials} trial(s) each; formbench {version}. The rule: docs/calibration.md and the script's "
              "docstring. Target per step: P 0.40-0.67, O 0.07-0.18, V 2.51-3.69, F (mean farthest agent-leader "
              "distance) >= 0.5 m. D = mean over FS, AF and the environments of (r(P) + r(O) + r(V) + r(F)) / 4, "
              "r the relative distance outside the range (0 inside); D_mid = the mean relative distance of P, O, V "
              "to the middle of their ranges (the tie-break)." + capped + " Columns: means over the environments.", "",
              "## Stage 0: one coordinate at a time from today's world (chooses nothing)", ""]
    report += table(stage0, ["note"] + columns)
    report += ["", "## Stage 1: the full grid, every candidate", ""]
    report += table([r for r, _ in stage1], [n for n, _ in GRID] + [NORMALISATION[0]] + columns)
    report += ["", f"Stage 1's choice: **{world_label(s1_world)}** (D = {s1_best['D']:.4f}).", ""]
    report += ["", "### Stage 1's main effects: mean over the grid points with each level", ""]
    effect_rows = []
    for name, candidates in GRID + [NORMALISATION]:
        for label, _, _ in candidates:
            sel = [r for r, _ in stage1 if r[name] == label]
            effect_rows.append({"factor": name, "level": label, **{c: sum(r[c] for r in sel) / len(sel) for c in columns}})
    report += ["| factor | level | " + " | ".join(columns) + " |", "|---|---|" + "---:|" * len(columns)]
    for r in effect_rows:
        report.append(f"| {r['factor']} | {r['level']} | " + " | ".join("%.3f" % r[c] for c in columns) + " |")
    report += ["", "## Stage 2: coordinate descent from stage 1's choice", ""]
    report += ["| pass | coordinate | candidate | " + " | ".join(columns) + " | incumbent |",
               "|---|---|---|" + "---:|" * len(columns) + "---|"]
    for sweep, name, row, incumbent in stage2:
        report.append(f"| {sweep} | {name} | {row[name]} | " + " | ".join("%.3f" % row[c] for c in columns) +
                      f" | {'yes' if incumbent else ''} |")
    flags, experiment, methods = world_parts(best)
    report += ["", "## The choice", "", f"**{world_label(best)}**: D = {best_row['D']:.4f} (today's world: "
               f"{stage0[0]['D']:.4f}); stage 1's best grid point had D = {s1_best['D']:.4f}.", "",
               "| method | P | O | V | F [m] | P range | O range | V range | printed obstacle | infeasible QPs | collisions |",
               "|---|---:|---:|---:|---:|---|---|---|---:|---:|---:|"]
    for m in METHODS:
        report.append(f"| {m} | {best_row[m + ' P']:.3f} | {best_row[m + ' O']:.3f} | {best_row[m + ' V']:.3f} | "
                      f"{best_row[m + ' F']:.3f} | {best_row[m + ' P range']} | {best_row[m + ' O range']} | "
                      f"{best_row[m + ' V range']} | {best_row[m + ' O_printed']:.2f} | {best_row[m + ' infeasible']:.1f} | "
                      f"{best_row[m + ' collisions']:.1f} |")
    generator = " ".join(f"{k} {v}" for k, v in sorted(flags.items())) or "(today's)"
    report += ["", "Ranges: over the environments (each the mean of its trials).", "",
               f"Generator flags: `{generator}`", "",
               "Overrides of configs/calibration.yaml where the choice is not today's world:", "", "```"]
    report += (experiment + methods or ["(none)"]) + ["```", ""]
    run_common.write_markdown(args.out, "calibration.md", report)
    with open(os.path.join(args.out, "candidates.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(cal.rows[0].keys()), lineterminator="\n")
        writer.writeheader()
        for row in cal.rows:
            writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    choice = {"world": {name: COORDINATES[i][1][best[i]][0] for i, name in enumerate(NAMES)},
              "generator_flags": flags, "experiment_overrides": experiment, "method_overrides": methods,
              "D": best_row["D"], "D_today": stage0[0]["D"], "trials": args.trials, "seeds": cal.seeds}
    if ROUND > 1:
        choice["round"] = ROUND
    run_common.write_json(args.out, "choice.json", choice)
    print(f"choice: {world_label(best)} (D {best_row['D']:.4f}; today's {stage0[0]['D']:.4f})")


def transfer(args):
    """FS and AF of the calibrated world on its own fresh scenes (configs/study/calibrated-*.yaml):
    how far the calibration carries beyond the calibration environments. Chooses nothing."""
    with open(os.path.join(args.out, "choice.json")) as f:
        choice = json.load(f)
    methods = "[" + ", ".join(os.path.join(ROOT, f"configs/methods/calibrated/{m}.yaml") for m in ("fs", "af")) + "]"
    version = run_common.version()
    report = ["# The calibrated world's FS and AF on fresh scenes (scripts/calibrate.py --transfer)", "",
              f"configs/study/calibrated-paper.yaml and calibrated-evaluation.yaml with FS and AF only, {args.trials} "
              f"trial(s); formbench {version}. Chooses nothing: the world was chosen on the calibration environments "
              "(calibration.md). D as in the rule of this round; columns: means over the environments, ranges over them.", "",
              "| scenes | D | method | P | O | V | F [m] | P range | V range | collisions |",
              "|---|---:|---|---:|---:|---:|---:|---|---|---:|"]
    for name in ("calibrated-paper", "calibrated-evaluation"):
        config = os.path.join(ROOT, f"configs/study/{name}.yaml")
        with open(config) as f:
            files = [os.path.normpath(os.path.join(os.path.dirname(config), e)) for e in yaml.safe_load(f)["environments"]]
        folder = os.path.join(args.out, "transfer", name)
        cmd = [run_common.binary(), "run", config, "--quiet", "--out", folder, "--cache", os.path.join(args.out, "cache"),
               f"--set=trials={args.trials}", f"--set=methods={methods}"]
        if args.jobs:
            cmd.append(f"--jobs={args.jobs}")
        Calibration(args).command(cmd)
        d, _, means, ranges = score_cells(read_cells(folder, files), choice["world"][NORMALISATION[0]])
        for m in METHODS:
            report.append(f"| {name} ({len(files)}) | {d:.3f} | {m} | {means[m]['P']:.3f} | {means[m]['O']:.3f} | "
                          f"{means[m]['V']:.3f} | {means[m]['F']:.3f} | {ranges[m]['P'][0]:.3f}-{ranges[m]['P'][1]:.3f} | "
                          f"{ranges[m]['V'][0]:.3f}-{ranges[m]['V'][1]:.3f} | {means[m]['collisions']:.1f} |")
    report.append("")
    run_common.write_markdown(args.out, "transfer.md", report)
    print("\n".join(report))


def write_world(args):
    """environments/calibrated/ from choice.json's generator flags."""
    with open(os.path.join(args.out, "choice.json")) as f:
        choice = json.load(f)
    folder = os.path.join(ROOT, "environments/calibrated")
    os.makedirs(folder, exist_ok=True)
    flags = [str(x) for k, v in sorted(choice["generator_flags"].items()) for x in (k, v)]
    sets = [(f"cenv{k}", seed, f"Calibrated-world environment {k} (reported)")
            for k, seed in enumerate(REPORTED_SEEDS, start=1)]
    sets += [(f"ceval{k:02d}", seed, f"Calibrated-world evaluation environment {k}: never used for the calibration")
             for k, seed in enumerate(EVALUATION_SEEDS, start=1)]
    for name, seed, description in sets:
        subprocess.run([run_common.binary(), "env", "generate", "--seed", str(seed), "--name", name, "--description",
                        description + " (docs/calibration.md)", "--out", os.path.join(folder, name + ".yaml")] + flags,
                       check=True, stdout=subprocess.DEVNULL)
    used = " ".join(flags) or "today's generator"
    print(f"wrote {len(sets)} scenes into {folder} with {used}")


if __name__ == "__main__":
    main()
