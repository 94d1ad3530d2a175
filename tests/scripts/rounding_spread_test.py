#!/usr/bin/python3
"""scripts/rounding_spread.py (CTest 'rounding_spread'): the moved copies differ from the scene in
exactly one start coordinate, by 1e-12 m; one binary given twice prints the same figures twice;
a malformed --binary exits non-zero with a message.
Usage: rounding_spread_test.py --formbench FORMBENCH --source REPO
"""

import importlib.util
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, exit_code, fail  # noqa: E402


def main():
    args = arguments("--formbench", "--source")
    script = os.path.join(args.source, "scripts", "rounding_spread.py")
    spec = importlib.util.spec_from_file_location("rounding_spread", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)

    with tempfile.TemporaryDirectory(prefix="formbench-rounding-test-") as tmp:
        scene = os.path.join(tmp, "s.yaml")
        subprocess.run([args.formbench, "env", "generate", "--seed", "3", "--agents", "6", "--out", scene],
                       check=True, capture_output=True)
        with open(scene) as f:
            text = f.read()
        moved = module.nudged(text, 2, 1e-12)
        before, after = text.split("\n"), moved.split("\n")
        changed = [i for i, (a, b) in enumerate(zip(before, after)) if a != b]
        if len(before) != len(after) or len(changed) != 1:
            fail(f"expected one changed line, got {changed}")
        else:
            pose = lambda line: [float(v) for v in re.search(r"\[([^\]]*)\]", line).group(1).split(",")]  # noqa: E731
            old, new = pose(before[changed[0]]), pose(after[changed[0]])
            if not (abs((new[0] - old[0]) - 1e-12) < 1e-15 and new[1:] == old[1:]):
                fail(f"agent 2 moved from {old} to {new}, expected x + 1e-12 only")
            agent_lines = [i for i, line in enumerate(before) if "pose:" in line and line.startswith("  - ")]
            if changed[0] != agent_lines[2]:
                fail(f"moved line {changed[0]}, expected agent 2's line {agent_lines[2]}")

    proc = subprocess.run([sys.executable, script, "--agents", "5", "--nudges", "1",
                           "--binary", f"a={args.formbench}", "--binary", f"b={args.formbench}"],
                          capture_output=True, text=True)
    lines = proc.stdout.strip().split("\n")
    if proc.returncode != 0 or len(lines) != 3:
        fail(f"two binaries: exit {proc.returncode}, output {proc.stdout!r} {proc.stderr!r}")
    elif lines[1].replace("  a:", "") != lines[2].replace("  b:", "") or "crossings" not in lines[1]:
        fail(f"the same binary twice printed different figures: {lines[1:]}")

    bad = subprocess.run([sys.executable, script, "--agents", "5", "--binary", "no-equals-sign"],
                         capture_output=True, text=True)
    if bad.returncode == 0 or "LABEL=PATH" not in bad.stderr:
        fail(f"a malformed --binary: exit {bad.returncode}, stderr {bad.stderr!r}")

    return exit_code("rounding_spread_test: ok")


if __name__ == "__main__":
    sys.exit(main())
