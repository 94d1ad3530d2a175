#!/usr/bin/env bash
# The extension's three files (src/) in a plain static archive, linked into the command line: the
# linker leaves out archive members nothing references, so none of them registers. (The completion
# script lists the registries: tests/cli/completion_script_test.cpp.) This is what
# formbench_library's whole-archive link prevents, and what makes extension_test.sh meaningful.
set -euo pipefail
plain=$1
script=$("$plain" completion bash)
names=$(grep -E '^_formbench_(true_costs|method_kinds|basis_functions)=' <<<"$script")
grep -qw protection <<<"$names" || { echo "FAIL: no built-in names listed: $names" >&2; exit 1; }
for name in spread follow centroid; do
  if grep -qw "$name" <<<"$names"; then
    echo "FAIL: '$name' registered from a plain static archive: the test of the whole-archive link proves nothing" >&2
    exit 1
  fi
done
echo "plain archive: spread, follow and centroid dropped by the linker, as expected"
