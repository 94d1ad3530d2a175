#!/usr/bin/python3
"""Install test (CTest 'install_prefix'): `cmake --install BUILD --prefix P` into a scratch prefix,
then use the installed tree from another folder with no formbench on PATH, as a user would.

Checks that every file of configs/ and environments/ is installed under P/share/formbench (so
claims files and new scenes ship without a rule each), the scripts executable and their module
plot_common.py not, the man page and share/doc's copyright and changelog, that the shipped paper config runs from
there (its ../environments paths resolve) and `formbench claims` finds the installed claims file,
that the installed sweep.sh and slurm/submit.sh find
P/bin/formbench and write into the working directory, and that an installed plot script runs.
Usage: install_test.py --build BUILD --source REPO --version X.Y.Z [--keep]
"""

import csv
import os
import stat
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, check_png, env_without_formbench, finish, install_into, run, run_ok, scratch_folder  # noqa: E402

SCRIPTS = ["plot_costs.py", "plot_tables.py", "plot_trajectories.py", "plot_sweep.py", "sweep.sh",
           "slurm/submit.sh", "slurm/formbench-array.sbatch", "slurm/formbench-merge.sbatch"]


def files_under(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_layout(source, prefix):
    share = os.path.join(prefix, "share", "formbench")
    binary = os.path.join(prefix, "bin", "formbench")
    check(os.access(binary, os.X_OK), f"no executable {binary}")
    for folder in ("configs", "environments"):
        shipped = files_under(os.path.join(source, folder))
        installed = files_under(os.path.join(share, folder))
        check(shipped and shipped == installed,
              f"{folder}/: installed {installed} differs from the source's {shipped}")
    for script in SCRIPTS:
        path = os.path.join(share, "scripts", script)
        check(os.path.isfile(path) and os.stat(path).st_mode & stat.S_IXUSR,
              f"script {script} not installed executable at {path}")
    completion = os.path.join(prefix, "share", "bash-completion", "completions", "formbench")
    expected = run_ok([binary, "completion", "bash"]).stdout  # what the build generated it from
    check(expected.startswith("# bash completion for formbench") and os.path.isfile(completion)
          and open(completion).read() == expected,
          f"bash completion not installed as {completion}, or not what `formbench completion bash` prints")
    module = os.path.join(share, "scripts", "plot_common.py")  # imported by the scripts, never run
    check(os.path.isfile(module) and not os.stat(module).st_mode & 0o111,
          f"plot_common.py not installed, or installed executable, at {module}")
    for doc in ("README.md", "tutorial.md", "copyright", "changelog.gz"):
        check(os.path.isfile(os.path.join(prefix, "share", "doc", "formbench", doc)), f"doc {doc} not installed")
    check(os.path.isfile(os.path.join(prefix, "share", "man", "man1", "formbench.1.gz")), "man page not installed")
    return binary, share


def main():
    args = arguments("--build", "--source", "--version", keep=True)

    with scratch_folder("formbench-install-", args.keep) as tmp:
        prefix = os.path.join(tmp, "prefix")
        elsewhere = os.path.join(tmp, "elsewhere")  # the user's folder: not the checkout, not P
        os.makedirs(elsewhere)
        if install_into(args.build, prefix).returncode != 0:
            return
        binary, share = check_layout(args.source, prefix)
        env = env_without_formbench()

        version = run_ok([binary, "--version"], cwd=elsewhere, env=env)
        check(version.stdout.startswith(f"{args.version} ("), f"--version says '{version.stdout.strip()}'")
        run_ok([binary, "env", "validate"] + [os.path.join(share, "environments", f"env{i}.yaml") for i in range(1, 5)],
            cwd=elsewhere, env=env)

        # The shipped paper config from the installed share/ (cut to 20 steps and one trial).
        proc = run_ok([binary, "run", os.path.join(share, "configs", "paper.yaml"), "--out", "paper",
                    "--set", "steps=20", "--set", "trials=1", "--jobs", "2", "--quiet"], cwd=elsewhere, env=env)
        tables = os.path.join(elsewhere, "paper", "tables.csv")
        if proc.returncode == 0 and check(os.path.isfile(tables), "paper run wrote no tables.csv"):
            rows = read_table(tables)
            check({r["environment"] for r in rows} >= {"env1", "env2", "env3", "env4"},
                  "paper tables lack one of env1..env4")
            check({r["method"] for r in rows} >= {"FP-AW", "FP", "FS", "AF"}, "paper tables lack a method")
            # `formbench claims` without a claims file checks the installed configs/claims/paper.yaml
            # (found next to P/bin, not in the source tree); 1 = a required claim fails, fine here.
            proc = run([binary, "claims", "paper"], cwd=elsewhere, env=env)
            installed_claims = os.path.join(share, "configs", "claims", "paper.yaml")
            check(proc.returncode in (0, 1), f"claims exited {proc.returncode}: {proc.stderr}")
            check(f"claims of {installed_claims} on paper" in proc.stdout,
                  f"claims did not use the installed {installed_claims}: {proc.stdout[:300]!r}")
            check(os.path.isfile(os.path.join(elsewhere, "paper", "claims.json")), "claims wrote no claims.json")

        # The installed sweep.sh: default config (smoke.yaml of share/), binary found beside it,
        # results in the working directory.
        proc = run_ok([os.path.join(share, "scripts", "sweep.sh"), "-k", "trials", "-j", "2", "1", "2",
                    "--", "--set", "steps=20"], cwd=elsewhere, env=env)
        for value in (1, 2):
            check(os.path.isfile(os.path.join(elsewhere, "results", "sweep", f"trials={value}", "tables.csv")),
                  f"sweep.sh wrote no results/sweep/trials={value}/tables.csv in the working directory")
        check("trials=1" in proc.stdout and "trials=2" in proc.stdout, f"sweep.sh summary: {proc.stdout!r}")
        check(not os.path.exists(os.path.join(share, "results")), "something wrote into share/formbench/results")

        # An installed plot script on those tables.
        run_ok([os.path.join(share, "scripts", "plot_tables.py"), tables, "--out", "tables.png"], cwd=elsewhere, env=env)
        check_png(os.path.join(elsewhere, "tables.png"), "installed plot_tables.py")

        check_slurm(share, binary, elsewhere, env)


def check_slurm(share, binary, elsewhere, env):
    """The installed submit.sh with a recording stand-in for sbatch: it must hand the jobs the
    installed binary; then the array and merge scripts run as Slurm would start them."""
    fake = os.path.join(elsewhere, "fake-bin")
    os.makedirs(fake)
    log = os.path.join(elsewhere, "sbatch.log")
    with open(os.path.join(fake, "sbatch"), "w") as f:
        f.write(f'#!/bin/bash\nprintf "%s\\n" "$@" >> {log}\necho 4242\n')
    os.chmod(os.path.join(fake, "sbatch"), 0o755)
    slurm = os.path.join(share, "scripts", "slurm")
    proc = run_ok([os.path.join(slurm, "submit.sh"), os.path.join(share, "configs", "smoke.yaml"), "cluster", "1",
                "--set", "steps=20"], cwd=elsewhere, env=env_without_formbench([fake]))
    if proc.returncode != 0:
        return
    args = open(log).read().splitlines()
    check(f"--export=ALL,FORMBENCH_BIN={os.path.realpath(binary)}" in args,
          f"submit.sh did not hand the jobs the installed binary: {args}")
    check(os.path.join(slurm, "formbench-array.sbatch") in args, f"submit.sh queued no installed array script: {args}")
    job_env = dict(env, FORMBENCH_BIN=os.path.realpath(binary), SLURM_ARRAY_TASK_ID="0", SLURM_CPUS_PER_TASK="2")
    run_ok([os.path.join(slurm, "formbench-array.sbatch"), os.path.join(share, "configs", "smoke.yaml"),
         "cluster", "1", "--set", "steps=20"], cwd=elsewhere, env=job_env)
    run_ok([os.path.join(slurm, "formbench-merge.sbatch"), "cluster", "1"], cwd=elsewhere, env=job_env)
    check(os.path.isfile(os.path.join(elsewhere, "cluster", "tables.csv")), "installed Slurm scripts wrote no merged tables")


if __name__ == "__main__":
    main()
    finish()
