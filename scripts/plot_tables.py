#!/usr/bin/python3
"""Bar charts of a run's tables.csv (written by 'formbench run' or 'formbench tables').

One panel per true cost with a group of bars (one per method) for each environment, and a last
panel with the totals: per true cost the sum over environments of the relative costs, and ALL,
the sum over true costs too (the paper's Tables 1 and 2 as pictures). The relative cost is the
mean divided by the lowest mean among the methods of that environment and true cost, so the
best method sits at 1 (dashed line); the error bars are the standard deviation over trials
scaled the same way (std / lowest mean). Hatched bars had failed trials.

With --value mean the per-environment panels show the means with +- one standard deviation
instead (the totals panel is left out: tables.csv has no total means).

Example:  scripts/plot_tables.py results/paper/tables.csv --out tables.png
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import plot_common as pc  # noqa: E402


def parse_args(argv):
    p = pc.figure_parser("Bar charts of relative cost per method and environment, one panel per true "
                         "cost, plus the totals, from a tables.csv of 'formbench run'.")
    p.add_argument("tables", metavar="TABLES.csv", help="tables.csv of a formbench output folder")
    pc.add_output_arguments(p)
    p.add_argument("--value", choices=["relative", "mean"], default="relative",
                   help="plot relative costs with the totals (default) or the raw means +- std")
    p.add_argument("--title", help="figure title (default: the file's folder name)")
    p.add_argument("--no-values", action="store_true", help="do not print the value above each bar")
    return p.parse_args(argv)


def lookup(records):
    return {(r["true_cost"], r["environment"], r["method"]): r for r in records}


def bar_group(ax, groups, methods, value_of, error_of, failed_of, show_values, value_format):
    """Grouped bars: one group per entry of groups, one bar per method; returns the top value."""
    n = len(methods)
    width = 0.8 / n
    x = np.arange(len(groups))
    top = 0.0
    for m, method in enumerate(methods):
        colour = pc.method_colour(m)
        values = np.array([value_of(g, method) for g in groups], dtype=float)
        errors = np.array([error_of(g, method) for g in groups], dtype=float)
        failed = [failed_of(g, method) for g in groups]
        pos = x - 0.4 + width * (m + 0.5)
        drawn = np.where(np.isfinite(values), values, 0.0)
        bars = ax.bar(pos, drawn, width * 0.92, color=colour, edgecolor="black", linewidth=0.5)
        for bar, f in zip(bars, failed):
            if f > 0:
                bar.set_hatch("///")
        finite_err = np.isfinite(errors) & np.isfinite(values)
        if np.any(finite_err):
            ax.errorbar(pos[finite_err], values[finite_err], yerr=errors[finite_err], fmt="none",
                        ecolor="black", elinewidth=0.8, capsize=2)
        for p, v, e in zip(pos, values, errors):
            bar_top = v if math.isfinite(v) else 0.0
            top = max(top, bar_top + (e if math.isfinite(e) else 0.0))
            if show_values:
                # On the bar's top, over the error bar's line (the white box keeps it legible).
                text = "n/a" if not math.isfinite(v) else value_format(v)
                ax.annotate(text, (p, bar_top), xytext=(0, 2), textcoords="offset points",
                            ha="center", va="bottom", fontsize=7, rotation=90 if n > 3 else 0,
                            zorder=5, bbox=dict(boxstyle="square,pad=0.1", facecolor="white",
                                                edgecolor="none", alpha=0.8))
    ax.set_xticks(x)
    ax.set_xticklabels(groups)
    ax.grid(True, axis="y", linewidth=0.3, alpha=0.6)
    ax.set_axisbelow(True)
    return top


def relative_format(v):
    return f"{v:.2f}" if abs(v) < 100 else f"{v:.0f}"


def mean_format(v):
    return f"{v:.3g}"


def relative_error(rec):
    """std scaled like the mean: relative / mean * std (= std / lowest mean)."""
    if rec is None or not (rec["mean"] > 0) or not math.isfinite(rec["relative"]):
        return math.nan
    return rec["relative"] / rec["mean"] * rec["std"]


def main():
    args = parse_args(sys.argv[1:])
    pc.check_output_path(args.out)
    if args.dpi < 10:
        raise pc.InputError("--dpi must be >= 10")
    records, costs, envs, methods = pc.read_tables(args.tables)
    table = lookup(records)
    relative = args.value == "relative"

    plt = pc.pyplot()
    from matplotlib.patches import Patch

    panels = list(costs) + (["totals"] if relative else [])
    cols = 1 if len(panels) == 1 else 2
    rows = math.ceil(len(panels) / cols)
    group_width = max(len(envs), len(costs) + 1) * (0.35 * len(methods) + 0.6)
    panel_w = min(max(5.5, group_width + 1.5), 11.0)
    fig, axes = plt.subplots(rows, cols, figsize=(panel_w * cols, 3.9 * rows + 0.9), squeeze=False)
    show_values = not args.no_values
    has_all = any(r["true_cost"] == pc.ALL_COSTS for r in records)
    max_groups = max(len(envs), (len(costs) + int(has_all)) if relative else 0)

    def get(cost, env, method):
        return table.get((cost, env, method))

    for k, ax in enumerate(axes.flat):
        if k >= len(panels):
            ax.set_visible(False)
            continue
        panel = panels[k]
        if panel != "totals":
            cost = panel

            def value(env, method, cost=cost):
                rec = get(cost, env, method)
                return math.nan if rec is None else rec["relative" if relative else "mean"]

            def error(env, method, cost=cost):
                rec = get(cost, env, method)
                if rec is None:
                    return math.nan
                return relative_error(rec) if relative else rec["std"]

            def failed(env, method, cost=cost):
                rec = get(cost, env, method)
                return 0 if rec is None else rec["failed"]

            top = bar_group(ax, envs, methods, value, error, failed, show_values,
                            relative_format if relative else mean_format)
            ax.set_title(f"true cost: {cost}", fontsize=11)
            ax.set_xlabel("environment")
            ax.set_ylabel("relative cost (mean / lowest mean)" if relative
                          else f"mean {cost} cost {pc.true_cost_label(cost)[2]}  (+- std)")
        else:
            groups = list(costs) + ([pc.ALL_COSTS] if has_all else [])

            def value(cost, method):
                rec = get(cost, pc.TOTAL_ENV, method)
                return math.nan if rec is None else rec["relative"]

            def failed(cost, method):
                rec = get(cost, pc.TOTAL_ENV, method)
                return 0 if rec is None else rec["failed"]

            top = bar_group(ax, groups, methods, value, lambda c, m: math.nan, failed, show_values,
                            relative_format)
            ax.set_title("totals: sum of relative costs over environments"
                         + (" (ALL: and over true costs)" if pc.ALL_COSTS in groups else ""), fontsize=11)
            ax.set_xlabel("true cost")
            ax.set_ylabel("sum of relative costs")
        if relative and panel != "totals":
            ax.axhline(1.0, color="0.3", linestyle="--", linewidth=0.8)
        # Every panel spans as many group slots as the widest one, so bars have one width.
        n_groups = len(ax.get_xticks())
        half = 0.5 * (max_groups - n_groups)
        ax.set_xlim(-0.5 - half, n_groups - 0.5 + half)
        floor = 1.0 if relative else 0.0
        ax.set_ylim(0, max(top, floor) * 1.22 if max(top, floor) > 0 else 1.0)

    handles = [Patch(facecolor=pc.method_colour(i), edgecolor="black", label=m)
               for i, m in enumerate(methods)]
    if any(r["failed"] > 0 for r in records):
        handles.append(Patch(facecolor="white", edgecolor="black", hatch="///",
                             label="some trials failed"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=10, frameon=False)
    trials = sorted({int(r["trials"]) for r in records if r["environment"] != pc.TOTAL_ENV})
    title = args.title if args.title is not None else (
        f"{os.path.basename(os.path.dirname(os.path.abspath(args.tables)))}: "
        + ("relative cost per method (1 = lowest mean; error bars: std / lowest mean)" if relative
           else "mean cost per method (error bars: std over trials)")
        + f", {'/'.join(str(t) for t in trials)} trial(s) each")
    fig.suptitle(title, fontsize=12)
    fig.tight_layout(rect=(0, 0.05 / rows + 0.01, 1, 0.96))
    pc.save_figure(fig, args.out, args.dpi)


if __name__ == "__main__":
    pc.run_main(main)
