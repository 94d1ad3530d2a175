#!/usr/bin/env python3
"""No code dispatches on a registered name outside its registry (CTest 'name_dispatch').

docs/architecture.md ("Registries") says a true cost, a method kind or a basis function is
dispatched on only by its registry entry, and the words that stand for a CostSelector or an
absent environment (ALL and TOTAL of tables.csv and claims files, all of run ids and records) are
read only by the serialisers. This test is the grep that backs it: no line of lib/ or apps/
compares a string with one of those names or words written as a literal, and none but the
serialisers' files (SERIALISERS) compares one with the words' constants (kEveryTrueCostWord,
kRunEveryTrueCostWord, kTotalEnvironmentWord). The names are the binary's own (`formbench
completion bash` lists its registries), so a new registry entry is checked without a line here.
The grep, by hand:

  names="$(formbench completion bash | sed -nE 's/^_formbench_(true_costs|method_kinds|basis_functions)="(.*)"$/\\2/p' | tr ' \\n' '||')ALL|TOTAL|all"
  grep -rnE "(==|!=) *\\"($names)\\"|\\"($names)\\" *(==|!=)" lib apps
  grep -rnE "(==|!=) *(kEveryTrueCostWord|kRunEveryTrueCostWord|kTotalEnvironmentWord)\\b|\\b(kEveryTrueCostWord|kRunEveryTrueCostWord|kTotalEnvironmentWord) *(==|!=)" lib apps
      # only in the SERIALISERS below

--self-test runs the search on planted comparisons in a scratch folder and checks that it finds
exactly those (so this test cannot pass by finding nothing).
Usage: name_dispatch_test.py --formbench BIN REPO_ROOT | --self-test
"""

import os
import re
import subprocess
import sys
import tempfile

FOLDERS = ("lib", "apps")
SUFFIXES = (".cpp", ".hpp", ".h")
# The words of the files for CostSelector::every() and an absent environment, and their constants.
TABLE_WORDS = ["ALL", "TOTAL", "all"]
WORD_CONSTANTS = ["kEveryTrueCostWord", "kRunEveryTrueCostWord", "kTotalEnvironmentWord"]
# The files that turn those words into types and back: the selector, and tables.csv's reader.
SERIALISERS = {os.path.join("lib", "experiment", "include", "formbench", "experiment", "cost_selector.hpp"),
               os.path.join("lib", "experiment", "src", "tables.cpp")}


def registered_names(formbench):
    script = subprocess.run([formbench, "completion", "bash"], capture_output=True, text=True, check=True).stdout
    names = []
    for variable in ("true_costs", "method_kinds", "basis_functions"):
        m = re.search(r'^_formbench_%s="(.*)"$' % variable, script, re.M)
        if not m or not m.group(1).split():
            sys.exit(f"FAIL: `formbench completion bash` has no _formbench_{variable} list")
        names += m.group(1).split()
    return names


def comparisons(root, names):
    """(file, line number, line) of every comparison with one of `names` as a string literal, and,
    outside SERIALISERS, with one of WORD_CONSTANTS."""
    alternatives = "|".join(re.escape(n) for n in sorted(set(names), key=len, reverse=True))
    pattern = re.compile(r'(==|!=)\s*"(%s)"|"(%s)"\s*(==|!=)' % (alternatives, alternatives))
    constants = "|".join(WORD_CONSTANTS)
    constant_pattern = re.compile(r'(==|!=)\s*(%s)\b|\b(%s)\s*(==|!=)' % (constants, constants))
    found = []
    for folder in FOLDERS:
        for d, _, files in os.walk(os.path.join(root, folder)):
            for f in sorted(files):
                if not f.endswith(SUFFIXES):
                    continue
                path = os.path.join(d, f)
                relative = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as text:
                    for number, line in enumerate(text, 1):
                        if pattern.search(line) or (relative not in SERIALISERS and constant_pattern.search(line)):
                            found.append((relative, number, line.strip()))
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "lib", "x", "src"))
        os.makedirs(os.path.join(root, "apps"))
        lines = ['if (kind == "fs") return;',            # planted
                 'return "ALL" != c.true_cost;',          # planted
                 'if (r.true_cost == "all") {}',           # planted
                 'if (word == kRunEveryTrueCostWord) {}',  # planted: a word constant outside the serialisers
                 'std::string w = kEveryTrueCostWord;',     # not a comparison
                 'if (schema == "formbench.tables/1") {}',  # not a name
                 'if (name == "fsx") {}',                  # not a name
                 'const char* k = "fs";']                  # not a comparison
        with open(os.path.join(root, "lib", "x", "src", "a.cpp"), "w") as f:
            f.write("\n".join(lines) + "\n")
        with open(os.path.join(root, "apps", "b.hpp"), "w") as f:
            f.write('bool f(const std::string& s) { return s != "protection"; }\n')  # planted
        serialiser = os.path.join(root, sorted(SERIALISERS)[0])
        os.makedirs(os.path.dirname(serialiser), exist_ok=True)
        with open(serialiser, "w") as f:
            f.write('return word == kEveryTrueCostWord ? every() : one(word);\n')  # the serialiser's own
        found = {(p, n) for p, n, _ in comparisons(root, ["fs", "protection", "obstacle"] + TABLE_WORDS)}
        a = os.path.join("lib", "x", "src", "a.cpp")
        expected = {(a, 1), (a, 2), (a, 3), (a, 4), (os.path.join("apps", "b.hpp"), 1)}
        if found != expected:
            sys.exit(f"FAIL: self-test found {sorted(found)}, planted {sorted(expected)}")
    print("self-test: the search finds exactly the planted comparisons")


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 4 or sys.argv[1] != "--formbench":
        sys.exit(__doc__)
    names = registered_names(sys.argv[2])
    found = comparisons(sys.argv[3], names + TABLE_WORDS)
    for path, number, line in found:
        print(f"{path}:{number}: {line}")
    if found:
        sys.exit(f"FAIL: {len(found)} comparison(s) with a registered name outside the registries: "
                 "ask the registry entry (docs/architecture.md, Registries)")
    print(f"no comparison with any of {len(names)} registered names or {', '.join(TABLE_WORDS)} in lib/ or apps/, "
          f"nor with {', '.join(WORD_CONSTANTS)} outside {', '.join(sorted(SERIALISERS))}")


if __name__ == "__main__":
    main()
