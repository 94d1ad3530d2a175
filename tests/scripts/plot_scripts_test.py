#!/usr/bin/python3
"""End-to-end test of the figure scripts (registered with CTest as 'plot_scripts').

Writes 200-step traces and smoke tables with the built CLI into a temporary folder, runs every
figure script on them and checks that each writes a PNG that has the PNG signature, is larger
than 10 kB and is not blank (enough non-background pixels); then checks that bad input ends
with exit code 2 and a one-line 'error:' message, never a Python traceback.
The scripts must take method and true-cost names from the files: a smoke run whose FS is renamed
(--set) and whose obstacle cost is renamed in every result file and trace column must give
figures (SVG, whose text is searchable) and reproduction tables that show the new names.
Usage: plot_scripts_test.py --formbench BIN --source REPO [--keep]
"""

import csv
import importlib
import json
import math
import re
import os
import shutil
import struct
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import PNG_SIGNATURE, arguments, check, exit_code, failures, remove_unless_failed, run  # noqa: E402

MIN_PNG_BYTES = 10 * 1024
STEPS = 200


def check_trace_cost_columns(scripts, trace_path, summary, what):
    """The columns plot_common draws as true costs are the trial's true costs, no more (a
    method's own trace columns, such as weights or sigma_min, are not cost panels)."""
    sys.path.insert(0, scripts)
    import plot_common
    drawn = plot_common.read_trace(trace_path).true_costs()
    check(sorted(drawn) == sorted(summary["means"]),
          f"trace {what}: cost columns {drawn}, the trial's true costs {sorted(summary['means'])}")


def png_size(path):
    """(width, height) from the IHDR chunk, or None when the file is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != PNG_SIGNATURE or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def ink_fraction(path):
    """Share of pixels that differ clearly from white: a blank or near-empty figure has ~0."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import numpy as np

    rgb = mpimg.imread(path)[..., :3]
    return float(np.mean(np.any(rgb < 0.85, axis=-1)))


def check_png(path, what, min_ink=0.02):
    if not check(os.path.isfile(path), f"{what}: no output file {path}"):
        return
    size = os.path.getsize(path)
    dims = png_size(path)
    check(dims is not None, f"{what}: {path} does not start with the PNG signature and IHDR")
    check(size > MIN_PNG_BYTES, f"{what}: {path} has only {size} bytes (want > {MIN_PNG_BYTES})")
    if dims is not None:
        check(dims[0] >= 600 and dims[1] >= 400, f"{what}: {path} is only {dims[0]} x {dims[1]} px")
        ink = ink_fraction(path)
        check(ink > min_ink, f"{what}: {path} is nearly blank ({100 * ink:.2f}% drawn pixels)")
        print(f"    {what}: {size} bytes, {dims[0]} x {dims[1]} px, {100 * ink:.1f}% drawn", flush=True)


def check_script_ok(proc, what):
    check(proc.returncode == 0, f"{what}: exit code {proc.returncode}, stderr: {proc.stderr.strip()}")


def check_input_error(proc, script, what):
    """Bad input: exit code 2 and '<script>: error: ...' on stderr, no traceback."""
    err = proc.stderr
    check(proc.returncode == 2, f"{what}: exit code {proc.returncode}, want 2 (stderr: {err.strip()})")
    check("Traceback" not in err, f"{what}: printed a Python traceback:\n{err}")
    check(f"{script}: error:" in err, f"{what}: stderr lacks '{script}: error:': {err.strip()}")


def add_basis_columns(src, dst):
    """A copy of a trace with f{k} columns beside its w{k} columns, to exercise the f_k path of
    plot_costs.py when the CLI's traces do not carry basis values yet."""
    with open(src, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    weights = [h for h in header if h.startswith("w") and h[1:].isdigit()]
    if any(h.startswith("f") and h[1:].isdigit() for h in header):
        shutil.copyfile(src, dst)
        return
    t_col = header.index("time_s")
    out = [header + [f"f{k}" for k in range(len(weights))]]
    for row in rows[1:]:
        t = float(row[t_col])
        out.append(row + [f"{(k + 1) * 0.2 + 0.1 * math.sin(t / (2.0 + k)):.6g}"
                          for k in range(len(weights))])
    with open(dst, "w", newline="") as f:
        csv.writer(f).writerows(out)


# Names no script has heard of: the renamed FS and the renamed obstacle cost.
NEW_METHOD = "Nimbus-7"
OLD_COST, NEW_COST = "obstacle", "clutter_index"


def rename_true_cost(folder, old, new):
    """Renames a true cost wherever a result folder names one (docs/results.md): the tables, the
    manifest's lists and runs, and every run record's true_cost and means."""
    with open(os.path.join(folder, "tables.csv"), newline="") as f:
        rows = list(csv.reader(f))
    with open(os.path.join(folder, "tables.csv"), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(
            [[new if i == 0 and c == old else c for i, c in enumerate(r)] for r in rows])

    def edit(path, change):
        with open(path) as f:
            doc = json.load(f)
        change(doc)
        with open(path, "w") as f:
            json.dump(doc, f, indent=1)

    def swap(names):
        return [new if n == old else n for n in names]

    def tables(doc):
        doc["true_costs"] = swap(doc["true_costs"])
        doc["tables"] = {new if k == old else k: v for k, v in doc["tables"].items()}

    def manifest(doc):
        doc["true_costs"] = swap(doc["true_costs"])
        doc["config"]["experiment"]["true_costs"] = swap(doc["config"]["experiment"]["true_costs"])
        for run in doc["runs"]:
            run["true_cost"] = new if run["true_cost"] == old else run["true_cost"]
            run["id"] = run["id"].replace(f"__{old}__", f"__{new}__")

    def record(doc):
        doc["true_cost"] = new if doc["true_cost"] == old else doc["true_cost"]
        doc["id"] = doc["id"].replace(f"__{old}__", f"__{new}__")
        doc["means"] = {new if k == old else k: v for k, v in doc.get("means", {}).items()}

    edit(os.path.join(folder, "tables.json"), tables)
    edit(os.path.join(folder, "manifest.json"), manifest)
    runs = os.path.join(folder, "runs")
    for name in os.listdir(runs):
        edit(os.path.join(runs, name), record)
        renamed = name.replace(f"__{old}__", f"__{new}__")
        os.rename(os.path.join(runs, name), os.path.join(runs, renamed))


def rename_column(src, dst, old, new):
    with open(src, newline="") as f:
        rows = list(csv.reader(f))
    rows[0] = [new if h == old else h for h in rows[0]]
    with open(dst, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)


def svg_texts(path):
    """The texts of a matplotlib SVG (it writes each text as a comment before its glyphs)."""
    if not os.path.isfile(path):
        return set()
    with open(path) as f:
        return set(re.findall(r"<!-- (.*?) -->", f.read()))


def check_names_from_files(args, run, script, out, traces):
    """Figures and tables of a folder with a method and a true cost named as no script knows."""
    renamed = out("renamed")
    proc = run([args.formbench, "run", os.path.join(args.source, "configs", "smoke.yaml"),
                "--jobs", "1", "--quiet", "--out", renamed,
                "--set", f"methods.FS.name={NEW_METHOD}"])
    if not check(proc.returncode == 0, f"formbench run with FS renamed: {proc.stderr.strip()}"):
        return
    rename_true_cost(renamed, OLD_COST, NEW_COST)
    with open(os.path.join(renamed, "manifest.json")) as f:
        manifest = json.load(f)
    check(NEW_METHOD in manifest["methods"] and NEW_COST in manifest["true_costs"],
          f"renamed folder lacks its new names: {manifest['methods']} {manifest['true_costs']}")

    tables = os.path.join(renamed, "tables.csv")
    check_script_ok(script("plot_tables.py", tables, "--out", out("renamed_tables.svg")),
                    "plot_tables on renamed names")
    texts = svg_texts(out("renamed_tables.svg"))
    for want in (NEW_METHOD, f"true cost: {NEW_COST}"):
        check(want in texts, f"plot_tables: the figure lacks the text '{want}'")
    check(f"true cost: {OLD_COST}" not in texts, f"plot_tables still draws '{OLD_COST}'")

    fs_trace, fpaw_trace = out("renamed_fs.csv"), out("renamed_fp-aw.csv")
    rename_column(traces["fs"], fs_trace, OLD_COST, NEW_COST)
    rename_column(traces["fp-aw"], fpaw_trace, OLD_COST, NEW_COST)
    check_script_ok(script("plot_costs.py", fpaw_trace, fs_trace, "--labels", f"FP-AW,{NEW_METHOD}",
                           "--out", out("renamed_costs.svg")), "plot_costs on renamed names")
    texts = svg_texts(out("renamed_costs.svg"))
    for want in (NEW_METHOD, f"true cost: {NEW_COST}", "true cost: violation"):
        check(want in texts, f"plot_costs: the figure lacks the text '{want}'")
    check(not any(t.strip() == f"true cost: {OLD_COST}" for t in texts),
          f"plot_costs still draws a '{OLD_COST}' panel")

    table2 = script("reproduction_tables.py", "table2", renamed)
    check_script_ok(table2, "reproduction_tables table2 on renamed names")
    header = table2.stdout.splitlines()[0] if table2.stdout else ""
    check(f"| {NEW_METHOD} (ours) |" in header and f"{NEW_METHOD} (paper)" not in header,
          f"reproduction_tables table2: header '{header}' should have {NEW_METHOD} (ours) only")
    check(any(re.match(r"\| env1 \| C \| ", line) for line in table2.stdout.splitlines()),
          f"reproduction_tables table2: no row for {NEW_COST} (C):\n{table2.stdout}")
    ci = script("reproduction_tables.py", "ci", tables)
    check_script_ok(ci, "reproduction_tables ci on renamed names")
    check(f"| {NEW_COST} | env1 |" in ci.stdout,
          f"reproduction_tables ci lacks {NEW_COST}:\n{ci.stdout}")
    fits = script("reproduction_tables.py", "fits", renamed, renamed)
    check_script_ok(fits, "reproduction_tables fits on renamed names")
    check(f"| {NEW_METHOD} ALL |" in fits.stdout and "C total" in fits.stdout,
          f"reproduction_tables fits lacks {NEW_METHOD} or {NEW_COST}:\n{fits.stdout}")


def main():
    args = arguments("--formbench", "--source", keep=True, description=__doc__.splitlines()[0])
    python = sys.executable
    scripts = os.path.join(args.source, "scripts")
    env_file = os.path.join(args.source, "environments", "env1.yaml")
    methods = os.path.join(args.source, "configs", "methods")

    try:
        for module in ("matplotlib", "numpy", "yaml"):
            importlib.import_module(module)
    except ImportError as e:
        print(f"{python} lacks matplotlib/numpy/yaml ({e}): install python3-matplotlib "
              f"python3-numpy python3-yaml", file=sys.stderr)
        return 1

    work = tempfile.mkdtemp(prefix="formbench-plot-")
    try:
        # Inputs from the real CLI.
        traces = {}
        for name, cost in (("fp-aw", "violation"), ("fs", "violation")):
            traces[name] = os.path.join(work, f"{name}.csv")
            proc = run([args.formbench, "trial", "--env", env_file, "--method",
                        os.path.join(methods, f"{name}.yaml"), "--true-cost", cost,
                        "--steps", str(STEPS), "--trace", traces[name]])
            check_script_ok(proc, f"formbench trial {name}")
            if proc.returncode == 0:
                check_trace_cost_columns(scripts, traces[name], json.loads(proc.stdout), name)
        smoke = os.path.join(work, "smoke")
        proc = run([args.formbench, "run", os.path.join(args.source, "configs", "smoke.yaml"),
                    "--jobs", "1", "--quiet", "--out", smoke])
        check_script_ok(proc, "formbench run smoke")
        tables = os.path.join(smoke, "tables.csv")
        if failures:
            return 1
        for name, path in traces.items():
            with open(path) as f:
                check(sum(1 for _ in f) == STEPS + 1, f"trace {name}: expected {STEPS} rows")
        with_basis = os.path.join(work, "fp-aw-with-f.csv")
        add_basis_columns(traces["fp-aw"], with_basis)

        def script(name, *extra):
            return run([python, os.path.join(scripts, name), *extra])

        out = lambda n: os.path.join(work, n)  # noqa: E731

        # Every figure.
        check_script_ok(script("plot_trajectories.py", traces["fp-aw"], "--env", env_file,
                               "--out", out("traj1.png")), "plot_trajectories one trace")
        check_png(out("traj1.png"), "plot_trajectories one trace")
        check_script_ok(script("plot_trajectories.py", traces["fp-aw"], traces["fs"],
                               "--labels", "FP-AW,FS", "--env", env_file, "--time", "3.0",
                               "--title", "test", "--out", out("traj2.png")),
                        "plot_trajectories two traces")
        check_png(out("traj2.png"), "plot_trajectories two traces")
        check_script_ok(script("plot_costs.py", traces["fp-aw"], traces["fs"], "--labels",
                               "FP-AW,FS", "--method", os.path.join(methods, "fp-aw.yaml"),
                               "--out", out("costs.png")), "plot_costs")
        check_png(out("costs.png"), "plot_costs")
        check_script_ok(script("plot_costs.py", with_basis, "--true-costs", "running-mean",
                               "--out", out("costs_f.png")), "plot_costs with f{k} columns")
        check_png(out("costs_f.png"), "plot_costs with f{k} columns")
        check_script_ok(script("plot_tables.py", tables, "--out", out("tables.png")), "plot_tables")
        check_png(out("tables.png"), "plot_tables")
        check_script_ok(script("plot_tables.py", tables, "--value", "mean",
                               "--out", out("tables_mean.png")), "plot_tables --value mean")
        check_png(out("tables_mean.png"), "plot_tables --value mean")
        check_names_from_files(args, run, script, out, traces)

        # Bad input: exit code 2 with a message, no traceback, no output file.
        truncated = out("truncated.csv")
        with open(traces["fs"]) as f, open(truncated, "w") as g:
            g.write(f.read(400))
        missing = out("does-not-exist.csv")
        twice = out("key-twice.yaml")
        with open(env_file) as f, open(twice, "w") as g:
            g.write(f.read() + "name: again\n")
        bad_cases = [
            ("plot_trajectories.py", [missing, "--env", env_file, "--out", out("bad1.png")],
             "missing trace"),
            ("plot_trajectories.py", [traces["fs"], "--env", out("no.yaml"), "--out",
                                      out("bad2.png")], "missing environment"),
            ("plot_trajectories.py", [traces["fs"], "--env", env_file, "--time", "1e6",
                                      "--out", out("bad3.png")], "time outside the trace"),
            ("plot_trajectories.py", [tables, "--env", env_file, "--out", out("bad4.png")],
             "a tables file given as a trace"),
            ("plot_costs.py", [truncated, "--out", out("bad5.png")], "truncated trace"),
            ("plot_costs.py", [traces["fp-aw"], "--basis-names", "a,b", "--out", out("bad6.png")],
             "wrong number of basis names"),
            ("plot_costs.py", [traces["fs"], "--out", os.path.join(missing, "x.png")],
             "missing output folder"),
            ("plot_tables.py", [traces["fs"], "--out", out("bad7.png")], "a trace given as tables"),
            ("plot_tables.py", [missing, "--out", out("bad8.png")], "missing tables"),
            ("plot_tables.py", [tables], "no --out"),
            ("plot_trajectories.py", [traces["fs"], "--env", twice, "--out", out("bad9.png")],
             "an environment with a key given twice"),
            ("reproduction_tables.py", ["table2", missing], "missing tables"),
            ("reproduction_tables.py", ["ci", traces["fs"]], "a trace given as tables"),
        ]
        for name, extra, what in bad_cases:
            proc = script(name, *extra)
            check_input_error(proc, name, f"{name} with {what}")
        for k in range(1, 10):
            check(not os.path.exists(out(f"bad{k}.png")), f"bad input still wrote bad{k}.png")
    finally:
        remove_unless_failed(work, args.keep)
    return exit_code("all plot script checks passed")


if __name__ == "__main__":
    sys.exit(main())
