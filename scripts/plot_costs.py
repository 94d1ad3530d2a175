#!/usr/bin/python3
"""Costs over time from per-step traces, in the style of the paper's Figure 4.

For every trace of a planning method (FP-AW, FP: the trace has w{k} columns) one row shows the
surrogate weights w_k over time and, beside it, the surrogate cost together with the true cost
the method observes (FP-AW only). When the trace also holds the basis values f{k}, a second row
shows the basis costs f_k and the weighted costs w_k * f_k (the paper's Figure 4 a-d) with
their sum. A last row shows every true cost of the traces (FS and AF included) over time, one
panel per true-cost column (the trace's columns other than those of docs/results.md's fixed
list): the per-step value (thin) and its running mean (thick; its last value is the trial's
mean that the tables average). The k-th trace gets the k-th method colour.

Example (the paper's Figure 4: FP-AW and FP in Environment 3, true cost: obstacle):
  for m in fp-aw fp; do build/apps/formbench/formbench trial --env environments/env3.yaml \\
      --method configs/methods/$m.yaml --true-cost obstacle --trace /tmp/$m.csv; done
  scripts/plot_costs.py /tmp/fp-aw.csv /tmp/fp.csv --labels FP-AW,FP \\
      --method configs/methods/fp-aw.yaml --out fig4.png

Or any runs of an output folder, replayed from its manifest (`formbench trial --from`), with the
basis names of the run's method config:
  scripts/plot_costs.py --from results/paper --run env3__FP-AW__obstacle__t0 env3__FP__all__t0 \\
      --out fig4.png
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import plot_common as pc  # noqa: E402

def parse_args(argv):
    p = pc.figure_parser("Plot surrogate weights, surrogate and true costs over time from trial traces "
                         "(the paper's Figure 4). Uses basis columns f0, f1, ... when present.")
    pc.add_trace_arguments(p)
    pc.add_output_arguments(p)
    p.add_argument("--labels", metavar="A,B,...",
                   help="comma-separated names, one per trace (default: the file names, or the "
                        "methods of --run); the "
                        "k-th trace gets the k-th method colour, as the k-th method of a tables "
                        "figure does")
    names = p.add_mutually_exclusive_group()
    names.add_argument("--method", metavar="METHOD.yaml",
                       help="method file whose planner.basis names label w_k and f_k "
                            "(e.g. configs/methods/fp-aw.yaml)")
    names.add_argument("--basis-names", metavar="A,B,...",
                       help="comma-separated basis names for w_k and f_k (default: f0, f1, ...)")
    p.add_argument("--true-costs", choices=["both", "raw", "running-mean"], default="both",
                   help="what the true-cost row draws: per-step values, their running mean, or "
                        "both (default)")
    p.add_argument("--title", help="figure title")
    return p.parse_args(argv)


def running_mean(values):
    """Mean of the finite values seen so far (NaN until the first one)."""
    finite = np.isfinite(values)
    counts = np.cumsum(finite)
    sums = np.cumsum(np.where(finite, values, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)


def basis_columns(trace):
    """(weights, basis values): the w{k} and f{k} column names with values, in order."""
    return trace.indexed("w"), trace.indexed("f")


def basis_labels(args, count, runs):
    planning = [r for r in runs or [] if isinstance(r.method_config, dict)
                and isinstance(r.method_config.get("planner"), dict)
                and "basis" in r.method_config["planner"]]
    if args.method:
        names = pc.read_basis_names(args.method)
        source = f"--method {args.method}"
    elif args.basis_names:
        names = [s.strip() for s in args.basis_names.split(",")]
        source = "--basis-names"
    elif planning:
        names = pc.basis_names_of(planning[0].method_config,
                                  f"{args.from_dir}/manifest.json, method {planning[0].method}")
        source = f"the method config of run {planning[0].id}"
    else:
        return [f"f{k}" for k in range(count)]
    if len(names) != count:
        raise pc.InputError(f"{source} gives {len(names)} basis name(s) but the trace(s) have "
                            f"{count} weight column(s)")
    return [n.replace("_", " ") for n in names]


def basis_colours(count):
    cmap = pc.pyplot().get_cmap("Dark2" if count <= 8 else "tab20")
    return [cmap(k % cmap.N) for k in range(count)]


def finish_time_axis(ax, show_label=True):
    if show_label:
        ax.set_xlabel("time [s]")
    ax.grid(True, linewidth=0.3, alpha=0.6)
    ax.margins(x=0)


def plot_weights(ax, trace, label, weights, names, colours):
    t = trace.time()
    for k, col in enumerate(weights):
        ax.plot(t, trace[col], color=colours[k], linewidth=1.3, label=f"w{k}: {names[k]}")
    ax.set_ylabel("weight w_k  [-]")
    ax.set_title(f"{label}: surrogate weights", fontsize=10)
    ax.set_ylim(-0.03, 1.03)
    ax.legend(fontsize=7, loc="best", ncol=2 if len(weights) > 4 else 1, framealpha=0.85)
    finish_time_axis(ax)


def observed_cost_name(trace):
    """The true-cost column the observed cost equals on (nearly) every step, if exactly one does.

    The trace does not name the observed cost; FP-AW observes one of the true costs at the
    state the trace records, so the matching column names it.
    """
    observed = trace["observed_true_cost"]
    rows = np.isfinite(observed)
    matches = [col for col in trace.true_costs()
               if np.mean(np.isclose(trace[col][rows], observed[rows], rtol=1e-6, atol=1e-9))
               > 0.99]
    return matches[0] if len(matches) == 1 else None


def plot_surrogate(ax, trace, label):
    t = trace.time()
    handles = []
    if trace.has("surrogate"):
        handles += ax.plot(t, trace["surrogate"], color="black", linewidth=1.0,
                           label="surrogate cost (left axis)")
        ax.set_ylabel("surrogate cost  [-]")
    if trace.has("observed_true_cost"):
        right = ax.twinx()
        name = observed_cost_name(trace)
        text = f"observed true cost: {name}" if name else "observed true cost"
        handles += right.plot(t, trace["observed_true_cost"], color="#d62728", linewidth=1.0,
                              alpha=0.85, label=text + " (right axis)")
        right.set_ylabel(text, color="#d62728")
        right.tick_params(axis="y", colors="#d62728")
    ax.set_title(f"{label}: surrogate" + (" and observed true cost"
                                          if trace.has("observed_true_cost") else ""), fontsize=10)
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="upper right", framealpha=0.85)
    else:
        ax.text(0.5, 0.5, "no surrogate in this trace", transform=ax.transAxes, ha="center")
    finish_time_axis(ax)


def plot_basis(ax, trace, label, weights, basis, names, colours, weighted):
    t = trace.time()
    total = np.zeros_like(t)
    for k, col in enumerate(basis):
        values = trace[col] * (trace[weights[k]] if weighted else 1.0)
        total = total + values
        ax.plot(t, values, color=colours[k], linewidth=1.2,
                label=(f"w{k} f{k}: " if weighted else f"f{k}: ") + names[k])
    if weighted:
        ax.plot(t, total, "--", color="black", linewidth=1.0, label="sum_k w_k f_k")
        ax.set_ylabel("weighted cost w_k f_k  [-]")
        ax.set_title(f"{label}: weighted basis costs", fontsize=10)
    else:
        ax.set_ylabel("basis cost f_k  [-]")
        ax.set_title(f"{label}: basis costs", fontsize=10)
    ax.legend(fontsize=7, loc="best", ncol=2 if len(basis) > 4 else 1, framealpha=0.85)
    finish_time_axis(ax)


def true_cost_columns(traces):
    """The true-cost columns of the traces, in the order they first appear."""
    names = []
    for trace in traces:
        names += [c for c in trace.true_costs() if c not in names]
    return names


def is_count(values):
    """True when every finite value is an integer (a count such as violation: drawn as steps)."""
    finite = values[np.isfinite(values)]
    return finite.size > 0 and bool(np.all(finite == np.round(finite)))


def plot_true_costs(fig, gs_row, traces, labels, columns, mode):
    from matplotlib.lines import Line2D
    axes = []
    for c, col in enumerate(columns):
        title, symbol, unit = pc.true_cost_label(col)
        ax = fig.add_subplot(gs_row[c])
        axes.append(ax)
        drawn = False
        for k, (trace, label) in enumerate(zip(traces, labels)):
            if not trace.has(col):
                continue
            colour = pc.method_colour(k)
            t = trace.time()
            values = trace[col]
            if mode in ("both", "raw"):
                ax.plot(t, values, color=colour, linewidth=0.7,
                        alpha=0.35 if mode == "both" else 0.9,
                        drawstyle="steps-post" if is_count(values) else "default")
            if mode in ("both", "running-mean"):
                ax.plot(t, running_mean(values), color=colour, linewidth=2.0)
            drawn = True
        if not drawn:
            ax.text(0.5, 0.5, f"no '{col}' column", transform=ax.transAxes, ha="center")
        ax.set_title(f"true cost: {title}" + (" (running mean)" if mode == "running-mean" else ""),
                     fontsize=10)
        ax.set_ylabel(f"{symbol}  {unit}" if unit else symbol)
        finish_time_axis(ax)
    handles = [Line2D([], [], color=pc.method_colour(k), linewidth=2.0, label=label)
               for k, label in enumerate(labels)]
    if mode == "both":
        handles += [Line2D([], [], color="0.3", linewidth=0.7, alpha=0.5, label="per step"),
                    Line2D([], [], color="0.3", linewidth=2.0, label="running mean")]
    axes[0].legend(handles=handles, fontsize=7, loc="best", framealpha=0.85)


def main():
    args = parse_args(sys.argv[1:])
    pc.check_output_path(args.out)
    if args.dpi < 10:
        raise pc.InputError("--dpi must be >= 10")
    runs = pc.replayed_runs(args)
    if runs is not None:
        args.traces = [r.trace for r in runs]
    traces = [pc.read_trace(p) for p in args.traces]
    labels = (pc.label_list(args.labels, len(traces), "trace") if args.labels
              else pc.replay_labels(runs) if runs else [pc.default_label(p) for p in args.traces])

    # Rows: per planning trace one (weights | surrogate) row, plus (f_k | w_k f_k) when the trace
    # holds basis values; then the true-cost row shared by every trace.
    rows = []
    weight_count = None
    for trace, label, path in zip(traces, labels, args.traces):
        weights, basis = basis_columns(trace)
        if not weights:
            continue
        if weight_count is not None and len(weights) != weight_count:
            raise pc.InputError(f"trace '{path}' has {len(weights)} weight columns, an earlier "
                                f"trace has {weight_count}: plot them separately")
        weight_count = len(weights)
        if basis and len(basis) != len(weights):
            raise pc.InputError(f"trace '{path}' has {len(weights)} weight columns but "
                                f"{len(basis)} basis columns f{{k}}")
        rows.append(("weights", trace, label, weights, basis))
        if basis:
            rows.append(("basis", trace, label, weights, basis))
    if weight_count:
        names = basis_labels(args, weight_count, runs)
    else:
        names = []
        if args.method:
            pc.read_basis_names(args.method)  # still report a bad --method file
    colours = basis_colours(weight_count or 0)
    cost_columns = true_cost_columns(traces)
    if not cost_columns:
        raise pc.InputError("the trace(s) have no true-cost columns (see 'Trace CSV' in "
                            "docs/results.md)")

    plt = pc.pyplot()
    from matplotlib.gridspec import GridSpec

    # The last row has one panel per true cost; the rows above split the width in two halves.
    n_rows = len(rows) + 1
    span = 1 if len(cost_columns) % 2 == 0 else 2
    n_cols = span * len(cost_columns)
    fig = plt.figure(figsize=(max(16, 4 * len(cost_columns)), 3.6 * n_rows + 0.6))
    gs = GridSpec(n_rows, n_cols, figure=fig, height_ratios=[1.0] * len(rows) + [0.9])
    for r, (kind, trace, label, weights, basis) in enumerate(rows):
        left = fig.add_subplot(gs[r, 0:n_cols // 2])
        right = fig.add_subplot(gs[r, n_cols // 2:n_cols])
        if kind == "weights":
            plot_weights(left, trace, label, weights, names, colours)
            plot_surrogate(right, trace, label)
        else:
            plot_basis(left, trace, label, weights, basis, names, colours, weighted=False)
            plot_basis(right, trace, label, weights, basis, names, colours, weighted=True)
    last_row = [gs[n_rows - 1, c * span:(c + 1) * span] for c in range(len(cost_columns))]
    plot_true_costs(fig, last_row, traces, labels, cost_columns, args.true_costs)
    if args.title:
        fig.suptitle(args.title, fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.97 if args.title else 1))
    pc.save_figure(fig, args.out, args.dpi)


if __name__ == "__main__":
    pc.run_main(main)
