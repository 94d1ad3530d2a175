#!/usr/bin/python3
"""Tutorial test (CTest 'tutorial'): every ```bash block of docs/tutorial.md, in order, in one
bash (set -euo pipefail) in an empty folder, with the build installed into a scratch prefix
(`cmake --install`) and only that formbench on PATH, as a reader who installed it would run them.

Beyond the exit code, every file a block names with --out, --trace or -o must exist afterwards
(a command that did nothing would not leave it).
Usage: tutorial_test.py --build BUILD --source REPO [--keep]
"""

import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, env_without_formbench, finish, install_into, run, scratch_folder  # noqa: E402

MIN_BLOCKS = 10  # the tutorial has more; fewer means the fences were broken


def bash_blocks(markdown):
    """[(line number of the opening fence, code)] of every ```bash block."""
    blocks, current, start = [], None, 0
    for number, line in enumerate(markdown.splitlines(), 1):
        if current is None and line.strip() == "```bash":
            current, start = [], number
        elif current is not None and line.strip() == "```":
            blocks.append((start, "\n".join(current)))
            current = None
        elif current is not None:
            current.append(line)
    check(current is None, f"docs/tutorial.md: the ```bash block at line {start} is never closed")
    return blocks


def main():
    args = arguments("--build", "--source", keep=True)

    with open(os.path.join(args.source, "docs", "tutorial.md")) as f:
        blocks = bash_blocks(f.read())
    check(len(blocks) >= MIN_BLOCKS, f"only {len(blocks)} bash blocks in docs/tutorial.md")

    with scratch_folder("formbench-tutorial-", args.keep) as tmp:
        prefix = os.path.join(tmp, "prefix")
        work = os.path.join(tmp, "work")
        os.makedirs(work)
        if install_into(args.build, prefix).returncode != 0:
            return
        script = ["set -euo pipefail"]
        for line, code in blocks:
            script.append(f'echo "### docs/tutorial.md:{line}" >&2')
            script.append(code)
        env = env_without_formbench([os.path.join(prefix, "bin")])
        env["MPLBACKEND"] = "Agg"
        proc = run(["bash", "--norc", "--noprofile", "-c", "\n".join(script)], cwd=work, env=env)
        print(proc.stdout[-4000:], end="")
        print(proc.stderr[-4000:], end="")
        if not check(proc.returncode == 0, f"the tutorial stopped with exit code {proc.returncode} "
                     "(the last '### docs/tutorial.md:LINE' above is the block that failed)"):
            return
        check(proc.stderr.count("### docs/tutorial.md:") == len(blocks), "not every block ran")
        outputs = set()
        for _, code in blocks:
            outputs.update(re.findall(r"(?:--out|--trace|-o) (\S+)", code))
        check(len(outputs) >= 8, f"the tutorial names only {sorted(outputs)} as outputs")
        for out in sorted(outputs):
            check(os.path.exists(os.path.join(work, out)), f"the tutorial's {out} was not written")
        print(f"{len(blocks)} blocks ran; outputs present: {', '.join(sorted(outputs))}")


if __name__ == "__main__":
    main()
    finish()
