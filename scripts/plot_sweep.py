#!/usr/bin/python3
"""Totals of a parameter sweep against one of its keys, from the sweep.csv of scripts/sweep.sh.

One panel per total: ALL (the sum of the relative costs over true costs and environments, the
paper's Table 2 "Total Sum") and then each true cost of the file (its sum over environments); in
each a line per method (the k-th method of the file gets the k-th method colour). The x axis is
the key --x: numeric when all its values are numbers (drawn at their values, --log-x for a log
scale), else the values in the file's order. The sweep's other keys are either fixed with
--fix KEY=VALUE or, when not fixed, facetted: one row of panels per combination of their values.

Example:
  scripts/sweep.sh -k methods.FP-AW.planner.adam.iterations 25 50 100 -k trials 2 4 -o results/sweep
  scripts/plot_sweep.py results/sweep/sweep.csv --x methods.FP-AW.planner.adam.iterations \\
      --fix trials=4 --out sweep.png
"""

import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import plot_common as pc  # noqa: E402

MAX_FACET_ROWS = 12  # more rows than this is unreadable: fix some keys instead


def parse_args(argv):
    p = pc.figure_parser("Plot the totals of a sweep (sweep.csv of scripts/sweep.sh) against one key: "
                         "a panel per total (ALL and each true cost), a line per method.")
    p.add_argument("sweep", metavar="SWEEP.csv", help="sweep.csv written by scripts/sweep.sh")
    pc.add_output_arguments(p)
    p.add_argument("--x", metavar="KEY",
                   help="the key on the x axis (default: the file's only key)")
    p.add_argument("--fix", action="append", default=[], metavar="KEY=VALUE",
                   help="keep only the points where KEY has VALUE (repeatable); the other keys "
                        "but --x are facetted, one row of panels per combination")
    p.add_argument("--log-x", action="store_true", help="logarithmic x axis (numeric keys)")
    p.add_argument("--title", help="figure title (default: the file's folder name)")
    return p.parse_args(argv)


def read_sweep(path):
    """(keys, methods, totals, rows) of a sweep.csv: a row is (key values, {column: float}).
    Key columns are those without '/' (sweep.sh refuses '/' in keys); the others are METHOD/TOTAL."""
    if not os.path.isfile(path):
        raise pc.InputError(f"sweep file '{path}' does not exist" if not os.path.exists(path)
                            else f"sweep file '{path}' is not a file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = [r for r in csv.reader(f) if r]
    except (csv.Error, UnicodeDecodeError) as e:
        raise pc.InputError(f"'{path}' is not a CSV file: {e}") from None
    except OSError as e:
        raise pc.InputError(f"cannot read '{path}': {e.strerror}") from None
    if len(lines) < 2:
        raise pc.InputError(f"'{path}' has no points (expected the sweep.csv of scripts/sweep.sh)")
    header = lines[0]
    keys = [h for h in header if "/" not in h]
    columns = [h for h in header if "/" in h]
    if not keys or not columns or header != keys + columns:
        raise pc.InputError(f"'{path}' does not look like a sweep.csv: expected the key columns, "
                            f"then METHOD/TOTAL columns")
    methods, totals = [], []
    for c in columns:
        method, total = c.rsplit("/", 1)
        if method not in methods:
            methods.append(method)
        if total not in totals:
            totals.append(total)
    rows = []
    for line_no, line in enumerate(lines[1:], start=2):
        if len(line) != len(header):
            raise pc.InputError(f"{path} line {line_no}: {len(line)} cells, the header has "
                                f"{len(header)}")
        values = {}
        for name, cell in zip(columns, line[len(keys):]):
            try:
                values[name] = float(cell) if cell.strip() else math.nan
            except ValueError:
                raise pc.InputError(f"{path} line {line_no}, column {name}: '{cell}' is not a "
                                    f"number") from None
        rows.append((tuple(line[:len(keys)]), values))
    return keys, methods, totals, rows


def as_numbers(values):
    """The values as floats when every one parses, else None."""
    try:
        return [float(v) for v in values]
    except ValueError:
        return None


def main():
    args = parse_args(sys.argv[1:])
    pc.check_output_path(args.out)
    if args.dpi < 10:
        raise pc.InputError("--dpi must be >= 10")
    keys, methods, totals, rows = read_sweep(args.sweep)
    if args.x is None:
        if len(keys) != 1:
            raise pc.InputError(f"the sweep has the keys {', '.join(keys)}: choose one with --x")
        args.x = keys[0]
    if args.x not in keys:
        raise pc.InputError(f"--x {args.x}: not a key of the sweep (keys: {', '.join(keys)})")
    fixed = {}
    for text in args.fix:
        key, sep, value = text.partition("=")
        if not sep or key not in keys or key == args.x:
            raise pc.InputError(f"--fix '{text}': expected KEY=VALUE with KEY one of the sweep's "
                                f"keys other than --x ({', '.join(k for k in keys if k != args.x)})")
        if value not in {r[0][keys.index(key)] for r in rows}:
            raise pc.InputError(f"--fix '{text}': {key} never has the value '{value}' in the sweep")
        fixed[key] = value
    rows = [r for r in rows if all(r[0][keys.index(k)] == v for k, v in fixed.items())]

    # Facets: every combination of the free keys' values (in the file's order) that has points.
    free = [k for k in keys if k != args.x and k not in fixed]
    combos = []
    for r in rows:
        combo = tuple(r[0][keys.index(k)] for k in free)
        if combo not in combos:
            combos.append(combo)
    if len(combos) > MAX_FACET_ROWS:
        raise pc.InputError(f"{len(combos)} combinations of {', '.join(free)} would each get a "
                            f"row of panels: fix some with --fix KEY=VALUE")
    x_index = keys.index(args.x)
    x_values = []
    for r in rows:
        if r[0][x_index] not in x_values:
            x_values.append(r[0][x_index])
    numeric = as_numbers(x_values)
    if args.log_x and (numeric is None or min(numeric) <= 0):
        raise pc.InputError(f"--log-x needs positive numbers as values of {args.x}")

    plt = pc.pyplot()
    panels = ["ALL"] + [t for t in totals if t != "ALL"]
    fig, axes = plt.subplots(len(combos), len(panels), figsize=(4.2 * len(panels), 3.4 * len(combos) + 0.8),
                             squeeze=False)
    for row, combo in enumerate(combos):
        points = [r for r in rows if tuple(r[0][keys.index(k)] for k in free) == combo]
        facet = ", ".join(f"{k}={v}" for k, v in zip(free, combo))
        for col, total in enumerate(panels):
            ax = axes[row][col]
            for m, method in enumerate(methods):
                column = f"{method}/{total}"
                xs, ys = [], []
                for value in x_values:
                    hit = [r for r in points if r[0][x_index] == value]
                    if hit and column in hit[0][1]:
                        xs.append(float(value) if numeric is not None else x_values.index(value))
                        ys.append(hit[0][1][column])
                if numeric is not None:
                    order = sorted(range(len(xs)), key=lambda i: xs[i])
                    xs, ys = [xs[i] for i in order], [ys[i] for i in order]
                ax.plot(xs, ys, marker="o", color=pc.method_colour(m), label=method)
            if numeric is None:
                ax.set_xticks(range(len(x_values)))
                ax.set_xticklabels(x_values, rotation=30 if len(x_values) > 4 else 0)
            elif args.log_x:
                ax.set_xscale("log")
            title = ("ALL (sum over true costs)" if total == "ALL"
                     else pc.true_cost_label(total)[0])
            ax.set_title(title + (f"\n{facet}" if facet else ""), fontsize=10)
            ax.set_xlabel(args.x, fontsize=8)
            if col == 0:
                ax.set_ylabel("total relative cost (lower is better)")
            ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=8)
    title = args.title or os.path.basename(os.path.dirname(os.path.abspath(args.sweep)))
    if fixed:
        title += " (" + ", ".join(f"{k}={v}" for k, v in fixed.items()) + ")"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    pc.save_figure(fig, args.out, args.dpi)


if __name__ == "__main__":
    pc.run_main(main)
