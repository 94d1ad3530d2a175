#!/usr/bin/python3
"""End-to-end test of the figure scripts (registered with CTest as 'plot_scripts').

Writes 200-step traces and smoke tables with the built CLI into a temporary folder, runs every
figure script on them and checks that each writes a PNG that has the PNG signature, is larger
than 10 kB and is not blank (enough non-background pixels); then checks that bad input ends
with exit code 2 and a one-line 'error:' message, never a Python traceback.
Usage: plot_scripts_test.py --formbench BIN --source REPO [--keep]
"""

import argparse
import csv
import importlib
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 10 * 1024
STEPS = 200

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}", flush=True)
    return condition


def run(cmd, **kwargs):
    started = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    print(f"[{time.monotonic() - started:5.2f} s, rc {proc.returncode}] "
          + " ".join(os.path.basename(c) if i == 1 else c for i, c in enumerate(cmd)), flush=True)
    return proc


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


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--formbench", required=True, help="the built formbench CLI")
    p.add_argument("--source", required=True, help="the repository root")
    p.add_argument("--keep", action="store_true", help="keep the temporary folder")
    args = p.parse_args()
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

        # Bad input: exit code 2 with a message, no traceback, no output file.
        truncated = out("truncated.csv")
        with open(traces["fs"]) as f, open(truncated, "w") as g:
            g.write(f.read(400))
        missing = out("does-not-exist.csv")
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
        ]
        for name, extra, what in bad_cases:
            proc = script(name, *extra)
            check_input_error(proc, name, f"{name} with {what}")
        for k in range(1, 9):
            check(not os.path.exists(out(f"bad{k}.png")), f"bad input still wrote bad{k}.png")
    finally:
        if failures or args.keep:
            print(f"inputs and outputs kept in {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all plot script checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
