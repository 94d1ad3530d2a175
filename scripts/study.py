#!/usr/bin/env python3
"""The pre-registered factorial study (configs/study/plan.yaml; docs/fidelity.md).

Every cell of the plan (the crossed factors in every world, each world's fully literal cell and
the one-at-a-time cells around its default) runs on the world's reported and evaluation scenes
through one shared run cache, and is checked with `formbench claims` (the plan's claims file).
The plan's digest (first 16 hex digits of the SHA-256 of its bytes) goes into every result
folder's manifest as `study_plan`; a folder whose runs were made under another digest is never
reported (the study stops and names it; `--force` makes its runs again).

  scripts/study [--plan FILE] [--out DIR] [--jobs N] [--cells SUBSTRING,...] [--trials-scale F]
  scripts/study --shard K/N [--plan FILE] [--out DIR] [--jobs N]   (runs only, into the cache)
writes DIR/<world>/<set>/<cell>/ (tables, claims.json; runs/ are not committed), and
the verdict tables (verdicts.md, verdicts.json) in DIR; default DIR = results/study. With --shard, shard K of N
of every cell's runs goes into DIR/cache (and DIR/shards/K/, not reported); a later call
without --shard reads them from the cache, so the shards of a cluster (scripts/slurm/study.sbatch)
give the same claims.json byte for byte as one machine. A call on a subset (--cells, --worlds,
--kinds) runs only those cells but reports every cell of the plan: the others from their existing
folders (claims checked again, nothing simulated), or as not run.
"""
import argparse
import concurrent.futures
import hashlib
import itertools
import json
import os
import re
import subprocess
import sys
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import run_common  # noqa: E402

CLASS_ORDER = {"literal": 0, "text-consistent": 1, "privileged": 2}


def plan_digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()[:16]


def slug(label):
    return re.sub(r"[^A-Za-z0-9.]+", "-", label).strip("-")


def method_sets(factor, level):
    return [f"methods.{m}.{key}" for m in factor["methods"] for key in level["sets"]]


def cells(plan):
    """Every cell: dict(world, kind, label, cls, levels, sets, methods)."""
    factors = plan["factors"]
    names = list(factors)
    default = plan["default"]
    out = []
    for world, w in plan["worlds"].items():
        for combo in itertools.product(*(factors[n]["levels"] for n in names)):
            levels = {n: lvl["label"] for n, lvl in zip(names, combo)}
            cls = max((lvl["class"] for lvl in combo), key=lambda c: CLASS_ORDER[c])
            if cls == "literal" and any(lvl["class"] != "literal" for lvl in combo):
                cls = "text-consistent"
            sets = list(w["sets"]) + [s for n, lvl in zip(names, combo) for s in method_sets(factors[n], lvl)]
            label = ", ".join(f"{n}={levels[n]}" for n in names)
            kind = "default" if levels == default else "factorial"
            if all(levels[n] == default[n] for n in names if n != "neighbours") and \
                    any(lvl["class"] == "privileged" for lvl in combo):
                kind = "oracle"
            out.append({"world": world, "kind": kind, "label": label, "cls": cls, "levels": levels,
                        "sets": sets, "methods": None})
        lit = plan["literal"]
        out.append({"world": world, "kind": "literal", "label": "fully literal", "cls": "literal",
                    "levels": {}, "sets": list(w["sets"]) + lit["sets"], "methods": lit["methods"]})
        default_sets = next(c["sets"] for c in out if c["world"] == world and c["kind"] == "default")
        for oat in plan["one_at_a_time"]:
            out.append({"world": world, "kind": "one-at-a-time", "label": oat["label"], "cls": "text-consistent",
                        "levels": {}, "sets": default_sets + oat["sets"], "methods": None})
    return out


def run_cell(cell, set_name, plan, plan_dir, digest, args, shard=None):
    world = plan["worlds"][cell["world"]]
    config = os.path.join(plan_dir, world[set_name])
    folder = os.path.join(args.out, cell["world"], set_name, slug(cell["label"]))
    if shard:
        folder = os.path.join(args.out, "shards", shard.replace("/", "-of-"), cell["world"], set_name,
                              slug(cell["label"]))
    check_folder(folder, digest, args.force)
    trials = max(1, round(plan["trials"][set_name] * args.trials_scale))
    cmd = [run_common.binary(), "run", config, "--quiet", "--out", folder, "--cache", os.path.join(args.out, "cache"),
           f"--set=trials={trials}", f"--set=steps={plan['steps']}", f"--set=study_plan={digest}"]
    if cell["methods"]:
        methods = ", ".join(os.path.normpath(os.path.join(plan_dir, m)) for m in cell["methods"])
        cmd.append(f"--set=methods=[{methods}]")
    if args.jobs:
        cmd.append(f"--jobs={args.jobs}")
    if shard:
        cmd.append(f"--shard={shard}")
    if args.force:
        cmd.append("--force")
    cmd += [f"--set={s}" for s in cell["sets"]]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"study: {' '.join(cmd)} exited {done.returncode}:\n{done.stdout}{done.stderr}")
    return folder, done.stdout + done.stderr


def made_under(folder):
    """The plan digest a folder's runs were made under: '' without one, None without a manifest."""
    manifest = os.path.join(folder, "manifest.json")
    if not os.path.exists(manifest):
        return None
    with open(manifest) as f:
        return json.load(f).get("config", {}).get("experiment", {}).get("study_plan", "")


def check_folder(folder, digest, force):
    """A folder made under another plan is never reported (nor silently replaced)."""
    made = made_under(folder)
    if made is None:
        return
    if made != digest:
        if force:
            return
        sys.exit(f"study: {folder} holds runs made under study plan {made or '(none)'}, not {digest}: "
                 "its verdicts belong to another plan; remove it or pass --force to make its runs again")


def claims_of(folder, plan, plan_dir):
    """claims.json of a folder of this plan (the caller checked its digest: made_under, or
    run_cell's check_folder and the run that wrote this digest into the manifest)."""
    claims_file = os.path.normpath(os.path.join(plan_dir, plan["claims"]))
    done = subprocess.run([run_common.binary(), "claims", folder, claims_file], capture_output=True, text=True)
    if done.returncode not in (0, 1):
        sys.exit(f"study: formbench claims failed on {folder}:\n{done.stderr}")
    with open(os.path.join(folder, "claims.json")) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", default=os.path.join(ROOT, "configs/study/plan.yaml"))
    parser.add_argument("--out", default=os.path.join(ROOT, "results/study"))
    parser.add_argument("--jobs", type=int, default=0, help="threads of each formbench run (default: all cores)")
    parser.add_argument("--folders", type=int, default=2,
                        help="result folders made or checked at once (default 2; results do not depend on it)")
    # The filters of the cells to make: each a comma-separated list, empty for all.
    for flag, items in [("--cells", "substrings of cell labels"), ("--worlds", "worlds"),
                        ("--kinds", "cell kinds: factorial, default, oracle, literal, one-at-a-time")]:
        parser.add_argument(flag, default="", help=f"comma-separated {items} (default: all)")
    parser.add_argument("--shard", default="", help="K/N: run shard K of N of every cell into the cache only")
    parser.add_argument("--trials-scale", type=float, default=1.0,
                        help="scale the plan's trials (a quick look; such folders are not the plan's)")
    parser.add_argument("--force", action="store_true", help="make again the runs of folders of another plan")
    parser.add_argument("--runs-only", action="store_true", help="only run the simulations")
    parser.add_argument("--report-only", action="store_true",
                        help="run no simulation: check the claims of the cells' existing folders again")
    args = parser.parse_args()
    if args.shard and not re.fullmatch(r"\d+/\d+", args.shard):
        sys.exit(f"study: --shard takes K/N, got {args.shard!r}")
    with open(args.plan) as f:
        plan = yaml.safe_load(f)
    plan_dir = os.path.dirname(os.path.abspath(args.plan))
    digest = plan_digest(args.plan)
    if args.trials_scale != 1.0:
        digest += f"-x{args.trials_scale:g}"  # not the plan's trials: never the plan's verdicts
    selected = [c for c in cells(plan)
                if (not args.cells or any(s in c["label"] for s in args.cells.split(",")))
                and (not args.worlds or c["world"] in args.worlds.split(","))
                and (not args.kinds or c["kind"] in args.kinds.split(","))]
    for world in {c["world"] for c in selected}:
        for set_name in plan["report_sets"]:
            config = os.path.join(plan_dir, plan["worlds"][world][set_name])
            if not os.path.exists(config):
                sys.exit(f"study: world {world!r} has no {set_name} experiment {config}")
    print(f"study: plan {args.plan} (digest {digest}), {len(selected)} cells x {len(plan['report_sets'])} sets",
          flush=True)
    started = time.time()
    # Cells outside the selection are reported from their existing folders (claims checked
    # again, nothing simulated), so verdicts.md always covers the whole plan.
    every = cells(plan)
    keys = {(c["world"], c["kind"], c["label"]) for c in selected}
    units = [(i, set_name) for i, c in enumerate(every) for set_name in plan["report_sets"]
             if (c["world"], c["kind"], c["label"]) in keys or not (args.shard or args.runs_only)]
    results = [dict(c, sets_results={}) for c in every]

    def unit(i, set_name):
        cell, t0 = every[i], time.time()
        if args.report_only or (cell["world"], cell["kind"], cell["label"]) not in keys:
            folder = os.path.join(args.out, cell["world"], set_name, slug(cell["label"]))
            if made_under(folder) != digest:
                # A cell not run yet (or under another plan) is reported as not run (verdicts.md
                # shows '-'), never guessed.
                return f"{cell['world']:10s} {set_name:10s} {cell['label']:60s} not run", None
            log = ""
        else:
            folder, log = run_cell(cell, set_name, plan, plan_dir, digest, args, args.shard or None)
        if args.shard or args.runs_only:
            return log + f"{cell['world']:10s} {set_name:10s} {cell['label']:60s} {time.time() - t0:6.1f} s (runs only)", None
        claims = claims_of(folder, plan, plan_dir)
        result = {"folder": os.path.relpath(folder, args.out), "claims": claims, "wall_s": round(time.time() - t0, 1)}
        return log + f"{cell['world']:10s} {set_name:10s} {cell['label']:60s} {time.time() - t0:6.1f} s", result

    # Folders are independent (the run cache takes concurrent writers): --folders of them at once.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.folders)) as pool:
        futures = {pool.submit(unit, i, set_name): (i, set_name) for i, set_name in units}
        for future in concurrent.futures.as_completed(futures):
            i, set_name = futures[future]
            line, result = future.result()
            print(line, flush=True)
            if result is not None:
                results[i]["sets_results"][set_name] = result
    elapsed = time.time() - started
    if args.shard or args.runs_only:
        print(f"study: runs of {len(selected)} cells in {elapsed:.0f} s")
        return
    import study_report  # noqa: E402  (the verdict tables)
    study_report.write(results, plan, digest, elapsed, args)
    print(f"study: {len(results)} cells in {elapsed:.0f} s")


if __name__ == "__main__":
    main()
