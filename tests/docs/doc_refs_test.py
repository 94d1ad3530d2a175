#!/usr/bin/env python3
"""Every file the documentation cites exists in the repository (CTest 'doc_refs').

Documents: README.md and docs/**/*.md. A citation is:
  1. the target of a markdown link or image, [text](target), other than a URL or an #anchor;
     it is resolved from the document's folder;
  2. a word (in prose, `inline code` or a fenced block) that starts with a top-level entry of
     the repository, such as lib/..., configs/..., docs/..., ./scripts/test or .ci/run;
     it is resolved from the repository root;
  3. a file name with a known suffix (see SUFFIXES), such as trial.cpp, weights.md or cases.txt:
     with folders (../ included) it is resolved from the document's folder or the root, without
     them some file of that name must exist somewhere in the repository.
Forms: a trailing / names a folder; * and ? are globs that must match at least one file;
{a,b} and env1..4 are expanded and each must exist; /.../ stands for any folders between.

Not checked, by rule rather than by a list of exceptions:
  - outputs: paths that .gitignore ignores (build*/, results/local/): commands write them;
  - the word after --out, --trace or --json (a file the example writes);
  - placeholders: a word holding <...>, $VAR, or an upper-case word that is no file's name
    (DIR, FILE, OUT, K/N);
  - absolute paths (/tmp/..., /usr/bin/python3): they are outside the repository;
  - the fenced blocks of a document a test runs (RUN_BY_TEST): they work in a scratch folder
    on files they create, and the test that runs them is the stronger check.

Source files (lib, apps, tests, scripts, configs, cmake, CMakeLists.txt) are checked for rule 3
with the .md suffix only: a comment that cites a note must cite one that exists.
"Exists" means tracked by git or new and not ignored. A checkout without git is skipped (77).
--self-test runs the checker on a small repository built in a temporary folder and checks that it
reports exactly the dangling references planted there (so this test cannot pass by seeing nothing).
Usage: doc_refs_test.py REPO_ROOT | --self-test
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
SUFFIXES = ("md", "cpp", "hpp", "h", "py", "sh", "sbatch", "cmake", "txt", "yaml", "json", "csv",
            "png")
SOURCE_ROOTS = ("lib", "apps", "tests", "scripts", "configs", "cmake")
OUTPUT_FLAGS = ("--out", "--trace", "--json")
# Characters that end a word; braces and commas inside {a,b} are kept (see words()).
SEPARATORS = re.compile(r"[\s`|=\"']+")
LINK = re.compile(r"!?\[([^\]\n]*)\]\(([^)\s]+)\)")
SUFFIX_NAME = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[\w-][\w.-]*\.(?:%s))(?![\w-])"
                         % "|".join(SUFFIXES))
MD_NAME = re.compile(r"(?<![\w./-])((?:[\w-]+/)*[\w-]+\.md)\b")


def git_files(root):
    """Tracked files plus new files git does not ignore, or None outside a git checkout."""
    try:
        proc = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others",
                               "--exclude-standard"], capture_output=True, text=True)
    except OSError:
        return None
    if proc.returncode != 0:
        return None
    return sorted(set(proc.stdout.splitlines()))


class Repo:
    """The files of a checkout, their names, stems and folders."""

    def __init__(self, root, files):
        self.root = root
        self.files = set(files)
        self.names = {os.path.basename(f) for f in files}
        self.stems = {os.path.splitext(n)[0] for n in self.names}
        self.folders = {os.path.dirname(f) for f in files}
        for folder in list(self.folders):
            while folder:
                folder = os.path.dirname(folder)
                self.folders.add(folder)
        self.top = {f.split("/")[0] for f in files}
        self._ignored = {}

    def ignored(self, path):
        if path not in self._ignored:
            proc = subprocess.run(["git", "-C", self.root, "check-ignore", "-q", "--no-index",
                                   path], capture_output=True)
            self._ignored[path] = proc.returncode == 0
        return self._ignored[path]

    def exists(self, path):
        """path relative to the root: a file, a folder (trailing / or not), or a pattern."""
        path = path.rstrip("/") if path != "/" else path
        if any(c in path for c in "*?[") or "/.../" in path:
            pattern = re.escape(path).replace(r"/\.\.\./", "/(?:.+/)?")
            pattern = pattern.replace(r"\*", "[^/]*").replace(r"\?", "[^/]")
            rx = re.compile(pattern + "(?:/.*)?$")
            return any(rx.match(f) for f in self.files)
        return path in self.files or path in self.folders


def expand(word):
    """{a,b} and N..M (digits) alternatives of a word."""
    m = re.search(r"\{([^{}]*,[^{}]*)\}", word)
    if m:
        out = []
        for alt in m.group(1).split(","):
            out += expand(word[:m.start()] + alt + word[m.end():])
        return out
    m = re.search(r"(\d+)\.\.(\d+)", word)
    if m and int(m.group(1)) <= int(m.group(2)):
        return [w for k in range(int(m.group(1)), int(m.group(2)) + 1)
                for w in expand(word[:m.start()] + str(k) + word[m.end():])]
    return [word]


def placeholder(word, repo):
    if re.search(r"[<>$]", word):
        return True
    caps = re.findall(r"(?<![A-Za-z0-9])[A-Z][A-Z0-9_]*(?![a-z])", word)
    return any(c not in repo.stems for c in caps)


def strip_word(word):
    """A word without the punctuation and markup around it (a glob's * and a {a,b} stay)."""
    if word.startswith("*") and word.endswith("*"):
        word = word.strip("*")  # **bold** or *italic*
    word = word.lstrip("([")
    while word and word[-1] in ".,;:!?)]}" and not word.endswith("..."):
        if word[-1] == "}" and word.count("{") >= word.count("}"):
            break
        word = word[:-1]
    return word


def words(text):
    """(word, previous word) pairs; a word keeps {a,b} together."""
    out, prev = [], ""
    for raw in SEPARATORS.split(text):
        if not raw:
            continue
        word = strip_word(raw)
        if word:
            out.append((word, prev))
        prev = word
    return out


def resolve(doc, ref, from_doc):
    """The repo-relative path of ref, or None when it leaves the repository."""
    base = os.path.dirname(doc) if from_doc else ""
    path = os.path.normpath(os.path.join(base, ref))
    if path.startswith(".."):
        return None
    return "" if path == "." else path


def check_path(doc, line, ref, repo, from_doc, problems, also_root=False):
    for alt in expand(ref):
        path = resolve(doc, alt, from_doc)
        if path is None:
            problems.append(f"{doc}:{line}: '{ref}' points outside the repository")
            continue
        if repo.exists(path) or (also_root and repo.exists(os.path.normpath(alt))):
            continue
        if repo.ignored(path) or placeholder(alt, repo):
            continue
        problems.append(f"{doc}:{line}: '{ref}' does not exist")


# Documents whose blocks a test runs: docs/tutorial.md by tests/install (tutorial), docs/ci.md
# by tests/ci (junit_reports).
RUN_BY_TEST = {"docs/tutorial.md", "docs/ci.md"}


def check_document(doc, repo, problems):
    text = open(os.path.join(repo.root, doc), encoding="utf-8").read()
    in_fence = False
    for line_no, line in enumerate(text.splitlines(), start=1):
        if line.lstrip().startswith("```"):
            in_fence = not in_fence
            continue
        if in_fence and doc in RUN_BY_TEST:
            continue
        for m in LINK.finditer(line):
            target = m.group(2).split("#")[0]
            if target and not re.match(r"^[a-z]+:", target):
                check_path(doc, line_no, target, repo, True, problems)
        prose = LINK.sub(lambda m: m.group(1), line)
        for word, prev in words(prose):
            if prev in OUTPUT_FLAGS or word.startswith("/") or "://" in word:
                continue
            first = word[2:] if word.startswith("./") else word
            if first.split("/")[0] in repo.top and (("/" in first) or first in repo.files):
                check_path(doc, line_no, first, repo, False, problems)
            else:
                for m in SUFFIX_NAME.finditer(word):
                    name = m.group(1)
                    if "/" in name:
                        check_path(doc, line_no, name, repo, True, problems, also_root=True)
                    elif name not in repo.names and not placeholder(name, repo):
                        problems.append(f"{doc}:{line_no}: no file named '{name}' in the "
                                        f"repository")


def check_source(path, repo, problems):
    try:
        text = open(os.path.join(repo.root, path), encoding="utf-8", errors="replace").read()
    except OSError:
        return
    for line_no, line in enumerate(text.splitlines(), start=1):
        for m in MD_NAME.finditer(line):
            ref = m.group(1)
            if "/" in ref:
                beside = os.path.normpath(os.path.join(os.path.dirname(path), ref))
                ok = any(repo.exists(p) for p in (ref, "docs/" + ref, beside))
            else:
                ok = ref in repo.names
            if not ok:
                problems.append(f"{path}:{line_no}: cites '{ref}', which does not exist")


def check_repository(root):
    """The dangling references of the repository at root (None when it is not a git checkout)."""
    files = git_files(root)
    if files is None:
        return None, 0, 0
    repo = Repo(root, files)
    docs = [f for f in files if f == "README.md" or (f.startswith("docs/") and f.endswith(".md"))]
    sources = [f for f in files if (f.split("/")[0] in SOURCE_ROOTS or f == "CMakeLists.txt")
               and not f.startswith("tests/bad_inputs/")]
    problems = []
    for doc in docs:
        check_document(doc, repo, problems)
    for src in sources:
        check_source(src, repo, problems)
    return problems, len(docs), len(sources)


# The self-test's repository: every form of citation once resolving and once dangling. '@md' is
# written as '.md' into the files; spelled out here, the names would be citations of this file.
SELF_TEST_FILES = {
    ".gitignore": "/build*/\nresults/local/\n",
    "lib/a/src/a.cpp": "// see docs/notes/a@md and gone@md\n",
    "configs/x.yaml": "",
    "configs/methods/m1.yaml": "",
    "configs/methods/m2.yaml": "",
    "scripts/run.sh": "",
    "docs/notes/a@md": "Back to [the readme](../../README@md), [missing](../missing@md), a.cpp.\n",
}
SELF_TEST_README = """# r
[ok](docs/notes/a@md) [ok anchor](docs/notes/a@md#top) [url](https://example.org/x@md)
[bad link](docs/notes/b@md) ![bad image](docs/img.png)
Prose: configs/x.yaml and lib/a/src/, lib/nope/ and scripts/gone.sh.
`./scripts/run.sh` `configs/methods/*.yaml` `configs/methods/m{1,2}.yaml` `lib/.../a.cpp`
`configs/methods/m1..2.yaml` `configs/*.json` `configs/methods/m{1,3}.yaml` `lib/.../b.cpp`
Names: a@md, a.cpp, x.yaml; missing: b@md, c.hpp, ../outside@md.
Not checked: build/apps/x, results/local/y.csv, --out fig.png, `--trace /tmp/t.csv`, OUT/shard-K,
configs/methods/$m.yaml, runs/<id>.json, DIR/tables.csv, 1/k, m/s, *bold*.
```sh
formbench run configs/x.yaml --out results/local/z   # a fenced block: configs/none.yaml
```
"""
SELF_TEST_EXPECTED = [
    "README@md:3: 'docs/notes/b@md' does not exist",
    "README@md:3: 'docs/img.png' does not exist",
    "README@md:4: 'lib/nope/' does not exist",
    "README@md:4: 'scripts/gone.sh' does not exist",
    "README@md:6: 'configs/*.json' does not exist",
    "README@md:6: 'configs/methods/m{1,3}.yaml' does not exist",
    "README@md:6: 'lib/.../b.cpp' does not exist",
    "README@md:7: no file named 'b@md' in the repository",
    "README@md:7: no file named 'c.hpp' in the repository",
    "README@md:7: '../outside@md' points outside the repository",
    "README@md:11: 'configs/none.yaml' does not exist",
    "docs/notes/a@md:1: '../missing@md' does not exist",
    "lib/a/src/a.cpp:1: cites 'gone@md', which does not exist",
]


def self_test():
    work = tempfile.mkdtemp(prefix="formbench-doc-refs-")
    try:
        for path, text in list(SELF_TEST_FILES.items()) + [("README.md", SELF_TEST_README)]:
            path = path.replace("@md", ".md")
            os.makedirs(os.path.join(work, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(work, path), "w") as f:
                f.write(text.replace("@md", ".md"))
        if subprocess.run(["git", "init", "-q", work], capture_output=True).returncode != 0:
            print("skipped: git is missing")
            return SKIP
        problems, _, _ = check_repository(work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    expected = [p.replace("@md", ".md") for p in SELF_TEST_EXPECTED]
    missed = [p for p in expected if p not in problems]
    extra = [p for p in problems if p not in expected]
    for p in missed:
        print(f"FAIL: not reported: {p}")
    for p in extra:
        print(f"FAIL: reported but fine: {p}")
    print(f"self-test: {len(expected) - len(missed)} of {len(expected)} planted "
          f"references reported, {len(extra)} false alarm(s)")
    return 1 if missed or extra else 0


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.rstrip().splitlines()[-1])
    if sys.argv[1] == "--self-test":
        return self_test()
    root = os.path.abspath(sys.argv[1])
    problems, docs, sources = check_repository(root)
    if problems is None:
        print(f"skipped: {root} is not a git checkout (or git is missing)")
        return SKIP
    for p in problems:
        print(p)
    print(f"{docs} documents and {sources} source files checked, {len(problems)} dangling "
          f"reference(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
