#!/usr/bin/python3
"""Build stamp test (CTest 'build_stamp'): the commit in --version and manifests is read at build
time (cmake/BuildStamp.cmake), not when CMake configures.

Part 1, the mechanism: a scratch git repository holding a small project that stamps itself with
cmake/BuildStamp.cmake exactly as lib/experiment does (formbench_add_build_stamp), built with the
generator of the real build. Across commits, edits and rebuilds, its binary must name HEAD, with
"-dirty" while a tracked file differs, without re-running CMake's configure step, recompiling
only the stamp when the commit moved and nothing at all when it did not; "unknown" outside git.
The stamp's code digest stays across a commit that changes no build file and moves with one
that does, and with other compiler flags at the same commit (the run cache keys on it).
Part 2, the wiring of the real build: `formbench --version` and the manifest of a run name the
version and commit of the stamp source this build generated.
(build_stamp_clone, opt-in, does part 1 on a clone of formbench itself: a full build.)
Usage: build_stamp_test.py --build BUILD --source REPO --formbench BIN --generator GEN [--keep]
"""

import json
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, finish, run_ok, scratch_folder  # noqa: E402

PROBE_CMAKE = """cmake_minimum_required(VERSION 3.20)
project(stamp_probe VERSION 9.8.7 LANGUAGES CXX)
include({source}/cmake/BuildStamp.cmake)
add_executable(probe main.cpp)
target_include_directories(probe PRIVATE include)
formbench_add_build_stamp(probe)
"""
PROBE_MAIN = """#include <iostream>
#include "formbench/experiment/output_folder.hpp"
int main() { std::cout << formbench::formbench_version() << " (" << formbench::formbench_git_commit() << ")\\n"; }
"""
# The two declarations the stamp defines (lib/experiment's output_folder.hpp declares them).
PROBE_HEADER = """#pragma once
#include <string>
namespace formbench {
std::string formbench_version();
std::string formbench_git_commit();
std::string formbench_code_digest();
}  // namespace formbench
"""


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def git(repo, *args):
    return run_ok(["git", "-C", repo, "-c", "user.name=stamp test", "-c", "user.email=stamp@test.invalid"]
               + list(args)).stdout.strip()


class Probe:
    def __init__(self, repo, generator):
        self.repo, self.build = repo, os.path.join(repo, "build")
        self.binary = os.path.join(self.build, "probe")
        self.stamp = os.path.join(self.build, "generated", "build_stamp.cpp")
        run_ok(["cmake", "-S", repo, "-B", self.build, "-G", generator])

    def rebuild(self, what):
        """Builds; returns (what the probe prints, the C++ objects compiled, whether CMake re-ran)."""
        out = run_ok(["cmake", "--build", self.build]).stdout
        compiled = [line for line in out.splitlines() if "Building CXX object" in line]
        reconfigured = "Configuring done" in out or "Re-running CMake" in out
        printed = run_ok([self.binary]).stdout.strip()
        print(f"    {what}: {printed!r}, compiled {len(compiled)}, reconfigured {reconfigured}", flush=True)
        return printed, compiled, reconfigured

    def code_digest(self):
        """formbench_code_digest() as the stamp source defines it."""
        with open(self.stamp) as f:
            found = re.search(r'formbench_code_digest\(\) \{ return "([^"]*)"', f.read())
        return found.group(1) if found else None

    def mtimes(self):
        return os.stat(self.stamp).st_mtime_ns, os.stat(self.binary).st_mtime_ns


def check_mechanism(source, generator, tmp):
    repo = os.path.join(tmp, "repo")
    write(os.path.join(repo, "CMakeLists.txt"), PROBE_CMAKE.format(source=source))
    write(os.path.join(repo, "main.cpp"), PROBE_MAIN)
    write(os.path.join(repo, "include", "formbench", "experiment", "output_folder.hpp"), PROBE_HEADER)
    write(os.path.join(repo, "notes.txt"), "first\n")
    write(os.path.join(repo, ".gitignore"), "/build/\n/export/\n")
    run_ok(["git", "init", "-q", repo])
    git(repo, "add", "-A")
    git(repo, "commit", "-q", "-m", "first")
    head_a = git(repo, "rev-parse", "--short=12", "HEAD")

    probe = Probe(repo, generator)
    printed, _, _ = probe.rebuild("first build")
    check(printed == f"9.8.7 ({head_a})", f"first build prints {printed!r}, want 9.8.7 ({head_a})")
    digest_a = probe.code_digest()
    check(digest_a is not None and re.fullmatch(r"[0-9a-f]{16}", digest_a),
          f"the stamp's code digest is {digest_a!r}, want 16 hex digits")

    before = probe.mtimes()
    printed, compiled, reconfigured = probe.rebuild("rebuild, nothing changed")
    check(printed == f"9.8.7 ({head_a})", f"rebuild prints {printed!r}")
    check(not compiled and probe.mtimes() == before,
          f"a rebuild at the same commit rewrote the stamp or recompiled: {compiled}")

    write(os.path.join(repo, "notes.txt"), "edited\n")
    printed, compiled, reconfigured = probe.rebuild("tracked file edited")
    check(printed == f"9.8.7 ({head_a}-dirty)", f"with an edited tracked file it prints {printed!r}")
    check(len(compiled) == 1 and "build_stamp" in compiled[0], f"dirty rebuild compiled {compiled}")
    check(not reconfigured, "the dirty rebuild re-ran CMake's configure step")

    git(repo, "checkout", "--", "notes.txt")
    write(os.path.join(repo, "untracked.txt"), "not in git\n")
    printed, _, _ = probe.rebuild("edit reverted, untracked file added")
    check(printed == f"9.8.7 ({head_a})", f"clean again (untracked files do not count) it prints {printed!r}")

    write(os.path.join(repo, "notes.txt"), "second\n")
    git(repo, "commit", "-q", "-am", "second")
    head_b = git(repo, "rev-parse", "--short=12", "HEAD")
    check(head_b != head_a, "the second commit has the first's hash?")
    printed, compiled, reconfigured = probe.rebuild("after a new commit")
    check(printed == f"9.8.7 ({head_b})", f"after a new commit it prints {printed!r}, want 9.8.7 ({head_b})")
    check(len(compiled) == 1 and "build_stamp" in compiled[0], f"the rebuild after a commit compiled {compiled}")
    check(not reconfigured, "the rebuild after a commit re-ran CMake's configure step")
    check(probe.code_digest() == digest_a,
          f"a commit of notes.txt alone moved the code digest: {digest_a} -> {probe.code_digest()}")

    # A commit that changes the build (here CMakeLists.txt) moves the code digest.
    with open(os.path.join(repo, "CMakeLists.txt"), "a") as f:
        f.write("# a change to the build\n")
    git(repo, "commit", "-q", "-am", "third")
    probe.rebuild("after a commit of CMakeLists.txt")
    digest_c = probe.code_digest()
    check(digest_c not in (None, digest_a),
          f"a commit of CMakeLists.txt kept the code digest {digest_a}")

    # Other compiler flags at the same commit move it too (the compiler and its version enter
    # the same way): the numbers a binary computes depend on them.
    run_ok(["cmake", "-S", repo, "-B", probe.build, "-DCMAKE_CXX_FLAGS=-DSTAMP_PROBE_FLAG"])
    probe.rebuild("same commit, other CMAKE_CXX_FLAGS")
    check(probe.code_digest() not in (None, digest_c),
          f"a change of CMAKE_CXX_FLAGS kept the code digest {digest_c}")
    run_ok(["cmake", "-S", repo, "-B", probe.build, "-DCMAKE_CXX_FLAGS="])
    probe.rebuild("flags back")
    check(probe.code_digest() == digest_c,
          f"the same commit and flags gave another code digest: {digest_c} -> {probe.code_digest()}")

    # The same sources without their .git, inside another repository (this one): not its commit.
    export = os.path.join(repo, "export")
    os.makedirs(export)
    for name in ("CMakeLists.txt", "main.cpp", "include"):
        src = os.path.join(repo, name)
        (shutil.copytree if os.path.isdir(src) else shutil.copy)(src, os.path.join(export, name))
    exported = Probe(export, generator)
    printed, _, _ = exported.rebuild("copy without .git")
    check(printed == "9.8.7 (unknown)", f"a copy outside git prints {printed!r}")
    check(exported.code_digest() == "", f"a copy outside git has the code digest {exported.code_digest()!r}")


def check_real_build(build, source, formbench, tmp):
    with open(os.path.join(build, "generated", "build_stamp.cpp")) as f:
        stamp = f.read()
    version = re.search(r'formbench_version\(\) \{ return "([^"]*)"', stamp)
    commit = re.search(r'formbench_git_commit\(\) \{ return "([^"]*)"', stamp)
    if not check(version and commit, f"no version or commit in the generated stamp:\n{stamp}"):
        return
    version, commit = version.group(1), commit.group(1)
    check(re.fullmatch(r"[0-9a-f]{12}(-dirty)?|unknown", commit), f"odd commit {commit!r} in the stamp")
    said = run_ok([formbench, "--version"]).stdout.strip()
    check(said == f"{version} ({commit})", f"formbench --version says {said!r}, the stamp {version} ({commit})")
    out = os.path.join(tmp, "manifest-run")
    run_ok([formbench, "run", os.path.join(source, "configs", "smoke.yaml"), "--out", out, "--set", "steps=5",
         "--set", "trials=1", "--quiet"])
    with open(os.path.join(out, "manifest.json")) as f:
        tool = json.load(f)["tool"]
    check(tool == {"name": "formbench", "version": version, "commit": commit},
          f"manifest tool {tool}, the stamp {version} ({commit})")


def main():
    args = arguments("--build", "--source", "--formbench", "--generator", keep=True)
    with scratch_folder("formbench-stamp-", args.keep) as tmp:
        check_mechanism(args.source, args.generator, tmp)
        check_real_build(args.build, args.source, args.formbench, tmp)


if __name__ == "__main__":
    main()
    finish()
