"""Shared helpers of the formbench figure scripts: input errors, trace CSV and scene YAML reading.

Only the Python standard library, numpy and matplotlib (Debian's python3-numpy and
python3-matplotlib) are used. The YAML reader understands the subset formbench writes and
a person writes by hand: block mappings and sequences, flow collections ({..}, [..]),
quoted and plain scalars, comments. Anchors, tags and multi-line scalars are refused.
"""

import csv
import math
import os
import sys

import numpy as np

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


# ----------------------------------------------------------------------------- YAML subset

class _Line:
    __slots__ = ("indent", "text", "number")

    def __init__(self, indent, text, number):
        self.indent, self.text, self.number = indent, text, number


def _strip_comment(text):
    """Removes a '#' comment that is outside quotes and starts the text or follows a space."""
    quote, escaped = None, False
    for i, ch in enumerate(text):
        if quote:
            if escaped:
                escaped = False
            elif ch == "\\" and quote == '"':
                escaped = True
            elif ch == quote:
                quote = None
        elif ch in "\"'" and (i == 0 or text[i - 1] in " \t[{,:-"):
            quote = ch
        elif ch == "#" and (i == 0 or text[i - 1] in " \t"):
            return text[:i].rstrip()
    return text.rstrip()


def _bracket_depth(text):
    depth, quote, escaped = 0, None, False
    for ch in text:
        if quote:
            if escaped:
                escaped = False
            elif ch == "\\" and quote == '"':
                escaped = True
            elif ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
    return depth


class _YamlParser:
    def __init__(self, text, path):
        self.path = path
        self.lines = []
        pending = None
        for number, raw in enumerate(text.splitlines(), start=1):
            if "\t" in raw[: len(raw) - len(raw.lstrip())]:
                self.fail(number, "tabs are not allowed for indentation")
            stripped = _strip_comment(raw)
            if pending is not None:  # continuation of a flow collection spanning lines
                pending.text += " " + stripped.strip()
                if _bracket_depth(pending.text) <= 0:
                    pending = None
                continue
            if not stripped.strip() or stripped.strip() in ("---", "..."):
                continue
            line = _Line(len(stripped) - len(stripped.lstrip()), stripped.strip(), number)
            self.lines.append(line)
            if _bracket_depth(line.text) > 0:
                pending = line
        if pending is not None:
            self.fail(pending.number, "unclosed '[' or '{'")

    def fail(self, number, message):
        raise InputError(f"{self.path}:{number}: {message}")

    def parse(self):
        if not self.lines:
            return None
        value, i = self.block(0, self.lines[0].indent)
        if i < len(self.lines):
            self.fail(self.lines[i].number, "unexpected line: a list and a map mixed at one level?")
        return value

    def block(self, i, indent):
        line = self.lines[i]
        if line.text == "-" or line.text.startswith("- "):
            return self.sequence(i, indent)
        return self.mapping(i, indent)

    def sequence(self, i, indent):
        items = []
        while i < len(self.lines) and self.lines[i].indent == indent:
            line = self.lines[i]
            if not (line.text == "-" or line.text.startswith("- ")):
                break
            rest = line.text[1:].lstrip()
            if not rest:
                if i + 1 < len(self.lines) and self.lines[i + 1].indent > indent:
                    value, i = self.block(i + 1, self.lines[i + 1].indent)
                else:
                    value, i = None, i + 1
            elif ((rest == "-" or rest.startswith("- "))
                  or (rest[0] not in "[{\"'" and self.split_key(rest, line.number) is not None)):
                # "- key: value" (or "- - x") opens a block whose lines sit where 'key' starts.
                inner = indent + (len(line.text) - len(rest))
                self.lines[i] = _Line(inner, rest, line.number)
                value, i = self.block(i, inner)
            else:
                value, i = self.inline(rest, line.number), i + 1
            items.append(value)
        return items, i

    def mapping(self, i, indent):
        out = {}
        while i < len(self.lines) and self.lines[i].indent == indent:
            line = self.lines[i]
            if line.text == "-" or line.text.startswith("- "):
                break
            split = self.split_key(line.text, line.number)
            if split is None:
                self.fail(line.number, f"expected 'key: value', got '{line.text}'")
            key, rest = split
            if key in out:
                self.fail(line.number, f"key '{key}' appears twice")
            i += 1
            if rest:
                out[key] = self.inline(rest, line.number)
            elif i < len(self.lines) and self.lines[i].indent > indent:
                out[key], i = self.block(i, self.lines[i].indent)
            elif (i < len(self.lines) and self.lines[i].indent == indent
                  and (self.lines[i].text == "-" or self.lines[i].text.startswith("- "))):
                out[key], i = self.sequence(i, indent)  # a list at the key's own indentation
            else:
                out[key] = None
        if i < len(self.lines) and self.lines[i].indent > indent:
            self.fail(self.lines[i].number, "unexpected indentation")
        return out, i

    def split_key(self, text, number):
        """(key, rest) when text is 'key: rest' with the colon outside quotes/brackets."""
        if text[0] in "\"'":
            value, end = self.flow_scalar(text, 0, number, quoted_only=True)
            rest = text[end:].lstrip()
            if rest.startswith(":"):
                return str(value), rest[1:].strip()
            return None
        if text[0] in "[{":
            return None
        for j, ch in enumerate(text):
            if ch == ":" and (j + 1 == len(text) or text[j + 1] == " "):
                return text[:j].strip(), text[j + 1:].strip()
        return None

    def inline(self, text, number):
        if text[0] in "&*!|>":
            self.fail(number, f"YAML feature '{text[0]}' is not supported by this reader")
        if text[0] not in "[{\"'":
            return _plain_scalar(text)  # block context: a plain scalar runs to the line's end
        value, end = self.flow_value(text, 0, number)
        if text[end:].strip():
            self.fail(number, f"unexpected text '{text[end:].strip()}'")
        return value

    @staticmethod
    def skip_space(text, pos):
        while pos < len(text) and text[pos] in " \t":
            pos += 1
        return pos

    def flow_value(self, text, pos, number, stop=",]}"):
        pos = self.skip_space(text, pos)
        if pos >= len(text):
            self.fail(number, "missing value")
        ch = text[pos]
        if ch == "[":
            items = []
            pos = self.skip_space(text, pos + 1)
            if pos < len(text) and text[pos] == "]":
                return items, pos + 1
            while True:
                value, pos = self.flow_value(text, pos, number)
                items.append(value)
                pos = self.skip_space(text, pos)
                if pos < len(text) and text[pos] == ",":
                    pos += 1
                elif pos < len(text) and text[pos] == "]":
                    return items, pos + 1
                else:
                    self.fail(number, "expected ',' or ']' in a flow list")
        if ch == "{":
            out = {}
            pos = self.skip_space(text, pos + 1)
            if pos < len(text) and text[pos] == "}":
                return out, pos + 1
            while True:
                key, pos = self.flow_value(text, pos, number, stop=":,}")
                pos = self.skip_space(text, pos)
                if pos >= len(text) or text[pos] != ":":
                    self.fail(number, f"expected ':' after key '{key}' in a flow map")
                value, pos = self.flow_value(text, pos + 1, number)
                if str(key) in out:
                    self.fail(number, f"key '{key}' appears twice")
                out[str(key)] = value
                pos = self.skip_space(text, pos)
                if pos < len(text) and text[pos] == ",":
                    pos += 1
                elif pos < len(text) and text[pos] == "}":
                    return out, pos + 1
                else:
                    self.fail(number, "expected ',' or '}' in a flow map")
        return self.flow_scalar(text, pos, number, stop=stop)

    def flow_scalar(self, text, pos, number, stop=",]}", quoted_only=False):
        ch = text[pos]
        if ch == '"':
            out, j = [], pos + 1
            escapes = {"n": "\n", "t": "\t", '"': '"', "\\": "\\", "/": "/", "0": "\0"}
            while j < len(text) and text[j] != '"':
                if text[j] == "\\" and j + 1 < len(text):
                    out.append(escapes.get(text[j + 1], text[j + 1]))
                    j += 2
                else:
                    out.append(text[j])
                    j += 1
            if j >= len(text):
                self.fail(number, "unterminated double-quoted string")
            return "".join(out), j + 1
        if ch == "'":
            out, j = [], pos + 1
            while True:
                if j >= len(text):
                    self.fail(number, "unterminated single-quoted string")
                if text[j] == "'":
                    if j + 1 < len(text) and text[j + 1] == "'":
                        out.append("'")
                        j += 2
                        continue
                    return "".join(out), j + 1
                out.append(text[j])
                j += 1
        if quoted_only:
            return None, pos
        j = pos
        while j < len(text) and text[j] not in stop:
            if text[j] == ":" and ":" not in stop and j + 1 < len(text) and text[j + 1] == " ":
                break
            j += 1
        return _plain_scalar(text[pos:j].strip()), j


def _plain_scalar(token):
    if token in ("", "~", "null", "Null", "NULL"):
        return None
    if token in ("true", "True", "TRUE"):
        return True
    if token in ("false", "False", "FALSE"):
        return False
    try:
        return int(token, 10)
    except ValueError:
        pass
    try:
        return float(token)
    except ValueError:
        return token


def load_yaml(path):
    with _open_text(path, "YAML file") as f:
        try:
            text = f.read()
        except UnicodeDecodeError:
            raise InputError(f"'{path}' is not a text file") from None
    return _YamlParser(text, path).parse()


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
