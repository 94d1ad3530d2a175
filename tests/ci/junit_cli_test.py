#!/usr/bin/python3
"""JUnit reports of the real CLI (CTest 'junit_reports'): `formbench compare --junit` and
`formbench claims --junit` on a small smoke folder, each document validated with
`xmllint --schema tests/ci/junit.xsd` (Debian's libxml2-utils; missing, the test fails) and read
back with Python's XML parser:

- compare: one case per row of the two tables.csv; a baseline with one relative cost changed and
  one row removed gives exactly those two failures, naming the row, both values, the tolerance;
- claims: one case per claim, named "ID: TEXT" with the text read back exactly (markup
  characters, quotes, tabs, non-ASCII; a control character XML cannot carry comes back as
  U+FFFD), a failure for the claim that fails with its value, interval and threshold as in
  claims.json;
- the schema refuses documents that break it (else the validation above proves nothing);
- an unwritable --junit path exits 4 and a bad input exits 2, neither leaving a file;
- the GitLab job and the GitHub workflow of docs/ci.md: their formbench lines (not the package
  install) run in a scratch repository as those CI systems would run them, once with a baseline
  that matches (the job passes, both reports without failures) and once with one that does not
  (the job fails, and the claims report is still written).
Usage: junit_cli_test.py --formbench BIN --source REPO --schema XSD [--keep]
"""

import csv
import json
import os
import re
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, exit_code, remove_unless_failed, run  # noqa: E402



def validate(xmllint, schema, document):
    """xmllint's verdict on `document` against the schema: (valid, its messages)."""
    proc = run([xmllint, "--noout", "--schema", schema, document])
    return proc.returncode == 0, proc.stderr.strip()


def cases_of(path):
    """(root, [(classname, name, failure element or None)]) of a JUnit file."""
    root = ET.parse(path).getroot()
    cases = [(c.get("classname"), c.get("name"), c.find("failure")) for c in root.iter("testcase")]
    return root, cases


def check_counts(root, cases, what):
    """The counts of <testsuites> and <testsuite> agree with the cases (XSD 1.0 cannot say so)."""
    failing = sum(1 for _, _, f in cases if f is not None)
    for element in [root] + root.findall("testsuite"):
        check(element.get("tests") == str(len(cases)) and element.get("failures") == str(failing),
              f"{what}: <{element.tag}> says tests={element.get('tests')} failures={element.get('failures')}, "
              f"the file holds {len(cases)} cases, {failing} failing")


def table_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_schema_refuses(xmllint, schema, work):
    """Documents breaking the subset must fail validation; a valid one must pass."""
    head = '<?xml version="1.0" encoding="UTF-8"?>\n'
    suite = '<testsuites><testsuite name="s" tests="1">{}</testsuite></testsuites>'
    documents = {
        "valid": (True, suite.format('<testcase name="c" classname="k" time="0.5"><failure message="m" type="t">'
                                     'text</failure><system-out>o</system-out></testcase>')),
        "bare testsuite root": (True, '<testsuite name="s" tests="1"><testcase name="c"/></testsuite>'),
        "case without a name": (False, suite.format('<testcase classname="k"/>')),
        "suite without tests": (False, '<testsuites><testsuite name="s"><testcase name="c"/></testsuite></testsuites>'),
        "count not a number": (False, '<testsuites><testsuite name="s" tests="one"/></testsuites>'),
        "negative time": (False, suite.format('<testcase name="c" time="-1"/>')),
        "failure outside a case": (False, suite.format('<failure message="m"/>')),
        "two outcomes in a case": (False, suite.format('<testcase name="c"><failure/><error/></testcase>')),
        "unknown element": (False, suite.format('<testcase name="c"><flaky/></testcase>')),
        "unknown root": (False, '<results><testsuite name="s" tests="0"/></results>'),
    }
    for label, (valid, body) in documents.items():
        path = os.path.join(work, "schema-" + re.sub(r"\W+", "-", label) + ".xml")
        with open(path, "w") as f:
            f.write(head + body)
        ok, messages = validate(xmllint, schema, path)
        check(ok == valid, f"schema: the '{label}' document is {'valid' if ok else 'invalid'}, expected "
              f"{'valid' if valid else 'invalid'} ({messages})")


def check_compare(formbench, xmllint, schema, folder, work):
    rows = table_rows(os.path.join(folder, "tables.csv"))
    row_names = [f"{r['true_cost']},{r['environment']},{r['method']}" for r in rows]

    same = os.path.join(work, "compare-same.xml")
    proc = run([formbench, "compare", folder, folder, "--junit", same])
    check(proc.returncode == 0, f"compare of a folder with itself exited {proc.returncode}: {proc.stderr}")
    ok, messages = validate(xmllint, schema, same)
    if check(ok, f"{same} is not valid JUnit: {messages}"):
        root, cases = cases_of(same)
        check([n for _, n, _ in cases] == row_names, "compare: the cases are not the rows of tables.csv in order")
        check({k for k, _, _ in cases} == {"formbench.compare"}, "compare: classname is not formbench.compare")
        check(all(f is None for _, _, f in cases), "compare of a folder with itself has a failing case")
        check_counts(root, cases, "compare (same)")

    # A baseline with one relative cost doubled and another row removed.
    baseline = os.path.join(work, "baseline")
    os.makedirs(baseline)
    changed = next(r for r in rows if r["environment"] != "TOTAL" and r["relative"] and float(r["relative"]) > 0)
    removed = rows[-1]
    old_relative = changed["relative"]
    with open(os.path.join(baseline, "tables.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            if r is removed:
                continue
            writer.writerow(dict(r, relative=repr(2 * float(r["relative"]))) if r is changed else r)
    moved = os.path.join(work, "compare-moved.xml")
    proc = run([formbench, "compare", folder, baseline, "--tolerance", "0.05", "--junit", moved])
    check(proc.returncode == 1, f"compare with a changed baseline exited {proc.returncode}: {proc.stderr}")
    ok, messages = validate(xmllint, schema, moved)
    if not check(ok, f"{moved} is not valid JUnit: {messages}"):
        return
    root, cases = cases_of(moved)
    check_counts(root, cases, "compare (moved)")
    check(len(cases) == len(rows), f"compare: {len(cases)} cases for the {len(rows)} rows of either table")
    failed = {n: f for _, n, f in cases if f is not None}
    changed_name = f"{changed['true_cost']},{changed['environment']},{changed['method']}"
    removed_name = f"{removed['true_cost']},{removed['environment']},{removed['method']}"
    # Doubling a cell's relative cost moves that cell only: the baseline's totals are its own rows.
    check(set(failed) == {changed_name, removed_name},
          f"compare: failing cases {sorted(failed)}, expected {changed_name} and {removed_name}")
    printed = {line.split(": ")[0] for line in proc.stdout.splitlines() if ": " in line and "," in line}
    check(set(failed) == printed, f"compare: failing cases {sorted(failed)} but the text names {sorted(printed)}")
    if changed_name in failed:
        message = failed[changed_name].get("message")
        current_value = float(changed["relative"])
        expected = f"current {current_value:.9g}, baseline {2 * current_value:.9g}; tolerance 0.05"
        check(message.startswith(changed_name + ": ") and expected in message,
              f"compare: the failure of {changed_name} says {message!r}, expected it to name the row and "
              f"{expected!r} (tables.csv: {old_relative})")
        check(failed[changed_name].get("type") == "moved", "compare: a moved row's failure type is not 'moved'")
        check(message in (failed[changed_name].text or ""), "compare: the failure's text lacks its message")
    if removed_name in failed:
        message = failed[removed_name].get("message")
        check("missing in baseline" in message and "baseline n/a" in message,
              f"compare: the failure of the removed row says {message!r}")


# The claim's text as written in the YAML file (double-quoted, with YAML's escapes) and as it
# must come back from the JUnit file: \x01 is a character XML 1.0 cannot carry (U+FFFD instead).
CLAIM_TEXT_YAML = r"""FS <= AF & \"quoted\" 'single' ]]> caf\u00e9 \u20ac\tend\x01"""
CLAIM_TEXT = "FS <= AF & \"quoted\" 'single' ]]> caf\u00e9 \u20ac\tend\ufffd"


def check_claims(formbench, xmllint, schema, folder, work):
    claims_file = os.path.join(work, "claims.yaml")
    with open(claims_file, "w") as f:
        f.write("bootstrap: {resamples: 200, seed: 3}\n"
                "claims:\n"
                "  - id: holds\n"
                f'    text: "{CLAIM_TEXT_YAML}"\n'
                "    kind: ratio\n"
                "    parameters: {true_cost: protection, method: FS, reference: AF}\n"
                "    threshold: 1000\n"
                "    holds_if: at_most\n"
                "    required: true\n"
                "  - id: fails\n"
                "    text: \"FS's protection total is below a thousandth of AF's\"\n"
                "    kind: ratio\n"
                "    parameters: {true_cost: protection, method: FS, reference: AF}\n"
                "    threshold: 0.001\n"
                "    holds_if: below\n"
                "    required: false\n")
    report = os.path.join(work, "claims.xml")
    proc = run([formbench, "claims", folder, claims_file, "--junit", report])
    check(proc.returncode == 0, f"claims exited {proc.returncode} (the failing claim is not required): {proc.stderr}")
    check(f"wrote {report}" in proc.stdout, f"claims did not say it wrote {report}")
    ok, messages = validate(xmllint, schema, report)
    if not check(ok, f"{report} is not valid JUnit: {messages}"):
        return
    root, cases = cases_of(report)
    check_counts(root, cases, "claims")
    with open(os.path.join(folder, "claims.json")) as f:
        verdicts = json.load(f)["claims"]
    check([n for _, n, _ in cases] == [f"holds: {CLAIM_TEXT}", "fails: " + verdicts[1]["text"]],
          f"claims: case names {[n for _, n, _ in cases]!r}")
    check({k for k, _, _ in cases} == {"formbench.claims"}, "claims: classname is not formbench.claims")
    check(cases[0][2] is None, "claims: the claim that holds has a failure")
    failure = cases[1][2]
    if check(failure is not None, "claims: the claim that fails has no failure"):
        fails = verdicts[1]
        check(fails["verdict"] == "fails", "claims.json: the failing claim holds?")
        trial, env = fails["trial_level"], fails["environment_level"]
        expected = (f"claim fails fails: value {fails['value']:.9g}, 95% trial-level interval [{trial['low']:.9g}, "
                    f"{trial['high']:.9g}], 95% environment-level interval [{env['low']:.9g}, {env['high']:.9g}], "
                    "holds if < 0.001 (not required)")
        check(failure.get("message") == expected, f"claims: failure message {failure.get('message')!r}, "
              f"expected {expected!r}")
        check(failure.get("type") == "claim not required", f"claims: failure type {failure.get('type')!r}")


def check_errors(formbench, folder, work):
    unwritable = os.path.join(work, "no-such-folder", "report.xml")
    proc = run([formbench, "compare", folder, folder, "--junit", unwritable])
    check(proc.returncode == 4, f"compare --junit into a missing folder exited {proc.returncode}, expected 4")
    check(unwritable in proc.stderr, f"the error does not name {unwritable}: {proc.stderr!r}")
    report = os.path.join(work, "bad-input.xml")
    proc = run([formbench, "compare", os.path.join(work, "missing"), folder, "--junit", report])
    check(proc.returncode == 2, f"compare of a missing folder exited {proc.returncode}, expected 2")
    proc = run([formbench, "claims", os.path.join(work, "missing"), "--junit", report])
    check(proc.returncode == 2, f"claims of a missing folder exited {proc.returncode}, expected 2")
    check(not os.path.exists(report), "a refused input left a JUnit file")
    leftovers = [f for f in os.listdir(work) if "tmp" in f]
    check(not leftovers, f"temporary files left behind: {leftovers}")


def ci_samples(source):
    """(GitLab script lines, GitHub steps as (condition, run)) of docs/ci.md's two yaml blocks."""
    with open(os.path.join(source, "docs", "ci.md"), encoding="utf-8") as f:
        blocks = re.findall(r"^```yaml\n(.*?)^```$", f.read(), re.MULTILINE | re.DOTALL)
    if not check(len(blocks) == 2, f"docs/ci.md has {len(blocks)} yaml blocks, expected the GitLab job and "
                 "the GitHub workflow"):
        return None
    gitlab, github = (yaml.safe_load(b) for b in blocks)
    (job,) = gitlab.values()
    steps = [(step.get("if"), step["run"]) for job in github["jobs"].values() for step in job["steps"]
             if "run" in step]
    return job["script"], steps, job["artifacts"]["reports"]["junit"]


def run_gitlab(lines, cwd, env):
    """The job's script as GitLab's runner runs it: one shell, stopping at the first failing line."""
    return run(["bash", "-e", "-c", "\n".join(lines)], cwd=cwd, env=env).returncode


def run_github(steps, cwd, env):
    """The steps as Actions runs them: each in its own `bash -e`; one without a condition only
    while every step so far passed, one with `!cancelled()` always. Returns the exit codes."""
    codes, failed = [], False
    for condition, command in steps:
        if condition is None and failed:
            codes.append(None)
            continue
        check(condition in (None, "${{ !cancelled() }}"), f"docs/ci.md: a step's condition {condition!r}")
        code = run(["bash", "-e", "-c", command], cwd=cwd, env=env).returncode
        failed |= code != 0
        codes.append(code)
    return codes


def check_ci_samples(formbench, xmllint, schema, source, work):
    samples = ci_samples(source)
    if samples is None:
        return
    gitlab, github, gitlab_reports = samples
    installs = [line for line in gitlab if "apt-get" in line] + [r for _, r in github if "apt-get" in r]
    check(len(installs) == 2, f"docs/ci.md: expected one install line per sample, found {installs}")
    gitlab = [line for line in gitlab if "apt-get" not in line]
    github = [(c, r) for c, r in github if "apt-get" not in r]

    repo = os.path.join(work, "user-repo")
    os.makedirs(os.path.join(repo, "baseline"))
    methods = ", ".join(os.path.join(source, "configs", "methods", f"{m}.yaml") for m in ("fp-aw", "fp", "fs", "af"))
    with open(os.path.join(repo, "experiment.yaml"), "w") as f:
        f.write(f"name: ci-sample\nseed: 7\nsteps: 30\ntrials: 2\noutput: results/current\n"
                f"environments: [{os.path.join(source, 'environments', 'env1.yaml')}]\n"
                f"methods: [{methods}]\ntrue_costs: [protection, obstacle, violation]\n")
    with open(os.path.join(repo, "claims.yaml"), "w") as f:
        f.write("claims:\n  - id: ratio\n    text: FS's protection total is at most 1000 times AF's\n"
                "    kind: ratio\n    parameters: {true_cost: protection, method: FS, reference: AF}\n"
                "    threshold: 1000\n    holds_if: at_most\n    required: true\n")
    proc = run([formbench, "run", "experiment.yaml", "--out", "first", "--quiet"], cwd=repo)
    if not check(proc.returncode == 0, f"the sample experiment exited {proc.returncode}: {proc.stderr}"):
        return
    with open(os.path.join(repo, "first", "tables.csv")) as f:
        tables = f.read()
    env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(formbench)) + os.pathsep + os.environ["PATH"])
    reports = [os.path.join(repo, name) for name in gitlab_reports]

    def reset(baseline_tables):
        shutil.rmtree(os.path.join(repo, "results"), ignore_errors=True)
        for report in reports:
            if os.path.exists(report):
                os.remove(report)
        with open(os.path.join(repo, "baseline", "tables.csv"), "w") as f:
            f.write(baseline_tables)

    def failures_in(report):
        ok, messages = validate(xmllint, schema, report)
        if not check(ok, f"{report} (docs/ci.md sample) is not valid JUnit: {messages}"):
            return None
        return sum(1 for _, _, f in cases_of(report)[1] if f is not None)

    lines = tables.splitlines(keepends=True)
    fields = lines[1].split(",")
    fields[5] = repr(2 * float(fields[5]))  # the relative cost of the first cell, doubled
    moved = "".join([lines[0], ",".join(fields)] + lines[2:])
    for sample in ("GitLab", "GitHub"):
        for baseline, expect_failures in ((tables, 0), (moved, 1)):
            reset(baseline)
            if sample == "GitLab":
                passed = run_gitlab(gitlab, repo, env) == 0
            else:
                codes = run_github(github, repo, env)
                passed = all(code == 0 for code in codes)
            what = f"docs/ci.md's {sample} sample with a {'matching' if expect_failures == 0 else 'moved'} baseline"
            check(passed == (expect_failures == 0), f"{what}: the job {'passed' if passed else 'failed'}")
            found = [failures_in(r) if check(os.path.isfile(r), f"{what}: no {os.path.basename(r)}") else None
                     for r in reports]
            check(found == [expect_failures, 0], f"{what}: failing cases per report {found}, "
                  f"expected [{expect_failures}, 0] (compare, claims)")


def main():
    args = arguments("--formbench", "--source", "--schema", keep=True)

    xmllint = shutil.which("xmllint")
    if not xmllint:
        print("FAIL: xmllint not found: install Debian's libxml2-utils (scripts/setup.sh does)")
        return 1
    work = tempfile.mkdtemp(prefix="formbench-junit-")
    try:
        check_schema_refuses(xmllint, args.schema, work)
        folder = os.path.join(work, "smoke")
        proc = run([args.formbench, "run", os.path.join(args.source, "configs", "smoke.yaml"), "-q", "-j", "2",
                    "--set", "steps=30", "--out", folder])
        if not check(proc.returncode == 0, f"smoke run exited {proc.returncode}: {proc.stderr}"):
            return 1
        check_compare(args.formbench, xmllint, args.schema, folder, work)
        check_claims(args.formbench, xmllint, args.schema, folder, work)
        check_errors(args.formbench, folder, work)
        check_ci_samples(args.formbench, xmllint, args.schema, args.source, work)
    finally:
        remove_unless_failed(work, args.keep)
    return exit_code()


if __name__ == "__main__":
    sys.exit(main())
