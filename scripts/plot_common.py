"""Shared helpers of the formbench figure scripts: input errors, trace CSV and scene YAML reading.

Besides the Python standard library: numpy, matplotlib and PyYAML (Debian's python3-numpy,
python3-matplotlib and python3-yaml, installed by scripts/setup.sh).
"""

import csv
import math
import os
import re
import sys

import numpy as np
import yaml

# Colours shared by every figure so that a method keeps its colour across figures.
METHOD_COLOURS = {"FP-AW": "#1f77b4", "FP": "#ff7f0e", "FS": "#2ca02c", "AF": "#9467bd"}
FALLBACK_COLOURS = ["#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#d62728"]


class InputError(Exception):
    """Bad or missing input: reported as one line on stderr with exit code 2, no traceback."""


def run_main(main):
    """Runs main(), turning InputError (and unreadable files) into 'error: ...' and exit code 2."""
    try:
        main()
    except InputError as e:
        print(f"{os.path.basename(sys.argv[0])}: error: {e}", file=sys.stderr)
        sys.exit(2)


def pyplot():
    """matplotlib.pyplot on the headless Agg backend, imported only once the inputs are read
    (the import takes about a second; bad input is reported without paying for it)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def method_colour(label, index):
    return METHOD_COLOURS.get(label, FALLBACK_COLOURS[index % len(FALLBACK_COLOURS)])


def _open_text(path, what):
    if not os.path.exists(path):
        raise InputError(f"{what} '{path}' does not exist")
    if os.path.isdir(path):
        raise InputError(f"{what} '{path}' is a folder, expected a file")
    try:
        return open(path, newline="", encoding="utf-8")
    except OSError as e:
        raise InputError(f"cannot read {what} '{path}': {e.strerror}") from None


def check_output_path(path):
    """The folder of the output file must exist; the suffix decides the format (png, pdf, svg)."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"output folder '{folder}' does not exist")
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in ("png", "pdf", "svg"):
        raise InputError(f"output '{path}' must end in .png, .pdf or .svg")


def save_figure(fig, path, dpi):
    try:
        fig.savefig(path, dpi=dpi, bbox_inches="tight")
    except OSError as e:
        raise InputError(f"cannot write '{path}': {e.strerror}") from None


# ----------------------------------------------------------------------------- trace CSV

class Trace:
    """One per-step trace of `formbench trial --trace`.

    columns maps a column name to a float array (NaN where the cell is empty, i.e. "not
    applicable"); agents is the number of agents found from the agent{i}_x/_y columns.
    """

    def __init__(self, path, columns, rows):
        self.path = path
        self.columns = columns
        self.rows = rows
        self.agents = 0
        while f"agent{self.agents}_x" in columns and f"agent{self.agents}_y" in columns:
            self.agents += 1

    def has(self, name):
        """True when the column exists and holds at least one value."""
        return name in self.columns and bool(np.any(np.isfinite(self.columns[name])))

    def __getitem__(self, name):
        return self.columns[name]

    def indexed(self, prefix):
        """The columns prefix0, prefix1, ... that exist and hold values, in order."""
        names = []
        k = 0
        while f"{prefix}{k}" in self.columns:
            names.append(f"{prefix}{k}")
            k += 1
        return [n for n in names if self.has(n)]

    def time(self):
        return self.columns["time_s"]


REQUIRED_TRACE_COLUMNS = ("step", "time_s", "leader_x", "leader_y")


def read_trace(path):
    with _open_text(path, "trace") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"trace '{path}' is empty") from None
        except (csv.Error, UnicodeDecodeError) as e:
            raise InputError(f"trace '{path}' is not a CSV file: {e}") from None
        header = [h.strip() for h in header]
        missing = [c for c in REQUIRED_TRACE_COLUMNS if c not in header]
        if missing:
            raise InputError(f"trace '{path}' lacks the column(s) {', '.join(missing)} "
                             f"(expected the CSV of 'formbench trial --trace')")
        if len(set(header)) != len(header):
            raise InputError(f"trace '{path}' repeats a column name")
        data = []
        try:
            for line_no, row in enumerate(reader, start=2):
                if not row:
                    continue
                if len(row) != len(header):
                    raise InputError(f"trace '{path}' line {line_no}: {len(row)} cells, "
                                     f"the header has {len(header)}")
                values = []
                for name, cell in zip(header, row):
                    cell = cell.strip()
                    if cell == "":
                        values.append(math.nan)
                        continue
                    try:
                        values.append(float(cell))
                    except ValueError:
                        raise InputError(f"trace '{path}' line {line_no}, column {name}: "
                                         f"'{cell}' is not a number") from None
                data.append(values)
        except (csv.Error, UnicodeDecodeError) as e:
            raise InputError(f"trace '{path}' is not a CSV file: {e}") from None
    if not data:
        raise InputError(f"trace '{path}' has a header but no rows")
    table = np.array(data, dtype=float)
    columns = {name: table[:, j] for j, name in enumerate(header)}
    if not np.all(np.isfinite(columns["time_s"])):
        raise InputError(f"trace '{path}': time_s has empty or non-finite cells")
    trace = Trace(path, columns, len(data))
    if trace.agents == 0:
        raise InputError(f"trace '{path}' has no agent0_x/agent0_y columns")
    return trace


# ----------------------------------------------------------------------------- YAML

class _FormbenchLoader(yaml.SafeLoader):
    """yaml.SafeLoader that reads numbers and keys as formbench (yaml-cpp) does: 1e-3 is a number
    (YAML 1.1, PyYAML's rules, would make it a string) and a key given twice is an error."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, (str, int, float, bool, type(None))):
                continue  # SafeLoader itself refuses unhashable keys with a located error
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key '{key}' appears twice", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_FormbenchLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)$"), list("-+0123456789."))


def load_yaml(path):
    """The document of a YAML file: plain data (safe loading), numbers and keys as formbench reads
    them."""
    with _open_text(path, "YAML file") as f:
        try:
            text = f.read()
        except UnicodeDecodeError:
            raise InputError(f"'{path}' is not a text file") from None
    try:
        return yaml.load(text, Loader=_FormbenchLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        reason = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(f"{where}: not valid YAML: {reason}") from None


# ----------------------------------------------------------------------------- scene

def _point(value, path, field, size=2):
    if (not isinstance(value, list) or len(value) < size
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        raise InputError(f"{path}: {field} must be a list of {size} numbers, got {value!r}")
    return [float(v) for v in value[:size]]


def _points(doc, path, key, required):
    value = doc.get(key)
    if value is None:
        if required:
            raise InputError(f"{path}: missing list '{key}'")
        return np.zeros((0, 2))
    if not isinstance(value, list):
        raise InputError(f"{path}: '{key}' must be a list of [x, y] points")
    return np.array([_point(p, path, f"{key}[{i}]") for i, p in enumerate(value)],
                    dtype=float).reshape(-1, 2)


def read_scene(path):
    """The parts of an environment YAML (schema: environments/env1.yaml) a figure draws."""
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected an environment (a YAML mapping)")
    arena = doc.get("arena")
    if not isinstance(arena, dict):
        raise InputError(f"{path}: missing map 'arena' with x_min, x_max, y_min, y_max")
    bounds = []
    for key in ("x_min", "x_max", "y_min", "y_max"):
        v = arena.get(key)
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            raise InputError(f"{path}: arena.{key} must be a number")
        bounds.append(float(v))
    if not (bounds[0] < bounds[1] and bounds[2] < bounds[3]):
        raise InputError(f"{path}: arena needs x_min < x_max and y_min < y_max")
    leader = doc.get("leader")
    leader_xy = None
    if isinstance(leader, dict) and leader.get("pose") is not None:
        leader_xy = _point(leader["pose"], path, "leader.pose", size=3)[:2]
    return {
        "path": path,
        "name": str(doc.get("name", os.path.splitext(os.path.basename(path))[0])),
        "leader": leader_xy,
        "arena": bounds,
        "threats": _points(doc, path, "threats", required=False),
        "obstacles": _points(doc, path, "obstacles", required=False),
        "waypoints": _points(doc, path, "waypoints", required=True),
    }


def read_basis_names(path):
    """Names of the basis functions of a method YAML (planner.basis[*].name), in order."""
    doc = load_yaml(path)
    basis = doc.get("planner", {}).get("basis") if isinstance(doc, dict) else None
    if not isinstance(basis, list) or not all(isinstance(b, dict) and "name" in b for b in basis):
        raise InputError(f"{path}: no planner.basis list of {{name: ...}} entries "
                         f"(is it an FP or FP-AW method file?)")
    return [str(b["name"]) for b in basis]


def label_list(text, count, what):
    """Splits a comma-separated --labels value and checks it names `count` things."""
    labels = [s.strip() for s in text.split(",")]
    if len(labels) != count or any(not s for s in labels):
        raise InputError(f"--labels needs {count} comma-separated non-empty label(s), one per "
                         f"{what}; got '{text}'")
    return labels


def default_label(path):
    return os.path.splitext(os.path.basename(path))[0]
