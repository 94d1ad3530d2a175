#!/usr/bin/python3
"""How far rounding alone moves a trial: one generated scene, and copies of it with one agent's
start x moved by 1e-12 m (agent 0, 1, ...), each run as a 3000-step FP-AW trial by one or more
formbench binaries (for example a default build and one configured with
-DFORMBENCH_GAUSSIAN_LANES_MIN_AGENTS=51, docs/performance.md "Large teams"). Prints, per binary,
the unmoved scene's obstacle crossings, mean obstacle cost and mean violation, and their
spread (min - max, mean) over the moved copies.

Usage: rounding_spread.py --agents N --binary LABEL=PATH [--binary LABEL=PATH ...]
                          [--nudges 10] [--seed 15] [--method configs/methods/fp-aw.yaml]
Standard library only.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

FIELDS = (("obstacle_crossings", "crossings", lambda r: r["obstacle_crossings"]),
          ("obstacle", "obstacle cost", lambda r: r["means"]["obstacle"]),
          ("violation", "violation", lambda r: r["means"]["violation"]))


def run(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"rounding_spread.py: {' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    return proc.stdout


def nudged(scene_text, agent, delta):
    """The scene with the start x of agent `agent` (0-based, in file order) moved by delta [m]."""
    lines, seen, out = scene_text.split("\n"), -1, []
    in_agents = False
    for line in lines:
        if line.startswith("agents:"):
            in_agents = True
        elif in_agents and not line.startswith("  "):
            in_agents = False
        m = re.match(r"(\s+- \{pose: \[)([-0-9.eE+]+)(,.*)", line) if in_agents else None
        if m:
            seen += 1
            if seen == agent:
                line = f"{m.group(1)}{float(m.group(2)) + delta!r}{m.group(3)}"
        out.append(line)
    if seen < agent:
        sys.exit(f"rounding_spread.py: the scene has {seen + 1} agents, cannot move agent {agent}")
    return "\n".join(out)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", type=int, required=True)
    ap.add_argument("--binary", action="append", required=True, help="LABEL=PATH of a formbench binary")
    ap.add_argument("--nudges", type=int, default=10)
    ap.add_argument("--seed", default="15")
    ap.add_argument("--method", default=os.path.join(root, "configs", "methods", "fp-aw.yaml"))
    args = ap.parse_args()
    binaries = [b.split("=", 1) for b in args.binary]
    if any(len(b) != 2 for b in binaries):
        sys.exit("rounding_spread.py: --binary takes LABEL=PATH")
    entities = 3 + max(0, args.agents - 8) // 8  # as the scaling bench (docs/notes/bench.md)

    with tempfile.TemporaryDirectory(prefix="formbench-rounding-") as tmp:
        base = os.path.join(tmp, "scene.yaml")
        run([binaries[0][1], "env", "generate", "--seed", args.seed, "--agents", str(args.agents),
             "--threats", str(entities), "--obstacles", str(entities), "--out", base])
        with open(base) as f:
            text = f.read()
        scenes = [base]
        for j in range(args.nudges):
            path = os.path.join(tmp, f"nudged{j}.yaml")
            with open(path, "w") as f:
                f.write(nudged(text, j % args.agents, 1e-12))
            scenes.append(path)
        print(f"{args.agents} agents, {entities} threats and obstacles (seed {args.seed}), 3000 steps, "
              f"{os.path.relpath(args.method, root)} observing protection; moved: agent j's start x + 1e-12 m, "
              f"j = 0..{args.nudges - 1}")
        for label, binary in binaries:
            results = [json.loads(run([binary, "trial", "--env", s, "--method", args.method,
                                       "--true-cost", "protection"])) for s in scenes]
            cells = []
            for _, name, get in FIELDS:
                values = [get(r) for r in results[1:]]
                cells.append(f"{name} {get(results[0]):.4g} (moved: {min(values):.4g} - {max(values):.4g}, "
                             f"mean {statistics.mean(values):.4g})")
            print(f"  {label}: " + "; ".join(cells))


if __name__ == "__main__":
    main()
