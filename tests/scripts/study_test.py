#!/usr/bin/python3
"""scripts/study.py on a tiny plan (CTest 'study_plan'): the plan's digest is in every folder's
manifest, shards run into the cache give claims.json and tables byte-identical to one machine's,
a folder made under another plan digest is refused (and --force makes its runs again), and
--report-only checks the claims of existing folders without simulating.
Usage: study_test.py --formbench BIN --source REPO
"""
import glob
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, exit_code  # noqa: E402


def run(cmd, env, expect=0):
    """cmd's process; a test-ending failure when it does not exit `expect` (None: any code)."""
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if expect is not None and done.returncode != expect:
        print(done.stdout, done.stderr, sep="\n")
        sys.exit(f"FAIL: {' '.join(cmd)} exited {done.returncode}, want {expect}")
    return done


def experiment(path, source, envs):
    scenes = ", ".join(os.path.join(source, "environments", e) for e in envs)
    methods = ", ".join(os.path.join(source, "configs/methods", m) for m in ("fp-aw.yaml", "fp.yaml", "fs.yaml", "af.yaml"))
    with open(path, "w") as f:
        f.write(f"name: tiny\nseed: 5\nsteps: 40\ntrials: 9\nenvironments: [{scenes}]\nmethods: [{methods}]\n"
                "true_costs: [protection, obstacle, violation]\noutput: out\n")


PLAN = """name: tiny
claims: {claims}
steps: 40
trials: {{reported: 2, evaluation: 1}}
worlds:
  today: {{reported: reported.yaml, evaluation: evaluation.yaml, sets: []}}
factors:
  neighbours:
    methods: [FP-AW, FP]
    levels:
      - {{label: all, class: literal, sets: ["planner.basis[protection].neighbours.kind=all"]}}
      - {{label: nearest k=1, class: text-consistent, sets: ["planner.basis[protection].neighbours.kind=nearest"]}}
  weight_fit:
    methods: [FP-AW]
    levels:
      - {{label: simplex, class: literal, sets: ["adaptive_weights.fit=simplex"]}}
default: {{neighbours: nearest k=1, weight_fit: simplex}}
literal:
  methods: [{literal}]
  sets: []
one_at_a_time:
  - label: box half-size 0.25 m
    sets: ["methods.FS.box.half_length_m=0.25", "methods.FS.box.half_width_m=0.25"]
report_sets: [reported, evaluation]
"""


def cell_files(out):
    """{relative path: bytes} of every cell's claims.json (its folder line removed) and tables.csv."""
    files = {}
    for path in glob.glob(os.path.join(out, "today", "*", "*", "claims.json")) + \
            glob.glob(os.path.join(out, "today", "*", "*", "tables.csv")):
        with open(path) as f:
            text = f.read()
        if path.endswith("claims.json"):
            doc = json.loads(text)
            doc.pop("folder", None)
            text = json.dumps(doc, sort_keys=True)
        files[os.path.relpath(path, out)] = text
    return files


def main():
    args = arguments("--formbench", "--source")
    env = dict(os.environ, FORMBENCH_BIN=args.formbench)
    study = [sys.executable, os.path.join(args.source, "scripts/study.py")]
    tmp = tempfile.mkdtemp(prefix="formbench-study-")
    try:
        experiment(os.path.join(tmp, "reported.yaml"), args.source, ["env1.yaml"])
        experiment(os.path.join(tmp, "evaluation.yaml"), args.source, ["env2.yaml", "env3.yaml"])
        literal = ", ".join(os.path.join(args.source, "configs/methods/literal", m)
                            for m in ("fp-aw.yaml", "fp.yaml", "fs.yaml", "af.yaml"))
        plan = os.path.join(tmp, "plan.yaml")
        with open(plan, "w") as f:
            f.write(PLAN.format(claims=os.path.join(args.source, "configs/claims/paper.yaml"), literal=literal))
        with open(plan, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()[:16]

        one = os.path.join(tmp, "one")
        run(study + ["--plan", plan, "--out", one, "--jobs", "2"], env)
        folders = glob.glob(os.path.join(one, "today", "*", "*", "manifest.json"))
        check(len(folders) == 2 * 4, f"{len(folders)} cell folders, want 8 (4 cells x 2 sets)")
        for manifest in folders:
            with open(manifest) as f:
                made = json.load(f)["config"]["experiment"].get("study_plan")
            check(made == digest, f"{manifest} records study_plan {made!r}, want {digest}")
        with open(os.path.join(one, "verdicts.json")) as f:
            verdicts = json.load(f)
        check(verdicts["plan_digest"] == digest, "verdicts.json does not carry the plan's digest")
        kinds = sorted(c["kind"] for c in verdicts["cells"])
        check(kinds == ["default", "factorial", "literal", "one-at-a-time"], f"cell kinds {kinds}")

        # Two shards into one cache, then the unsharded call reads them back.
        two = os.path.join(tmp, "two")
        for k in ("0/2", "1/2"):
            run(study + ["--plan", plan, "--out", two, "--jobs", "1", "--shard", k], env)
        check(not glob.glob(os.path.join(two, "today", "*", "*", "claims.json")),
              "a shard reported claims: shards only run into the cache")
        run(study + ["--plan", plan, "--out", two, "--jobs", "2"], env)
        a, b = cell_files(one), cell_files(two)
        check(len(a) == 16 and a.keys() == b.keys(), f"cell files differ: {sorted(a)} against {sorted(b)}")
        for name in a:
            check(a[name] == b[name], f"{name} differs between one machine and two shards")

        # --report-only simulates nothing and gives the same claims.
        before = cell_files(one)
        run(study + ["--plan", plan, "--out", one, "--report-only"], env)
        check(cell_files(one) == before, "--report-only changed a cell's claims or tables")

        # Another plan (one more comment line) is another digest: the old folders are refused.
        with open(plan, "a") as f:
            f.write("# a change\n")
        refused = run(study + ["--plan", plan, "--out", one, "--jobs", "2"], env, expect=None)
        check(refused.returncode != 0, "a folder of another plan was reused")
        check("another plan" in refused.stderr and digest in refused.stderr,
              f"the refusal does not name the plan: {refused.stderr!r}")
        forced = run(study + ["--plan", plan, "--out", one, "--jobs", "2", "--force"], env, expect=None)
        check(forced.returncode == 0, f"--force did not make the runs again: {forced.stderr}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return exit_code("study_plan: all checks passed")


if __name__ == "__main__":
    sys.exit(main())
