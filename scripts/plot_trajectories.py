#!/usr/bin/python3
"""Paths and a formation snapshot over the scene, in the style of the paper's Figure 5.

One panel per trace (the CSV of `formbench trial --trace`): the arena, threats (red), obstacles
(black, with the violation radius tau_o dashed), waypoints (black squares, numbered in the
leader's order), the leader's path (green) and the agents' paths (blue), and at time T the
formation: leader, agents (numbered as in the trace), their planned positions (hollow) and the
threats' lines of sight to the leader (the payload).

Several environments (--env one per trace) with one-step traces and --time 0 draw the initial
conditions of each environment (the paper's Figure 3).

Example (the paper's Figure 5: the four methods on Environment 1, true cost: violation):
  for m in fp-aw fp fs af; do build/apps/formbench/formbench trial --env environments/env1.yaml \\
      --method configs/methods/$m.yaml --true-cost violation --trace /tmp/$m.csv; done
  scripts/plot_trajectories.py /tmp/{fp-aw,fp,fs,af}.csv --labels FP-AW,FP,FS,AF \\
      --env environments/env1.yaml --time 36 --out fig5.png

Or any runs of an output folder, replayed from its manifest (`formbench trial --from`), each in
the scene the manifest records:
  scripts/plot_trajectories.py --from results/paper --run env1__FP-AW__violation__t0 \\
      env1__FS__all__t0 --time 36 --out fig5.png
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import plot_common as pc  # noqa: E402

LEADER_COLOUR = "#2ca02c"
AGENT_COLOUR = "#1f5fbf"
THREAT_COLOUR = "#d62728"
# A trace's first leader position this far from the scene's leader pose means a wrong --env
# (the leader moves < 1 cm in the first step).
kSceneMismatchM = 0.05


def parse_args(argv):
    p = pc.figure_parser("Draw leader and agent paths and a formation snapshot over the scene "
                         "(the paper's Figure 5). Several traces give one panel each.")
    pc.add_trace_arguments(p)
    pc.add_output_arguments(p)
    p.add_argument("--env", nargs="+", metavar="ENV.yaml",
                   help="the environment the traces ran in (environments/*.yaml): one for all "
                        "traces, or one per trace (with --from: the manifest's scene of each run)")
    p.add_argument("--labels", metavar="A,B,...",
                   help="comma-separated panel titles, one per trace (default: the file names, "
                        "or the methods of --run)")
    p.add_argument("--time", type=float, metavar="T",
                   help="snapshot time in seconds (default: the middle of the traces' common time span)")
    p.add_argument("--title", help="figure title (default: the environment's name)")
    p.add_argument("--tau-o", type=float, metavar="M",
                   help="radius in metres of the dashed circle around each obstacle: the violation "
                        "cost's threshold tau_o (default 0.2, or with --from the manifest's "
                        "true_cost_parameters.tau_o_m; 0 hides it)")
    p.add_argument("--no-planned", action="store_true", help="do not draw the planned positions")
    p.add_argument("--no-sight-lines", action="store_true",
                   help="do not draw the threat-to-leader lines of sight at the snapshot")
    p.add_argument("--columns", type=int, metavar="N",
                   help="panels per row (default: 1 for one trace, else 2)")
    return p.parse_args(argv)


def warn_if_other_scene(trace, scene):
    """A trace whose leader starts away from the scene's leader pose ran in another scene."""
    start = np.array([trace["leader_x"][0], trace["leader_y"][0]])
    if scene["leader"] is None or not np.all(np.isfinite(start)):
        return
    if np.linalg.norm(start - np.array(scene["leader"])) > kSceneMismatchM:
        print(f"warning: trace '{trace.path}' starts its leader at ({start[0]:.3f}, {start[1]:.3f}) "
              f"m, but '{scene['path']}' places it at ({scene['leader'][0]:.3f}, "
              f"{scene['leader'][1]:.3f}) m: is --env the environment of this trace?",
              file=sys.stderr)


def snapshot_row(trace, t):
    time = trace.time()
    return int(np.argmin(np.abs(time - t)))


def draw_scene(ax, scene, tau_o):
    from matplotlib.patches import Circle, Rectangle
    x0, x1, y0, y1 = scene["arena"]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="#f6f6f6", edgecolor="black",
                           linewidth=1.5, zorder=0))
    for o in scene["obstacles"]:
        if tau_o > 0:
            ax.add_patch(Circle(o, tau_o, fill=False, edgecolor="0.35", linestyle="--",
                                linewidth=0.8, zorder=1))
    if len(scene["obstacles"]):
        ax.plot(scene["obstacles"][:, 0], scene["obstacles"][:, 1], "o", color="black",
                markersize=9, zorder=3)
    if len(scene["threats"]):
        ax.plot(scene["threats"][:, 0], scene["threats"][:, 1], "X", color=THREAT_COLOUR,
                markeredgecolor="black", markeredgewidth=0.6, markersize=11, zorder=3)
    wp = scene["waypoints"]
    ax.plot(wp[:, 0], wp[:, 1], "s", color="black", markersize=7, zorder=3)
    for k, (x, y) in enumerate(wp, start=1):
        ax.annotate(str(k), (x, y), xytext=(5, 4), textcoords="offset points", fontsize=8,
                    fontweight="bold", zorder=6)


def draw_trace(ax, trace, scene, row, show_planned, show_sight):
    for i in range(trace.agents):
        ax.plot(trace[f"agent{i}_x"], trace[f"agent{i}_y"], color=AGENT_COLOUR, linewidth=0.9,
                alpha=0.55, zorder=2)
    ax.plot(trace["leader_x"], trace["leader_y"], color=LEADER_COLOUR, linewidth=1.8, zorder=2)

    leader = np.array([trace["leader_x"][row], trace["leader_y"][row]])
    if not np.all(np.isfinite(leader)):
        return
    if show_sight:
        for s in scene["threats"]:
            ax.plot([s[0], leader[0]], [s[1], leader[1]], ":", color=THREAT_COLOUR,
                    linewidth=1.0, alpha=0.8, zorder=2)
    for i in range(trace.agents):
        a = np.array([trace[f"agent{i}_x"][row], trace[f"agent{i}_y"][row]])
        if not np.all(np.isfinite(a)):
            continue
        ax.plot([leader[0], a[0]], [leader[1], a[1]], "-", color="0.45", linewidth=0.8, zorder=4)
        px, py = f"planned{i}_x", f"planned{i}_y"
        if show_planned and px in trace.columns and py in trace.columns:
            planned = np.array([trace[px][row], trace[py][row]])
            if np.all(np.isfinite(planned)):
                ax.plot([a[0], planned[0]], [a[1], planned[1]], "--", color=AGENT_COLOUR,
                        linewidth=0.8, zorder=4)
                ax.plot(*planned, "o", markerfacecolor="white", markeredgecolor=AGENT_COLOUR,
                        markeredgewidth=1.3, markersize=8, zorder=5)
        ax.plot(*a, "o", color=AGENT_COLOUR, markeredgecolor="black", markeredgewidth=0.6,
                markersize=12, zorder=6)
        ax.text(a[0], a[1], str(i + 1), color="white", fontsize=7, fontweight="bold",
                ha="center", va="center", zorder=7)
    ax.plot(*leader, "o", color=LEADER_COLOUR, markeredgecolor="black", markeredgewidth=0.8,
            markersize=13, zorder=6)
    ax.text(leader[0], leader[1], "L", color="white", fontsize=7, fontweight="bold",
            ha="center", va="center", zorder=7)


def legend_handles(scenes, tau_o, show_planned, show_sight):
    from matplotlib.lines import Line2D
    h = [Line2D([], [], color=LEADER_COLOUR, linewidth=1.8, label="leader path"),
         Line2D([], [], color=AGENT_COLOUR, linewidth=0.9, alpha=0.7, label="agent paths"),
         Line2D([], [], marker="o", linestyle="none", color=LEADER_COLOUR, markeredgecolor="black",
                markersize=10, label="leader (payload) at t"),
         Line2D([], [], marker="o", linestyle="none", color=AGENT_COLOUR, markeredgecolor="black",
                markersize=10, label="agent i at t")]
    if show_planned:
        h.append(Line2D([], [], marker="o", linestyle="--", color=AGENT_COLOUR,
                        markerfacecolor="white", markersize=7, linewidth=0.8,
                        label="planned position at t"))
    if any(len(s["threats"]) for s in scenes):
        h.append(Line2D([], [], marker="X", linestyle="none", color=THREAT_COLOUR,
                        markeredgecolor="black", markersize=10, label="threat"))
        if show_sight:
            h.append(Line2D([], [], linestyle=":", color=THREAT_COLOUR, label="threat line of sight"))
    if any(len(s["obstacles"]) for s in scenes):
        h.append(Line2D([], [], marker="o", linestyle="none", color="black", markersize=8,
                        label="obstacle"))
        if tau_o > 0:
            h.append(Line2D([], [], linestyle="--", color="0.35", linewidth=0.8,
                            label=f"violation radius {tau_o:g} m"))
    h.append(Line2D([], [], marker="s", linestyle="none", color="black", markersize=7,
                    label="waypoint (order)"))
    return h


def main():
    args = parse_args(sys.argv[1:])
    pc.check_output_path(args.out)
    if args.tau_o is not None and (not math.isfinite(args.tau_o) or args.tau_o < 0):
        raise pc.InputError("--tau-o must be a finite number >= 0")
    if args.columns is not None and args.columns < 1:
        raise pc.InputError("--columns must be >= 1")
    if args.dpi < 10:
        raise pc.InputError("--dpi must be >= 10")
    if args.from_dir is not None and args.env:
        raise pc.InputError("--env and --from: the runs of --from are drawn in the scenes "
                            "their manifest records")
    runs = pc.replayed_runs(args)
    if runs is not None:
        args.traces = [r.trace for r in runs]
        scenes = [r.scene for r in runs]
    else:
        if not args.env:
            raise pc.InputError("--env is required with trace files")
        if len(args.env) not in (1, len(args.traces)):
            raise pc.InputError(f"--env needs 1 environment or one per trace ({len(args.traces)}), "
                                f"got {len(args.env)}")
        scenes = [pc.read_scene(p) for p in args.env]
        if len(scenes) == 1:
            scenes = scenes * len(args.traces)
    if args.tau_o is None:
        args.tau_o = runs[0].tau_o_m if runs and runs[0].tau_o_m is not None else 0.2
    traces = [pc.read_trace(p) for p in args.traces]
    for trace, scene in zip(traces, scenes):
        warn_if_other_scene(trace, scene)
    labels = (pc.label_list(args.labels, len(traces), "trace") if args.labels
              else pc.replay_labels(runs) if runs else [pc.default_label(p) for p in args.traces])

    start = max(float(t.time()[0]) for t in traces)
    end = min(float(t.time()[-1]) for t in traces)
    if args.time is None:
        t_snap = 0.5 * (start + end) if start <= end else start
    else:
        t_snap = args.time
        for t, path in zip(traces, args.traces):
            if not (t.time()[0] <= t_snap <= t.time()[-1]):
                raise pc.InputError(f"--time {t_snap:g} s lies outside trace '{path}', which spans "
                                    f"{t.time()[0]:g} s to {t.time()[-1]:g} s")

    plt = pc.pyplot()
    n = len(traces)
    cols = args.columns or (1 if n == 1 else 2)
    cols = min(cols, n)
    rows = math.ceil(n / cols)
    x0, x1 = min(s["arena"][0] for s in scenes), max(s["arena"][1] for s in scenes)
    y0, y1 = min(s["arena"][2] for s in scenes), max(s["arena"][3] for s in scenes)
    margin = 0.06 * max(x1 - x0, y1 - y0)
    panel_w = 6.4
    panel_h = panel_w * (y1 - y0 + 2 * margin) / (x1 - x0 + 2 * margin) + 0.5
    fig, axes = plt.subplots(rows, cols, figsize=(panel_w * cols, panel_h * rows + 0.9),
                             squeeze=False)
    for k, ax in enumerate(axes.flat):
        if k >= n:
            ax.set_visible(False)
            continue
        trace, scene = traces[k], scenes[k]
        row = snapshot_row(trace, t_snap)
        draw_scene(ax, scene, args.tau_o)
        draw_trace(ax, trace, scene, row, not args.no_planned, not args.no_sight_lines)
        ax.set_xlim(x0 - margin, x1 + margin)
        ax.set_ylim(y0 - margin, y1 + margin)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{labels[k]}  (snapshot t = {trace.time()[row]:.1f} s)", fontsize=11)
        ax.grid(True, linewidth=0.3, alpha=0.5)
    names = sorted({s["name"] for s in scenes})
    title = (args.title if args.title is not None
             else f"{', '.join(names)}: leader and agent paths, formation at the snapshot time")
    fig.suptitle(title, fontsize=13)
    handles = legend_handles(scenes, args.tau_o, not args.no_planned, not args.no_sight_lines)
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5 if cols > 1 else 3),
               fontsize=9, frameon=False)
    legend_rows = math.ceil(len(handles) / min(len(handles), 5 if cols > 1 else 3))
    fig.tight_layout(rect=(0, 0.035 * legend_rows / rows + 0.02, 1, 0.97))
    pc.save_figure(fig, args.out, args.dpi)


if __name__ == "__main__":
    pc.run_main(main)
