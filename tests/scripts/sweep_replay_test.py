#!/usr/bin/python3
"""Grid sweeps and replayed figures, end to end (CTest 'sweep_replay').

scripts/sweep.sh on a 2 x 2 grid (two -k groups, one a list-element key) of a 20-step smoke
experiment must write one folder per point and a sweep.csv of 4 rows whose key columns hold the
grid and whose totals equal each point's tables.csv; a rerun reuses the finished runs; the old
single-key usage still works. scripts/plot_sweep.py must draw it as a real PNG (facetted and with
--fix). plot_costs.py and plot_trajectories.py must draw runs of that folder with --from/--run.
Bad input exits 2 without a traceback.
Usage: sweep_replay_test.py --formbench BIN --source REPO [--keep]
"""

import csv
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_scripts_test import check, check_input_error, check_png, check_script_ok, run  # noqa: E402
from test_common import arguments, exit_code, remove_unless_failed  # noqa: E402

ITERATIONS = "methods.FP-AW.planner.adam.iterations"
ZETA = "methods.FP-AW.planner.basis[obstacle].zeta_per_m2"
SMALL = ["--", "--set", "steps=20", "--set", "trials=1"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def totals_of(tables):
    """{(method, cost or ALL): relative} of a tables.csv's TOTAL rows."""
    rows = read_csv(tables)
    return {(r[2], r[0]): r[5] for r in rows[1:] if r[1] == "TOTAL"}


def main():
    args = arguments("--formbench", "--source", keep=True)
    scripts = os.path.join(args.source, "scripts")
    env = dict(os.environ, FORMBENCH_BIN=args.formbench, MPLBACKEND="Agg")
    work = tempfile.mkdtemp(prefix="formbench-sweep-replay-")
    try:
        def sweep(*extra):
            return run(["bash", os.path.join(scripts, "sweep.sh"), "-j", "2"] + list(extra), env=env)

        def script(name, *extra):
            return run([sys.executable, os.path.join(scripts, name)] + list(extra), env=env)

        root = os.path.join(work, "grid")
        proc = sweep("-o", root, "-k", ITERATIONS, "20", "60", "-k", ZETA, "5", "25", *SMALL)
        check_script_ok(proc, "sweep.sh 2 x 2")
        sweep_csv = os.path.join(root, "sweep.csv")
        if not check(os.path.isfile(sweep_csv), "sweep.sh wrote no sweep.csv"):
            return 1
        rows = read_csv(sweep_csv)
        header, points = rows[0], rows[1:]
        check(header[:2] == [ITERATIONS, ZETA], f"sweep.csv key columns: {header[:2]}")
        check(len(points) == 4, f"sweep.csv has {len(points)} rows, want 4")
        check([p[:2] for p in points] == [["20", "5"], ["20", "25"], ["60", "5"], ["60", "25"]],
              f"sweep.csv grid: {[p[:2] for p in points]}")
        # Columns named from tables.csv: every method's ALL and each true cost, values as there.
        first = os.path.join(root, f"{ITERATIONS}=20,{ZETA}=5", "tables.csv")
        totals = totals_of(first)
        want = []
        for method in dict.fromkeys(m for m, _ in totals):
            want.append(f"{method}/ALL")
            want += [f"{method}/{c}" for m, c in totals if m == method and c != "ALL"]
        check(header[2:] == want, f"sweep.csv total columns {header[2:]}, want {want}")
        for point in points:
            folder = os.path.join(root, f"{ITERATIONS}={point[0]},{ZETA}={point[1]}")
            t = totals_of(os.path.join(folder, "tables.csv"))
            cells = dict(zip(header[2:], point[2:]))
            check(all(cells[f"{m}/{c}"] == v for (m, c), v in t.items()),
                  f"sweep.csv row {point[:2]} differs from {folder}/tables.csv")
        check(len({tuple(p[2:]) for p in points}) > 1, "every grid point has the same totals")
        check(len(proc.stdout.strip().splitlines()) == 5, f"sweep.sh stdout: {proc.stdout}")

        # A rerun reuses every finished run and writes the same sweep.csv.
        before = open(sweep_csv).read()
        again = sweep("-o", root, "-k", ITERATIONS, "20", "60", "-k", ZETA, "5", "25", *SMALL)
        check_script_ok(again, "sweep.sh rerun")
        check(open(sweep_csv).read() == before, "a rerun changed sweep.csv")
        check(again.stderr.count("0 run(s) done, 6 already finished") == 4,
              f"a rerun ran again: {again.stderr}")
        # The single-key usage: values after the -k (and after other options), default key.
        single = os.path.join(work, "single")
        proc = sweep("-k", ITERATIONS, "-o", single, "20", "60", *SMALL)
        check_script_ok(proc, "sweep.sh one key")
        one = read_csv(os.path.join(single, "sweep.csv"))
        check([r[0] for r in one] == [ITERATIONS, "20", "60"], f"single-key sweep.csv: {one}")
        check(os.path.isfile(os.path.join(single, f"{ITERATIONS}=60", "tables.csv")),
              "single-key folder layout ROOT/KEY=VALUE changed")

        for bad, what in [(["-o", root, "1", "-k", "trials", "2"], "a value before -k"),
                          (["-o", root, "-k", "trials"], "a key without values"),
                          (["-o", root, "-k", "trials", "1", "-k", "trials", "2"], "a key twice"),
                          (["-o", root, "-k", "output", "a/b"], "a value with '/'")]:
            proc = sweep(*bad)
            check(proc.returncode == 2 and "sweep.sh:" in proc.stderr,
                  f"sweep.sh with {what}: exit {proc.returncode}, stderr {proc.stderr.strip()}")

        out = os.path.join(work, "figures")
        os.makedirs(out)
        proc = script("plot_sweep.py", sweep_csv, "--x", ITERATIONS, "--out",
                      os.path.join(out, "sweep_facets.png"))
        check_script_ok(proc, "plot_sweep.py facetted")
        check_png(os.path.join(out, "sweep_facets.png"), "plot_sweep.py facetted")
        proc = script("plot_sweep.py", sweep_csv, "--x", ZETA, "--fix", f"{ITERATIONS}=60",
                      "--log-x", "--out", os.path.join(out, "sweep_fixed.png"))
        check_script_ok(proc, "plot_sweep.py --fix")
        check_png(os.path.join(out, "sweep_fixed.png"), "plot_sweep.py --fix")
        for extra, what in [(["--x", "trials"], "an unknown --x"),
                            ([], "two keys and no --x"),
                            (["--x", ITERATIONS, "--fix", f"{ZETA}=7"], "a --fix value not swept"),
                            (["--x", ITERATIONS, "--fix", "nonsense"], "a --fix without '='")]:
            proc = script("plot_sweep.py", sweep_csv, *extra, "--out", os.path.join(out, "bad.png"))
            check_input_error(proc, "plot_sweep.py", f"plot_sweep.py with {what}")
        proc = script("plot_sweep.py", first, "--out", os.path.join(out, "bad.png"))
        check_input_error(proc, "plot_sweep.py", "plot_sweep.py with a tables.csv")
        check(not os.path.exists(os.path.join(out, "bad.png")), "bad input still wrote bad.png")

        # Runs of a grid point's folder, drawn by replaying them.
        folder = os.path.join(root, f"{ITERATIONS}=60,{ZETA}=25")
        proc = script("plot_costs.py", "--from", folder, "--run", "env1__FP-AW__obstacle__t0",
                      "env1__FP__all__t0", "--out", os.path.join(out, "costs.png"))
        check_script_ok(proc, "plot_costs.py --from")
        check("warning" not in proc.stderr, f"plot_costs.py --from warned: {proc.stderr.strip()}")
        check_png(os.path.join(out, "costs.png"), "plot_costs.py --from")
        proc = script("plot_trajectories.py", "--from", folder, "--run", "env1__FS__all__t0",
                      "--out", os.path.join(out, "trajectories.png"))
        check_script_ok(proc, "plot_trajectories.py --from")
        check_png(os.path.join(out, "trajectories.png"), "plot_trajectories.py --from")
        for name, extra, what in [
                ("plot_costs.py", ["--from", folder, "--run", "env1__FP__all__t7"], "an unknown run"),
                ("plot_costs.py", ["--from", os.path.join(work, "nowhere"), "--run", "x"],
                 "a missing folder"),
                ("plot_costs.py", ["--from", folder], "--from without --run"),
                ("plot_trajectories.py", ["--from", folder, "--run", "env1__FS__all__t0", "--env",
                                          os.path.join(args.source, "environments/env1.yaml")],
                 "--from and --env")]:
            proc = script(name, *extra, "--out", os.path.join(out, "bad.png"))
            check_input_error(proc, name, f"{name} with {what}")
        check(not os.path.exists(os.path.join(out, "bad.png")), "bad input still wrote bad.png")
    finally:
        remove_unless_failed(work, args.keep)
    return exit_code("all sweep and replay checks passed")


if __name__ == "__main__":
    sys.exit(main())
