#!/usr/bin/env python3
"""Markdown tables for docs/reproduction.md from formbench tables.csv files (numpy-free).

  scripts/reproduction_tables.py table1 results/paper/tables.csv
  scripts/reproduction_tables.py table2 results/paper/tables.csv
  scripts/reproduction_tables.py fits results/paper-fit-simplex/tables.csv results/paper-fit-scaled/tables.csv results/paper/tables.csv
  scripts/reproduction_tables.py ci results/paper-trials20/tables.csv     (means with 95% confidence intervals)
"""
import csv
import math
import sys

PAPER_T1 = {"env1": [1.00, 1.22, 3.59, 5.69], "env2": [1.80, 1.00, 4.21, 11.40],
            "env3": [1.18, 1.00, 3.12, 7.76], "env4": [1.04, 1.00, 4.26, 4.85]}
PAPER_T2 = {("env1", "protection"): [1.00, 1.22, 3.59, 5.69], ("env1", "obstacle"): [1.00, 16.65, 6.20, 1.41],
            ("env1", "violation"): [1.00, 1.12, 1.24, 1.24], ("env2", "protection"): [1.80, 1.00, 4.21, 11.40],
            ("env2", "obstacle"): [3.73, 14.52, 4.73, 1.00], ("env2", "violation"): [1.07, 1.00, 1.17, 2.03],
            ("env3", "protection"): [1.18, 1.00, 3.12, 7.76], ("env3", "obstacle"): [2.29, 15.51, 2.59, 1.00],
            ("env3", "violation"): [1.30, 1.00, 1.01, 1.52], ("env4", "protection"): [1.04, 1.00, 4.26, 4.85],
            ("env4", "obstacle"): [10.59, 27.21, 12.75, 1.00], ("env4", "violation"): [1.00, 1.75, 1.49, 1.32]}
METHODS = ["FP-AW", "FP", "FS", "AF"]
# Student t quantiles (0.975) by degrees of freedom.
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 14: 2.145, 19: 2.093, 29: 2.045, 39: 2.023}


def load(path):
    with open(path, newline="") as f:
        return {(r["true_cost"], r["environment"], r["method"]): r for r in csv.DictReader(f)}


def rel(t, cost, env, m):
    v = t.get((cost, env, m), {}).get("relative", "")
    return float(v) if v else float("nan")


def table1(path):
    t = load(path)
    print("| environment | " + " | ".join(f"{m} (ours) | {m} (paper)" for m in METHODS) + " |")
    print("|---|" + "---:|" * (2 * len(METHODS)))
    for env in ["env1", "env2", "env3", "env4"]:
        cells = [f"{rel(t, 'protection', env, m):.2f} | {PAPER_T1[env][i]:.2f}" for i, m in enumerate(METHODS)]
        print(f"| {env} | " + " | ".join(cells) + " |")
    paper_tot = [sum(PAPER_T1[e][i] for e in PAPER_T1) for i in range(4)]
    cells = [f"**{rel(t, 'protection', 'TOTAL', m):.2f}** | {paper_tot[i]:.2f}" for i, m in enumerate(METHODS)]
    print("| Total Sum | " + " | ".join(cells) + " |")


def table2(path):
    t = load(path)
    print("| environment | true cost | " + " | ".join(f"{m} (ours) | {m} (paper)" for m in METHODS) + " |")
    print("|---|---|" + "---:|" * (2 * len(METHODS)))
    for env in ["env1", "env2", "env3", "env4"]:
        for cost, short in [("protection", "P"), ("obstacle", "O"), ("violation", "V")]:
            cells = [f"{rel(t, cost, env, m):.2f} | {PAPER_T2[(env, cost)][i]:.2f}" for i, m in enumerate(METHODS)]
            print(f"| {env} | {short} | " + " | ".join(cells) + " |")
    paper_tot = [27.00, 82.98, 46.36, 40.23]
    cells = [f"**{rel(t, 'ALL', 'TOTAL', m):.2f}** | {paper_tot[i]:.2f}" for i, m in enumerate(METHODS)]
    print("| Total Sum | | " + " | ".join(cells) + " |")


def fits(paths):
    tables = [load(p) for p in paths]
    labels = ["simplex (as printed)", "scaled", "affine"]
    print("| FP-AW fit | P total | O total | V total | ALL total | FP ALL | FS ALL | AF ALL |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for label, t in zip(labels, tables):
        row = [rel(t, c, "TOTAL", "FP-AW") for c in ["protection", "obstacle", "violation", "ALL"]]
        row += [rel(t, "ALL", "TOTAL", m) for m in ["FP", "FS", "AF"]]
        print(f"| {label} | " + " | ".join(f"{v:.2f}" for v in row) + " |")


def ci(path):
    t = load(path)
    print("| true cost | environment | " + " | ".join(METHODS) + " |")
    print("|---|---|" + "---:|" * len(METHODS))
    for cost in ["protection", "obstacle", "violation"]:
        for env in ["env1", "env2", "env3", "env4"]:
            cells = []
            for m in METHODS:
                r = t[(cost, env, m)]
                n = int(r["trials"])
                mean, sd = float(r["mean"]), float(r["std"])
                q = T975.get(n - 1, 1.96)
                cells.append(f"{mean:.4g} ± {q * sd / math.sqrt(n):.2g}")
            print(f"| {cost} | {env} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    kind, args = sys.argv[1], sys.argv[2:]
    {"table1": lambda: table1(args[0]), "table2": lambda: table2(args[0]), "fits": lambda: fits(args),
     "ci": lambda: ci(args[0])}[kind]()
