"""Helpers shared by the Python tests (tests/ci, tests/install, tests/report, tests/scripts): checks
that collect failures, commands that log their time and exit code, the tests' command lines, scratch
folders, an install of the build into a scratch prefix, and a PNG check.

A test puts this folder on sys.path and imports what it uses:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    from test_common import check, exit_code, run  # noqa: E402
"""

import argparse
import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
import time

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

failures = []


def check(condition, message):
    """A failure when `condition` is false (printed at once, counted at the end); returns it."""
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}", flush=True)
    return condition


def fail(message):
    """A failure (printed at once, counted at the end)."""
    check(False, message)


def run(cmd, **kwargs):
    """Runs cmd and prints its time and exit code; the exit code is the caller's to check."""
    started = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    print(f"[{time.monotonic() - started:6.2f} s, rc {proc.returncode}] {' '.join(str(c) for c in cmd)}", flush=True)
    return proc


def run_ok(cmd, **kwargs):
    """run(), with a non-zero exit a failure (stdout and stderr are printed then)."""
    proc = run(cmd, **kwargs)
    if not check(proc.returncode == 0, f"exit {proc.returncode}: {' '.join(str(c) for c in cmd)}"):
        print(f"--- stdout\n{proc.stdout}--- stderr\n{proc.stderr}---", flush=True)
    return proc


def arguments(*required, optional=None, keep=False, description=None):
    """The test's command line: every flag of `required` is required; `optional` maps a flag to its
    default; `keep` adds --keep (keep the scratch folder)."""
    ap = argparse.ArgumentParser(description=description)
    for flag in required:
        ap.add_argument(flag, required=True)
    for flag, default in (optional or {}).items():
        ap.add_argument(flag, default=default)
    if keep:
        ap.add_argument("--keep", action="store_true", help="keep the scratch folder")
    return ap.parse_args()


def install_into(build_dir, prefix):
    """`cmake --install build --prefix prefix`, the rule a user runs; returns the process."""
    return run_ok(["cmake", "--install", build_dir, "--prefix", prefix])


def env_without_formbench(extra_path=()):
    """The environment with no formbench on PATH and no FORMBENCH_* variables, so that a script
    under test can only find the binary the way it documents; extra_path goes in front."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FORMBENCH_")}
    dirs = [d for d in env.get("PATH", "/usr/bin:/bin").split(os.pathsep)
            if d and not os.path.exists(os.path.join(d, "formbench"))]
    env["PATH"] = os.pathsep.join(list(extra_path) + dirs)
    return env


def check_png(path, what):
    if not check(os.path.isfile(path), f"{what}: no output file {path}"):
        return
    with open(path, "rb") as f:
        head = f.read(8)
    size = os.path.getsize(path)
    check(head == PNG_SIGNATURE and size > 10 * 1024, f"{what}: {path} is not a real PNG ({size} bytes)")


@contextlib.contextmanager
def scratch_folder(prefix, keep):
    """A temporary folder for one test, removed afterwards unless `keep` (then its path is printed)."""
    tmp = tempfile.mkdtemp(prefix=prefix)
    try:
        yield tmp
    finally:
        if keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def remove_unless_failed(work, keep):
    """Remove a test's folder `work` unless `keep` or a check failed (then say where it is)."""
    if failures or keep:
        print(f"inputs and outputs kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)


def exit_code(passed_message="all checks passed"):
    """Report the failures so far; 1 if there were any, else print `passed_message` and 0."""
    if failures:
        print(f"{len(failures)} check(s) failed", flush=True)
        return 1
    print(passed_message, flush=True)
    return 0


def finish():
    """Exit with exit_code()."""
    sys.exit(exit_code())
