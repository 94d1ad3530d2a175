#!/usr/bin/python3
"""Bash completion test (CTest 'bash_completion'): the script the build generated with
`formbench completion bash` must be what the binary prints, pass `bash -n`, and offer exactly the
subcommands and flags that `formbench ... --help` shows, at every command path; it must complete
files and folders for arguments, the true costs `formbench trial --help` lists for --true-cost,
and in --set values the basis functions and method kinds it names (which names those are, against
the registries, is tests/cli/completion_script_test.cpp's check).

The help of each command path is parsed (CLI11's "Options:" and "Subcommands:" sections); the
completion is asked as bash asks it (COMP_WORDS, COMP_CWORD, then the function `complete -p`
names), in a bash without the bash-completion package.
Usage: completion_test.py --formbench BIN --completion SCRIPT
"""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, finish, run_ok, scratch_folder  # noqa: E402


def parse_help(text):
    """(flags, subcommands) of one CLI11 help page."""
    flags, subcommands, section = set(), [], None
    for line in text.splitlines():
        if re.match(r"^\S.*:$", line):
            section = line[:-1]
            continue
        m = re.match(r"^  (\S+)", line)
        if not m:
            continue
        if section == "Options":
            flags.update(f for f in m.group(1).split(",") if f.startswith("-"))
        elif section == "Subcommands":
            subcommands.append(m.group(1))
    return flags, subcommands


def command_paths(formbench):
    """Every command path with its help's flags and subcommands, walking the tree from the top."""
    found, todo = {}, [[]]
    while todo:
        path = todo.pop(0)
        proc = run_ok([formbench] + path + ["--help"])
        flags, subcommands = parse_help(proc.stdout)
        check(flags, f"no flags parsed from `formbench {' '.join(path)} --help`")
        found[" ".join(path)] = (flags, subcommands)
        todo.extend(path + [s] for s in subcommands)
    return found


def complete(script, words, cwd):
    """What the completion offers for the command line `words` (the last word is being typed)."""
    driver = (
        f'source "{script}"\n'
        'COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))\n'
        'COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}\n'
        'function_name=$(complete -p formbench | sed -E "s/.*-F ([^ ]+).*/\\1/")\n'
        '"$function_name" formbench "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD-1]}"\n'
        'printf "%s\\n" "${COMPREPLY[@]}"\n')
    proc = subprocess.run(["bash", "--norc", "--noprofile", "-c", driver, "bash"] + words,
                          capture_output=True, text=True, cwd=cwd)
    check(proc.returncode == 0 and not proc.stderr, f"completion of {words} failed: {proc.stderr}")
    return [line for line in proc.stdout.splitlines() if line]


def script_words(script, variable):
    """The words of one of the script's name lists, as bash reads them."""
    proc = subprocess.run(["bash", "--norc", "--noprofile", "-c", f'source "{script}"; echo "${variable}"'],
                          capture_output=True, text=True)
    check(proc.returncode == 0 and not proc.stderr, f"sourcing the script failed: {proc.stderr}")
    words = proc.stdout.split()
    check(words, f"the script's {variable} is empty")
    return words


def main():
    args = arguments("--formbench", "--completion")

    with open(args.completion) as f:
        check(f.read() == run_ok([args.formbench, "completion", "bash"]).stdout,
              f"{args.completion} is not what `formbench completion bash` prints: rebuild")
    syntax = subprocess.run(["bash", "-n", args.completion], capture_output=True, text=True)
    check(syntax.returncode == 0, f"bash -n {args.completion}: {syntax.stderr}")

    # The true costs --true-cost takes, as the help lists them (from the registry).
    listed = re.search(r"observes: ([a-z_]+(?:, [a-z_]+)*)", run_ok([args.formbench, "trial", "--help"]).stdout)
    check(listed, "`formbench trial --help` lists no true costs")
    true_costs = set(listed.group(1).split(", ")) if listed else set()
    basis = script_words(args.completion, "_formbench_basis_functions")
    kinds = script_words(args.completion, "_formbench_method_kinds")

    paths = command_paths(args.formbench)
    check(len(paths) >= 10, f"only {len(paths)} command paths found: {sorted(paths)}")
    with scratch_folder("formbench-completion-", keep=False) as tmp:
        for path, (flags, subcommands) in sorted(paths.items()):
            words = ["formbench"] + path.split()
            offered = set(complete(args.completion, words + ["-"], tmp))
            check(offered == flags, f"`formbench {path} -<TAB>` offers {sorted(offered)}, help shows {sorted(flags)}")
            if subcommands:
                offered = complete(args.completion, words + [""], tmp)
                check(sorted(offered) == sorted(subcommands),
                      f"`formbench {path} <TAB>` offers {offered}, help shows {subcommands}")
        print(f"{len(paths)} command paths checked against their --help")

        # Arguments: files and folders where the CLI takes them.
        os.makedirs(os.path.join(tmp, "out-a"))
        for name in ("exp.yaml", "trace.csv"):
            open(os.path.join(tmp, name), "w").close()
        expectations = [
            (["run", ""], {"exp.yaml", "out-a"}),                  # YAML files and folders to descend into
            (["env", "validate", "e"], {"exp.yaml"}),
            (["trial", "--env", ""], {"exp.yaml", "out-a"}),
            (["trial", "--trace", "t"], {"trace.csv"}),
            (["tables", ""], {"out-a"}),
            (["merge", "o"], {"out-a"}),
            (["run", "exp.yaml", "--out", ""], {"out-a"}),
            (["compare", ""], {"exp.yaml", "out-a", "trace.csv"}),
            (["claims", ""], {"exp.yaml", "out-a", "trace.csv"}),
            (["claims", "out-a", "e"], {"exp.yaml"}),
            (["trial", "--true-cost", ""], true_costs),
            # --set: basis functions inside planner.basis[...], method kinds after kind=
            (["trial", "--set", "planner.basis[p"], {f"planner.basis[{b}]" for b in basis if b.startswith("p")}),
            (["run", "x.yaml", "--set", "methods.FP.planner.basis["], {f"methods.FP.planner.basis[{b}]" for b in basis}),
            (["trial", "--set", "kind", "="], set(kinds)),
            (["run", "--set", "methods.FS.kind", "=", kinds[0][:1]], {k for k in kinds if k.startswith(kinds[0][:1])}),
            (["trial", "--set", "planner.adam.iterations", "=", ""], set()),  # a number
            (["run", "exp.yaml", "--jobs", ""], set()),            # a number: nothing to offer
            (["run", "exp.yaml", "--q"], {"--quiet"}),
            # bash splits `--out=` and `--out=o` at '=' (COMP_WORDBREAKS) into --out, =, o
            (["run", "--out", "="], {"out-a"}),
            (["run", "--out", "=", "o"], {"out-a"}),
        ]
        for words, expected in expectations:
            offered = set(complete(args.completion, ["formbench"] + words, tmp))
            check(offered == expected, f"`formbench {' '.join(words)}<TAB>` offers {sorted(offered)}, want {sorted(expected)}")


if __name__ == "__main__":
    main()
    finish()
