#!/usr/bin/python3
"""Markdown tables for docs/reproduction.md from formbench result folders.

  scripts/reproduction_tables.py table1 results/paper
  scripts/reproduction_tables.py table2 results/paper
  scripts/reproduction_tables.py fits FOLDER_FIT_SIMPLEX FOLDER_FIT_SCALED results/paper
  scripts/reproduction_tables.py ci results/study/paper/chosen-readings   (means with 95% confidence intervals)

Each argument is a result folder or its tables.csv. Environments, methods and true costs, and
their order, are those of the folder's tables; the paper's printed values (below) are shown
beside ours where the paper has the same name. `fits` compares folders that differ in the fit of
the method that observes the true cost (the one with a run per true cost in manifest.json): one
row per folder, labelled with that method's adaptive_weights.fit.
"""

import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import plot_common as pc  # noqa: E402

# The paper's printed tables live in one place, configs/claims/paper_tables.yaml (also read by
# `formbench claims` and the tests); keyed here by the paper's names.
PAPER_TABLES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                            "configs", "claims", "paper_tables.yaml")


def load_paper_tables(path=PAPER_TABLES):
    """(Table 1's cost, Table 1 {env: {method: v}}, Table 2 {(env, cost): {method: v}} with the
    file's corrections applied, Table 2's printed Total Sum {method: v})."""
    d = pc.load_yaml(path)
    methods = d["methods"]
    name = {c["label"]: c["names"][0] for c in d["true_costs"]}  # P -> protection, ...
    per_method = lambda values: dict(zip(methods, values))  # noqa: E731
    t1 = {env: per_method(v) for env, v in d["table1"]["rows"].items()}
    t2 = {(env, name[label]): per_method(v) for env, row in d["table2"]["rows"].items() for label, v in row.items()}
    for fix in d.get("corrections", []):
        t2[(fix["environment"], name[fix["true_cost"]])] = t1[fix["environment"]]
    return name[d["table1"]["true_cost"]], t1, t2, per_method(d["table2"]["total_sum"])


PAPER_TABLE1_COST, PAPER_TABLE1, PAPER_TABLE2, PAPER_TABLE2_TOTAL = load_paper_tables()
PAPER_FIT = "simplex"  # the fit the paper prints
# Student t quantiles (0.975) by degrees of freedom; 1.96 for others.
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 14: 2.145, 19: 2.093, 29: 2.045, 39: 2.023}


class Results:
    """The tables of one result folder, with its names in the folder's order."""

    def __init__(self, path):
        self.tables_csv = os.path.join(path, "tables.csv") if os.path.isdir(path) else path
        self.folder = os.path.dirname(os.path.abspath(self.tables_csv))
        records, self.costs, self.envs, self.methods = pc.read_tables(self.tables_csv)
        self.rows = {(r["true_cost"], r["environment"], r["method"]): r for r in records}

    def relative(self, cost, env, method):
        rec = self.rows.get((cost, env, method))
        return math.nan if rec is None else rec["relative"]

    def manifest(self):
        path = os.path.join(self.folder, "manifest.json")
        try:
            with open(path, encoding="utf-8") as f:
                return json.load(f)
        except (OSError, ValueError) as e:
            raise pc.InputError(f"cannot read '{path}': {e}") from None


def short_names(costs):
    """P, O, V for protection, obstacle, violation: initials when they tell the costs apart."""
    initials = [c[0].upper() for c in costs]
    return dict(zip(costs, initials)) if len(set(initials)) == len(costs) else {c: c for c in costs}


def cell(value):
    return "n/a" if not math.isfinite(value) else f"{value:.2f}"


def paper_methods(methods, paper):
    """Which of our methods have a column in the paper's table."""
    return {m for m in methods if any(m in row for row in paper.values())}


def ours_and_paper(header_prefix, methods, in_paper):
    cols = []
    for m in methods:
        cols += [f"{m} (ours)"] + ([f"{m} (paper)"] if m in in_paper else [])
    print(f"| {header_prefix} | " + " | ".join(cols) + " |")
    print("|---|" + "---|" * (header_prefix.count("|")) + "---:|" * len(cols))


def row_cells(ours, paper_row, methods, in_paper, bold=False):
    cells = []
    for m in methods:
        text = cell(ours(m))
        cells.append(f"**{text}**" if bold else text)
        if m in in_paper:
            value = paper_row.get(m) if paper_row else None
            cells.append("n/a" if value is None else f"{value:.2f}")
    return cells


def table1(path):
    r = Results(path)
    if PAPER_TABLE1_COST not in r.costs:
        raise pc.InputError(f"{r.tables_csv} has no '{PAPER_TABLE1_COST}' table (Table 1's cost)")
    in_paper = paper_methods(r.methods, PAPER_TABLE1)
    ours_and_paper("environment", r.methods, in_paper)
    for env in r.envs:
        cells = row_cells(lambda m: r.relative(PAPER_TABLE1_COST, env, m), PAPER_TABLE1.get(env),
                          r.methods, in_paper)
        print(f"| {env} | " + " | ".join(cells) + " |")
    paper_total = {m: sum(PAPER_TABLE1[e][m] for e in PAPER_TABLE1) for m in in_paper}
    cells = row_cells(lambda m: r.relative(PAPER_TABLE1_COST, pc.TOTAL_ENV, m), paper_total,
                      r.methods, in_paper, bold=True)
    print("| Total Sum | " + " | ".join(cells) + " |")


def paper_cost(cost):
    """The paper's name for one of our costs: every reading of c2 (obstacle, obstacle_within_radius,
    obstacle_nearest; docs/notes/readings.md) stands beside the paper's obstacle column."""
    return "obstacle" if cost.startswith("obstacle") else cost


def table2(path):
    r = Results(path)
    short = short_names(r.costs)
    in_paper = paper_methods(r.methods, PAPER_TABLE2)
    ours_and_paper("environment | true cost", r.methods, in_paper)
    for env in r.envs:
        for cost in r.costs:
            cells = row_cells(lambda m: r.relative(cost, env, m), PAPER_TABLE2.get((env, paper_cost(cost))),
                              r.methods, in_paper)
            print(f"| {env} | {short[cost]} | " + " | ".join(cells) + " |")
    cells = row_cells(lambda m: r.relative(pc.ALL_COSTS, pc.TOTAL_ENV, m), PAPER_TABLE2_TOTAL,
                      r.methods, in_paper, bold=True)
    print("| Total Sum | | " + " | ".join(cells) + " |")


def observing_method(results):
    """The method with one run per true cost in the folder's manifest (FP-AW), and its config."""
    manifest = results.manifest()
    names = []
    for run in manifest.get("runs", []):
        if run.get("true_cost") != "all" and run.get("method") not in names:
            names.append(run.get("method"))
    if len(names) != 1:
        raise pc.InputError(f"{results.folder}: 'fits' needs exactly one method that observes the "
                            f"true cost, the manifest has {len(names)}")
    for entry in manifest.get("config", {}).get("methods", []):
        if entry.get("config", {}).get("name") == names[0]:
            return names[0], entry["config"]
    return names[0], {}


def fits(paths):
    folders = [Results(p) for p in paths]
    first = folders[0]
    focus, _ = observing_method(first)
    short = short_names(first.costs)
    others = [m for m in first.methods if m != focus]
    columns = ([f"{focus} fit"] + [f"{short[c]} total" for c in first.costs]
               + [f"{pc.ALL_COSTS} total"] + [f"{m} {pc.ALL_COSTS}" for m in others])
    print("| " + " | ".join(columns) + " |")
    print("|---|" + "---:|" * (len(first.costs) + 1 + len(others)))
    for r in folders:
        name, config = observing_method(r)
        if name != focus or r.costs != first.costs or r.methods != first.methods:
            raise pc.InputError(f"{r.folder} has other methods or true costs than {first.folder}")
        fit = config.get("adaptive_weights", {}).get("fit")
        label = os.path.basename(r.folder) if fit is None else (
            f"{fit} (as printed)" if fit == PAPER_FIT else fit)
        row = [r.relative(c, pc.TOTAL_ENV, focus) for c in first.costs + [pc.ALL_COSTS]]
        row += [r.relative(pc.ALL_COSTS, pc.TOTAL_ENV, m) for m in others]
        print(f"| {label} | " + " | ".join(cell(v) for v in row) + " |")


def ci(path):
    r = Results(path)
    print("| true cost | environment | " + " | ".join(r.methods) + " |")
    print("|---|---|" + "---:|" * len(r.methods))
    for cost in r.costs:
        for env in r.envs:
            cells = []
            for m in r.methods:
                rec = r.rows.get((cost, env, m))
                n = 0 if rec is None else int(rec["trials"])
                if n == 0 or not math.isfinite(rec["mean"]):
                    cells.append("n/a")
                    continue
                q = T975.get(n - 1, 1.96)
                cells.append(f"{rec['mean']:.4g} ± {q * rec['std'] / math.sqrt(n):.2g}")
            print(f"| {cost} | {env} | " + " | ".join(cells) + " |")


def main():
    commands = {"table1": 1, "table2": 1, "fits": None, "ci": 1}
    if len(sys.argv) < 3 or sys.argv[1] not in commands:
        sys.exit(__doc__.split("\n\n")[1])
    kind, args = sys.argv[1], sys.argv[2:]
    if commands[kind] is not None and len(args) != commands[kind]:
        raise pc.InputError(f"'{kind}' takes one result folder, got {len(args)}")
    if kind == "fits":
        fits(args)
    else:
        {"table1": table1, "table2": table2, "ci": ci}[kind](args[0])


if __name__ == "__main__":
    pc.run_main(main)
