"""Helpers of the scripts that run the built formbench and write a report (tune.py,
adam_stopping.py, calibrate.py, study.py, study_report.py): the binary, its version, and the
report files (Markdown and JSON) they write into their output folder.
"""

import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def binary():
    """FORMBENCH_BIN, else this checkout's build; exits naming the calling script when neither runs."""
    for candidate in (os.environ.get("FORMBENCH_BIN"), os.path.join(ROOT, "build/apps/formbench/formbench")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    sys.exit(f"{os.path.basename(sys.argv[0])}: no formbench binary (build first, or set FORMBENCH_BIN)")


def version():
    """What `formbench --version` prints: the version and the commit the binary was built from."""
    return subprocess.run([binary(), "--version"], capture_output=True, text=True).stdout.strip()


def write_markdown(folder, name, lines):
    """The report's lines as folder/name, one per line."""
    with open(os.path.join(folder, name), "w") as f:
        f.write("\n".join(lines))


def write_json(folder, name, value):
    """`value` as folder/name, indented by one, with a final newline."""
    with open(os.path.join(folder, name), "w") as f:
        json.dump(value, f, indent=1)
        f.write("\n")
