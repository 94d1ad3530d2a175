"""Shared helpers of the formbench figure scripts: input errors, trace CSV, tables.csv and YAML.

Besides the Python standard library: numpy, matplotlib and PyYAML (Debian's python3-numpy,
python3-matplotlib and python3-yaml, installed by scripts/setup.sh).
"""

import argparse
import atexit
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import yaml

# Method colours by place in the list: the result files' method order for tables (so with the
# paper's order FP-AW, FP, FS, AF they are blue, orange, green, purple), the traces' order for
# traces. Names are never looked up: a new method simply gets the next colour.
METHOD_PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                  "#bcbd22", "#17becf", "#d62728"]

# Presentation only: axis text for the true costs formbench has today, (title, symbol, unit).
# Which costs are drawn, and in which order, comes from the files; a name missing here is drawn
# under its own name.
TRUE_COST_LABELS = {
    "protection": ("protection (normalised)", "(c1 + T) / 2T", "[-]"),
    "protection_raw": ("protection (raw)", "c1 = sum of cosines", "[-]"),
    "obstacle": ("obstacle", "c2", "[1/m]"),
    "violation": ("violation", "c3", "[count]"),
}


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


def method_colour(index):
    """The colour of the index-th method of a figure."""
    return METHOD_PALETTE[index % len(METHOD_PALETTE)]


def true_cost_label(name):
    """(title, symbol, unit) of a true cost for axis text; unit "" when unknown."""
    return TRUE_COST_LABELS.get(name, (name, name, ""))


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

    def __init__(self, path, header, columns, rows):
        self.path = path
        self.header = header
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

    def true_costs(self):
        """The true-cost columns, in the trace's order."""
        return [name for name in self.header if not TRACE_COLUMNS.fullmatch(name)]


REQUIRED_TRACE_COLUMNS = ("step", "time_s", "leader_x", "leader_y")
# The columns of a trace that are not true costs (docs/results.md, "Trace CSV"): the robots, the
# method's desired positions, then the columns a method adds (FormationMethod::trace_columns():
# weights w<k>, basis values f<k>, surrogate, observed_true_cost, sigma_min, adam_iterations, the
# convergence probe's probe_distance_m and probe_surrogate_gap, speed_fraction).
# Every other column is a true cost, named by its header; tests/scripts/plot_scripts_test.py
# checks that these are exactly the true costs of the trial's own summary.
TRACE_COLUMNS = re.compile(r"step|time_s|leader_[xy]|agent\d+_[xy]|planned\d+_[xy]"
                           r"|w\d+|f\d+|surrogate|observed_true_cost|sigma_min|adam_iterations"
                           r"|probe_distance_m|probe_surrogate_gap|speed_fraction")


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
    trace = Trace(path, header, columns, len(data))
    if trace.agents == 0:
        raise InputError(f"trace '{path}' has no agent0_x/agent0_y columns")
    return trace


# ----------------------------------------------------------------------------- tables.csv

TABLES_HEADER = ["true_cost", "environment", "method", "mean", "std", "relative", "trials",
                 "failed"]
TOTAL_ENV = "TOTAL"
ALL_COSTS = "ALL"


def _number(text, path, line_no, column, allow_empty):
    text = text.strip()
    if text == "":
        if allow_empty:
            return math.nan
        raise InputError(f"{path} line {line_no}: column {column} is empty")
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{path} line {line_no}: column {column}: '{text}' is not a "
                         f"number") from None


def read_tables(path):
    """A tables.csv of 'formbench run': its rows as dicts, and the true costs, environments and
    methods in the order the file gives them (the order of manifest.json and tables.json)."""
    with _open_text(path, "tables file") as f:
        try:
            rows = list(csv.reader(f))
        except (csv.Error, UnicodeDecodeError) as e:
            raise InputError(f"'{path}' is not a CSV file: {e}") from None
    if not rows:
        raise InputError(f"tables file '{path}' is empty")
    header = [h.strip() for h in rows[0]]
    # Later versions append columns (rank, mean_rank, safety_<counter>); the first 8 never change.
    if header[:len(TABLES_HEADER)] != TABLES_HEADER:
        got = ",".join(header)
        got = got if len(got) <= 80 else got[:77] + "..."
        raise InputError(f"'{path}' has the header '{got}', expected "
                         f"'{','.join(TABLES_HEADER)}' (a tables.csv of 'formbench run')")
    records, seen = [], set()
    costs, envs, methods = [], [], []
    for line_no, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise InputError(f"{path} line {line_no}: {len(row)} cells, "
                             f"expected {len(header)}")
        cost, env, method = (c.strip() for c in row[:3])
        if not cost or not env or not method:
            raise InputError(f"{path} line {line_no}: true_cost, environment and method "
                             f"must not be empty")
        key = (cost, env, method)
        if key in seen:
            raise InputError(f"{path} line {line_no}: a second row for {cost}/{env}/{method}")
        seen.add(key)
        total = env == TOTAL_ENV
        rec = {
            "true_cost": cost, "environment": env, "method": method,
            "mean": _number(row[3], path, line_no, "mean", allow_empty=total),
            "std": _number(row[4], path, line_no, "std", allow_empty=total),
            "relative": _number(row[5], path, line_no, "relative", allow_empty=True),
            "trials": _number(row[6], path, line_no, "trials", allow_empty=False),
            "failed": _number(row[7], path, line_no, "failed", allow_empty=False),
        }
        records.append(rec)
        if cost != ALL_COSTS and cost not in costs:
            costs.append(cost)
        if env != TOTAL_ENV and env not in envs:
            envs.append(env)
        if method not in methods:
            methods.append(method)
    if not costs or not envs:
        raise InputError(f"'{path}' has no per-environment rows")
    return records, costs, envs, methods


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
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)$"),
    list("-+0123456789."))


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
    return scene_from_document(load_yaml(path), path)


def scene_from_document(doc, path):
    """read_scene of a document already read; `path` names it in errors."""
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
    return basis_names_of(load_yaml(path), path)


def basis_names_of(doc, path):
    """read_basis_names of a method document already read; `path` names it in errors."""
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


# ----------------------------------------------------------------------------- replayed runs

def formbench_binary():
    """The formbench binary as scripts/sweep.sh finds it: $FORMBENCH_BIN, else `formbench` on
    PATH, else build/apps/formbench/formbench of this checkout, or PREFIX/bin/formbench for a copy
    installed in PREFIX/share/formbench/scripts."""
    if os.environ.get("FORMBENCH_BIN"):
        return os.environ["FORMBENCH_BIN"]
    on_path = shutil.which("formbench")
    if on_path:
        return on_path
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if os.path.isfile(os.path.join(root, "CMakeLists.txt")):
        return os.path.join(root, "build", "apps", "formbench", "formbench")
    return os.path.join(os.path.dirname(os.path.dirname(root)), "bin", "formbench")


def figure_parser(description):
    """A figure script's command line: its description, the exit code of bad input, and (with
    add_output_arguments) --out and --dpi."""
    return argparse.ArgumentParser(description=description, epilog="Exit code 2 on missing or malformed input.")


def add_output_arguments(parser):
    """--out FILE (.png, .pdf or .svg) and --dpi."""
    parser.add_argument("--out", required=True, metavar="FILE.png", help="output image (.png, .pdf or .svg)")
    parser.add_argument("--dpi", type=int, default=150, help="resolution of a .png (default 150)")


def add_trace_arguments(parser):
    """TRACE.csv..., or --from DIR --run ID...: the traces a figure draws, as files or as runs of
    an output folder."""
    parser.add_argument("traces", nargs="*", metavar="TRACE.csv",
                        help="per-step trace(s) written by 'formbench trial --trace'")
    parser.add_argument("--from", dest="from_dir", metavar="DIR",
                        help="a formbench output folder: draw its runs --run, replayed with "
                             "'formbench trial --from DIR --run ID --trace' (instead of TRACE.csv)")
    parser.add_argument("--run", nargs="+", default=[], metavar="ID",
                        help="run id(s) of --from (runs/<id>.json), one panel or line each")


class ReplayedRun:
    """One run of an output folder, replayed: its trace file and what the manifest says of it."""

    def __init__(self, run_id, trace, entry, scene, method_config, tau_o_m):
        self.id = run_id
        self.trace = trace
        self.environment = entry.get("environment")
        self.method = entry.get("method")
        self.true_cost = entry.get("true_cost")
        self.scene = scene                  # as read_scene gives it
        self.method_config = method_config  # the resolved method config (a dict)
        self.tau_o_m = tau_o_m              # the experiment's violation radius, None if unknown


def replayed_runs(args):
    """The runs --from/--run name, each replayed into a temporary trace (removed at exit); None
    when the figure draws trace files. Checks that exactly one of the two was given."""
    if args.from_dir is None:
        if args.run:
            raise InputError("--run needs --from DIR")
        if not args.traces:
            raise InputError("give trace file(s), or --from DIR --run ID")
        return None
    if args.traces:
        raise InputError("give trace files or --from DIR --run ID, not both")
    if not args.run:
        raise InputError("--from needs --run ID (the run ids are the names in DIR/runs/)")
    manifest_path = os.path.join(args.from_dir, "manifest.json")
    if not os.path.isfile(manifest_path):
        raise InputError(f"--from '{args.from_dir}': no manifest.json (not a formbench output folder)")
    try:
        with open(manifest_path, encoding="utf-8") as f:
            manifest = json.load(f)
        entries = {r["id"]: r for r in manifest["runs"]}
        config = manifest["config"]
        scenes = {}
        for i, e in enumerate(config["environments"]):
            where = f"{manifest_path} config.environments[{i}].scene"
            doc = yaml.load(e["scene"], Loader=_FormbenchLoader)
            scene = scene_from_document(doc, where)
            scenes[scene["name"]] = scene
        methods = {m["config"]["name"]: m["config"] for m in config["methods"]}
        tau_o_m = config["experiment"].get("true_cost_parameters", {}).get("tau_o_m")
    except (OSError, ValueError, KeyError, TypeError, yaml.YAMLError) as e:
        raise InputError(f"cannot read '{manifest_path}': {e}") from None
    binary = formbench_binary()
    if not shutil.which(binary):
        raise InputError(f"no formbench binary at '{binary}': build it or set FORMBENCH_BIN")
    folder = tempfile.mkdtemp(prefix="formbench-replay-")
    atexit.register(shutil.rmtree, folder, True)
    runs = []
    for k, run_id in enumerate(args.run):
        trace = os.path.join(folder, f"{k}.csv")
        proc = subprocess.run([binary, "trial", "--from", args.from_dir, "--run", run_id,
                               "--trace", trace], capture_output=True, text=True)
        if proc.returncode == 1 and os.path.isfile(trace):
            # The trace is this build's run: say so, and draw it.
            print(f"warning: the replay of {run_id} differs from its record (the figure shows "
                  f"this build's run):\n{proc.stdout.rstrip()}", file=sys.stderr)
        elif proc.returncode != 0:
            reason = proc.stderr.strip().replace("formbench: error: ", "") or proc.stdout.strip()
            raise InputError(f"replay of run '{run_id}' failed (exit {proc.returncode}): {reason}")
        entry = entries[run_id]  # formbench checked that the manifest lists it
        runs.append(ReplayedRun(run_id, trace, entry, scenes.get(entry.get("environment")),
                                methods.get(entry.get("method")), tau_o_m))
    return runs


def replay_labels(runs):
    """Default labels of replayed runs: the method, with the true cost it observes when the
    runs' methods repeat, and the run id when that still repeats."""
    labels = [r.method for r in runs]
    if len(set(labels)) < len(labels):
        labels = [r.method if r.true_cost == "all" else f"{r.method} ({r.true_cost})" for r in runs]
    if len(set(labels)) < len(labels):
        labels = [r.id for r in runs]
    return labels
