#!/usr/bin/python3
"""scripts/calibrate.py (CTest 'calibrate_script'): the rule's mechanics on its --smoke set (two
throwaway scenes of seeds 9001-9002, 30 steps, 1 trial, two candidates per coordinate). Checks:
only FS and AF are ever run; every stage's candidates are in candidates.csv; the choice is no
farther from the target than any stage 1 grid point nor than today's world (stage 1 holds today's
world, stage 2 keeps the incumbent unless a candidate is strictly better); a rerun resumes from
its records and writes the same choice; --write-world refuses to run without a choice.
Usage: calibrate_test.py --formbench FORMBENCH --source REPO
"""

import csv
import glob
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, exit_code, fail  # noqa: E402


def main():
    args = arguments("--formbench", "--source")
    script = os.path.join(args.source, "scripts", "calibrate.py")
    env = dict(os.environ, FORMBENCH_BIN=args.formbench)
    with tempfile.TemporaryDirectory(prefix="formbench-calibrate-test-") as tmp:
        out = os.path.join(tmp, "cal")
        run = [sys.executable, script, "--smoke", "--jobs", "2", "--out", out]
        subprocess.run(run, check=True, env=env, capture_output=True)
        with open(os.path.join(out, "choice.json")) as f:
            choice = json.load(f)
        with open(os.path.join(out, "candidates.csv")) as f:
            rows = list(csv.DictReader(f))
        methods = set()
        for path in glob.glob(os.path.join(out, "runs", "*", "runs", "*.json")):
            with open(path) as f:
                methods.add(json.load(f)["method"])
        if methods != {"FS", "AF"}:
            fail(f"the calibration ran {sorted(methods)}, expected FS and AF only")
        stages = {r["stage"].split(".")[0] for r in rows}
        if stages != {"0", "1", "2"}:
            fail(f"stages in candidates.csv: {sorted(stages)}")
        # Smoke grid of round 2: two candidates of each of its 6 coordinates x 2 normalisations.
        stage1 = [r for r in rows if r["stage"] == "1"]
        if len(stage1) != 128:
            fail(f"{len(stage1)} stage 1 candidates, expected 128")
        if choice.get("round") != 2:
            fail("the default round is not 2")
        best1 = min(float(r["D"]) for r in stage1)
        today = next(float(r["D"]) for r in rows if r["note"] == "today's world")
        if not choice["D"] <= best1 + 1e-12 or not choice["D"] <= today + 1e-12:
            fail(f"choice D {choice['D']} above stage 1's best {best1} or today's {today}")
        if choice["D_today"] != today:
            fail("choice.json's D_today is not today's world's row")
        for r in rows:
            if not 0.0 <= float(r["D"]):
                fail(f"negative distance in {r}")
        # A rerun finds every run done (the run folders are named by their overrides).
        before = sorted(glob.glob(os.path.join(out, "runs", "*")))
        subprocess.run(run, check=True, env=env, capture_output=True)
        with open(os.path.join(out, "choice.json")) as f:
            if json.load(f) != choice:
                fail("a rerun chose differently")
        if sorted(glob.glob(os.path.join(out, "runs", "*"))) != before:
            fail("a rerun made new run folders")
        missing = subprocess.run([sys.executable, script, "--write-world", "--out", os.path.join(tmp, "none")],
                                 env=env, capture_output=True, text=True)
        if missing.returncode == 0:
            fail("--write-world without a choice.json succeeded")
    return exit_code("calibrate_test: ok")


if __name__ == "__main__":
    sys.exit(main())
