#!/usr/bin/python3
"""Build stamp on formbench itself (CTest 'build_stamp_clone', opt-in: FORMBENCH_TEST_CLONE_BUILD).

Clones the checkout under test (its HEAD plus its uncommitted and untracked files, committed in the
clone) into --scratch, builds the `formbench` target there, then: --version and a run's manifest
name the clone's HEAD; after a new commit an incremental build recompiles only the stamp, without
re-running CMake's configure step, and --version and a new manifest name the new commit; after an
edit of a tracked file they say "<commit>-dirty".
Put --scratch inside the build folder (<checkout>/build/...): the clone and its build then sit like
the checkout and its build, so with ccache (CCACHE_BASEDIR above both) the first build mostly hits.
Usage: build_stamp_clone_test.py --build BUILD --source REPO --scratch DIR --generator GEN
                                 --launcher LAUNCHER --build-type TYPE [--keep]
"""

import json
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, finish, run_ok  # noqa: E402

GIT_ID = ["-c", "user.name=stamp test", "-c", "user.email=stamp@test.invalid"]


def git(repo, *args, **kwargs):
    return run_ok(["git", "-C", repo] + GIT_ID + list(args), **kwargs).stdout.strip()


def clone_working_tree(source, clone):
    """The source's HEAD, then its working tree on top as one commit (what is being tested)."""
    run_ok(["git", "clone", "-q", "--local", "--no-checkout", source, clone])
    git(clone, "checkout", "-q", "--detach", git(source, "rev-parse", "HEAD"))
    diff = run_ok(["git", "-C", source, "diff", "--binary", "HEAD"]).stdout
    if diff:
        run_ok(["git", "-C", clone, "apply", "--index", "-"], input=diff)
    for path in git(source, "ls-files", "--others", "--exclude-standard").splitlines():
        os.makedirs(os.path.dirname(os.path.join(clone, path)) or clone, exist_ok=True)
        shutil.copy2(os.path.join(source, path), os.path.join(clone, path))
    git(clone, "add", "-A")
    if git(clone, "status", "--porcelain"):
        git(clone, "commit", "-q", "-m", "working tree of the checkout under test")


class Clone:
    def __init__(self, path, args):
        self.path, self.build = path, os.path.join(path, "build")
        self.binary = os.path.join(self.build, "apps", "formbench", "formbench")
        self.runs = 0
        configure = ["cmake", "-S", path, "-B", self.build, "-G", args.generator,
                     f"-DCMAKE_BUILD_TYPE={args.build_type}", "-DFORMBENCH_TESTS=OFF"]
        if args.launcher:
            configure.append(f"-DCMAKE_CXX_COMPILER_LAUNCHER={args.launcher}")
        run_ok(configure)

    def rebuild(self):
        """Builds `formbench`; returns the C++ objects compiled and whether CMake re-configured."""
        out = run_ok(["cmake", "--build", self.build, "--target", "formbench", "-j", str(os.cpu_count() or 2)]).stdout
        compiled = [line for line in out.splitlines() if "Building CXX object" in line]
        return compiled, "Configuring done" in out or "Re-running CMake" in out

    def identity(self):
        """(what --version says, the manifest's tool commit of a fresh 5-step run)."""
        version = run_ok([self.binary, "--version"]).stdout.strip()
        self.runs += 1
        out = os.path.join(self.path, f"run-{self.runs}")
        run_ok([self.binary, "run", os.path.join(self.path, "configs", "smoke.yaml"), "--out", out,
             "--set", "steps=5", "--set", "trials=1", "--quiet"])
        with open(os.path.join(out, "manifest.json")) as f:
            commit = json.load(f)["tool"]["commit"]
        print(f"    --version: {version!r}, manifest commit: {commit!r}", flush=True)
        return version, commit


def main():
    args = arguments("--build", "--source", "--scratch", "--generator", "--build-type",
                     optional={"--launcher": ""}, keep=True)

    shutil.rmtree(args.scratch, ignore_errors=True)
    try:
        clone_working_tree(args.source, args.scratch)
        head_a = git(args.scratch, "rev-parse", "--short=12", "HEAD")
        clone = Clone(args.scratch, args)
        clone.rebuild()
        version, commit = clone.identity()
        check(version.endswith(f"({head_a})") and commit == head_a,
              f"first build: --version {version!r}, manifest {commit!r}, want {head_a}")

        with open(os.path.join(args.scratch, "README.md"), "a") as f:
            f.write("\nA line committed by build_stamp_clone.\n")
        git(args.scratch, "commit", "-q", "-am", "a new commit")
        head_b = git(args.scratch, "rev-parse", "--short=12", "HEAD")
        compiled, reconfigured = clone.rebuild()
        print(f"    after the commit the build compiled {compiled}", flush=True)
        check(len(compiled) == 1 and "build_stamp" in compiled[0],
              f"after a commit the incremental build compiled {compiled}, want the stamp only")
        check(not reconfigured, "after a commit the build re-ran CMake's configure step")
        version, commit = clone.identity()
        check(version.endswith(f"({head_b})") and commit == head_b,
              f"after a commit: --version {version!r}, manifest {commit!r}, want {head_b}")

        with open(os.path.join(args.scratch, "README.md"), "a") as f:
            f.write("An uncommitted line.\n")
        clone.rebuild()
        version, commit = clone.identity()
        check(version.endswith(f"({head_b}-dirty)") and commit == f"{head_b}-dirty",
              f"with an edit: --version {version!r}, manifest {commit!r}, want {head_b}-dirty")
    finally:
        if args.keep:
            print(f"kept {args.scratch}")
        else:
            shutil.rmtree(args.scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
    finish()
