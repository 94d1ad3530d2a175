"""The tables of the factorial study (scripts/study.py): verdicts.md and verdicts.json.

A claim of claims.json (docs/results.md) is shown as `verdict value [trial-level interval]
{environment-level interval}`; a `?` marks a verdict its trial-level interval does not settle.
"""
import os

import run_common


def number(x):
    return "undefined" if x is None else f"{x:.2f}"


def interval(claim, *keys):
    """The first of `keys` that is an interval of the claim (formbench.claims/2: `trial_level` and
    `environment_level`, null ends when not available; /1: `interval`)."""
    for key in keys:
        i = claim.get(key)
        if isinstance(i, dict) and "low" in i and i.get("available", True):
            return i
    return None


def claim_text(claim):
    trial = interval(claim, "trial_level", "interval", "trial_interval")
    env = interval(claim, "environment_level", "environment_interval")
    settled = trial.get("confident", True) if trial else claim.get("confident", True)
    text = f"{claim['verdict']}{'' if settled else '?'} {number(claim.get('value'))}"
    if trial:
        text += f" [{number(trial['low'])}, {number(trial['high'])}]"
    if env:
        text += f" {{{number(env['low'])}, {number(env['high'])}}}"
    return text


def claim_map(claims_json):
    return {c["id"]: c for c in claims_json["claims"]}


def claims_digest(plan, args):
    """The claims file's digest (its bands are the analysis; the plan's digest covers the cells)."""
    import hashlib
    path = os.path.join(os.path.dirname(os.path.abspath(args.plan)), plan["claims"])
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()[:16]


def write(results, plan, digest, elapsed, args):
    worlds = list(plan["worlds"])
    claims_sha = claims_digest(plan, args)
    sets = plan["report_sets"]
    first = next(r for r in results if r["sets_results"])
    ids = [c["id"] for c in first["sets_results"][sets[0]]["claims"]["claims"]]
    lines = ["# The factorial study (scripts/study, configs/study/plan.yaml)", "",
             f"Plan digest `{digest}` (in every folder's manifest as `study_plan`). A cell reads: verdict, value,",
             "[trial-level 95% interval] {environment-level 95% interval, scenes resampled then trials};",
             "`?` where the trial-level interval crosses the claim's band. Claims and bands:",
             f"{plan['claims']} (relative to configs/study/; digest `{claims_sha}`).", ""]
    # The verdict matrix: claim x world x reading class.
    lines += ["## Verdict matrix", ""]
    for set_name in reversed(sets):
        lines += [f"### {set_name} scenes", "", "| claim | " + " | ".join(
            f"{w}: {k}" for w in worlds for k in ("literal", "default", "oracle")) + " |",
            "|---|" + "---|" * (3 * len(worlds))]
        for cid in ids:
            row = []
            for w in worlds:
                for kind in ("literal", "default", "oracle"):
                    cell = next((r for r in results if r["world"] == w and r["kind"] == kind and set_name in r["sets_results"]), None)
                    row.append(claim_text(claim_map(cell["sets_results"][set_name]["claims"])[cid]) if cell else "-")
            lines.append(f"| {cid} | " + " | ".join(row) + " |")
        lines.append("")
    # Robustness: in how many text-consistent factorial cells each claim holds.
    lines += ["## In how many text-consistent cells a claim holds (a count, not a choice)", "",
              "| claim | " + " | ".join(f"{w} {s}" for w in worlds for s in sets) + " |",
              "|---|" + "---:|" * (len(worlds) * len(sets))]
    for cid in ids:
        row = []
        for w in worlds:
            for s in sets:
                pool = [r for r in results if r["world"] == w and r["kind"] in ("factorial", "default")
                        and r["cls"] == "text-consistent" and s in r["sets_results"]]
                held = sum(claim_map(r["sets_results"][s]["claims"])[cid]["verdict"] == "holds" for r in pool)
                row.append(f"{held} / {len(pool)}")
        lines.append(f"| {cid} | " + " | ".join(row) + " |")
    lines.append("")
    # Every cell.
    for w in worlds:
        for s in sets:
            lines += [f"## Every cell: {w} world, {s} scenes", "",
                      "| cell | kind | class | " + " | ".join(ids) + " |", "|---|---|---|" + "---|" * len(ids)]
            for r in results:
                if r["world"] != w or s not in r["sets_results"]:
                    continue
                cm = claim_map(r["sets_results"][s]["claims"])
                lines.append(f"| {r['label']} | {r['kind']} | {r['cls']} | " +
                             " | ".join(claim_text(cm[c]) if c in cm else "-" for c in ids) + " |")
            lines.append("")
    lines += [f"Wall time of the call that wrote this file: {elapsed:.0f} s with --jobs {args.jobs or 'all cores'} "
              "(runs in the shared run cache are read, not simulated; a cold study's cost is in docs/fidelity.md).", ""]
    run_common.write_markdown(args.out, "verdicts.md", lines)
    slim = [{k: r[k] for k in ("world", "kind", "label", "cls", "levels")} |
            {"sets": {s: {"folder": v["folder"], "claims": v["claims"]["claims"]} for s, v in r["sets_results"].items()}}
            for r in results]
    run_common.write_json(args.out, "verdicts.json",
                          {"schema": "formbench.study/2", "plan": os.path.relpath(args.plan, os.path.dirname(args.out)),
                           "plan_digest": digest, "claims_digest": claims_sha, "cells": slim, "wall_s": round(elapsed, 1)})
