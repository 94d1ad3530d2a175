#!/usr/bin/python3
"""Debian conventions of the package (CTest 'deb_lintian'): `cpack -G DEB`, then

- lintian on the .deb reports no error and no warning (its full output, info tags included, is
  printed; docs/packaging.md lists and explains them). In the same lintian run, a copy of the
  package without its copyright file and changelog must get the errors no-copyright-file and
  no-changelog, so this check cannot pass by lintian inspecting nothing;
- usr/share/doc/formbench/copyright is machine-readable (DEP-5, parsed strictly by Debian's
  python3-debian), its BSD-3-Clause terms are those of LICENSE, and it names the licences of the
  code compiled into the binary;
- changelog.gz is a Debian changelog whose latest version is the package's, gzipped without a
  name or time stamp (gzip -n);
- the man page usr/share/man/man1/formbench.1.gz renders without a groff warning (as lintian
  renders it), has a section for every command path of `formbench --help` and lists every exit
  code of apps/formbench/run_cli.hpp.
A missing tool (lintian, man, python3-debian) fails the test and says which package brings it.
Usage: deb_lintian_test.py --build BUILD --source REPO --version X.Y.Z --formbench BIN [--keep]
"""

import glob
import gzip
import os
import re
import shutil
import stat
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, finish, run, run_ok, scratch_folder  # noqa: E402

DOC = "usr/share/doc/formbench"
MAN_PAGE = "usr/share/man/man1/formbench.1.gz"
BROKEN = "formbench-broken"


def require_tools():
    missing = [f"{tool} (Debian package {package})" for tool, package in
               (("lintian", "lintian"), ("man", "man-db"), ("dpkg-deb", "dpkg")) if not shutil.which(tool)]
    try:
        import debian.changelog  # noqa: F401
        import debian.copyright  # noqa: F401
    except ImportError:
        missing.append("python3's debian module (Debian package python3-debian)")
    return check(not missing, "missing: " + ", ".join(missing) + " (scripts/setup.sh installs them)")


def broken_copy(deb, tmp):
    """The package renamed formbench-broken, without copyright and changelog.gz."""
    root = os.path.join(tmp, "broken")
    run_ok(["dpkg-deb", "-R", deb, root])
    for name in ("copyright", "changelog.gz"):
        os.remove(os.path.join(root, DOC, name))
    control = os.path.join(root, "DEBIAN", "control")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(re.sub(r"^Package: formbench$", f"Package: {BROKEN}", text, flags=re.MULTILINE))
    md5sums = os.path.join(root, "DEBIAN", "md5sums")
    with open(md5sums) as f:
        kept = [line for line in f if not re.search(r" %s/(copyright|changelog\.gz)$" % DOC, line.rstrip("\n"))]
    with open(md5sums, "w") as f:
        f.writelines(kept)
    out = os.path.join(tmp, f"{BROKEN}.deb")
    run_ok(["dpkg-deb", "-b", "--root-owner-group", root, out])
    return out


def check_lintian(deb, broken):
    """One lintian run over both packages: the real one clean of errors and warnings, the broken
    copy with the two errors it must have."""
    proc = run(["lintian", "--display-info", "--no-tag-display-limit", deb, broken])
    tags = re.findall(r"^([EWIPX]): (\S+): (\S+)(.*)$", proc.stdout, re.MULTILINE)
    print("lintian on the package:")
    for level, package, tag, context in tags:
        if package == "formbench":
            print(f"  {level}: {package}: {tag}{context}")
    stray = [line for line in proc.stdout.splitlines() if line and not re.match(r"^[EWIPXN]: ", line)]
    check(not stray, f"lintian printed lines that are not tags: {stray}")
    bad = [f"{level}: {tag}{context}" for level, package, tag, context in tags
           if package == "formbench" and level in "EW"]
    check(not bad, f"lintian reports errors or warnings on the package: {bad}")
    broken_errors = {tag for level, package, tag, _ in tags if package == BROKEN and level == "E"}
    check({"no-copyright-file", "no-changelog"} <= broken_errors,
          f"lintian did not find the copy without copyright and changelog broken: its errors {broken_errors}, "
          f"stdout {proc.stdout!r}, stderr {proc.stderr!r}")
    check(proc.returncode != 0, "lintian exited 0 on a package with errors")


def license_terms(text):
    """The licence's paragraphs from 'Redistribution and use' on, words only (layout aside)."""
    start = text.find("Redistribution and use")
    return " ".join(text[start:].split()) if start >= 0 else ""


def check_copyright(root, source):
    import debian.copyright
    path = os.path.join(root, DOC, "copyright")
    if not check(os.path.isfile(path), f"the package has no {DOC}/copyright"):
        return
    try:
        with open(path, encoding="utf-8") as f:
            copyright = debian.copyright.Copyright(f, strict=True)
    except Exception as e:  # the module's parse errors have no common base class
        check(False, f"{DOC}/copyright is not machine-readable (DEP-5): {e}")
        return
    check(copyright.header.upstream_name == "formbench", f"Upstream-Name is {copyright.header.upstream_name!r}")
    licences = {p.license.synopsis: p.license.text for p in copyright.all_license_paragraphs()}
    files = copyright.find_files_paragraph("lib/core/src/random.cpp")
    check(files is not None and files.license.synopsis == "BSD-3-Clause",
          "formbench's own files are not BSD-3-Clause in the copyright file")
    with open(os.path.join(source, "LICENSE")) as f:
        expected = license_terms(f.read())
    check(expected and license_terms(licences.get("BSD-3-Clause", "")) == expected,
          "the copyright file's BSD-3-Clause terms are not LICENSE's")
    whole = copyright.header.license.synopsis if copyright.header.license else ""
    for name in ("BSD-3-Clause", "MPL-2.0", "Expat"):
        check(name in whole.split(" and ") and name in licences,
              f"the copyright file lacks the licence {name} (whole package: {whole!r}; paragraphs {sorted(licences)})")


def check_changelog(root, version):
    import debian.changelog
    path = os.path.join(root, DOC, "changelog.gz")
    if not check(os.path.isfile(path), f"the package has no {DOC}/changelog.gz"):
        return
    with open(path, "rb") as f:
        header = f.read(10)
    flags, mtime = header[3], int.from_bytes(header[4:8], "little")
    check(header[:2] == b"\x1f\x8b" and not flags & 0x08 and mtime == 0,
          f"changelog.gz is not gzip -n (flags {flags:#x}, time stamp {mtime})")
    with gzip.open(path, "rt", encoding="utf-8") as f:
        changelog = debian.changelog.Changelog(f.read(), strict=True)
    check(str(changelog.version) == version and changelog.package == "formbench",
          f"changelog's latest entry is {changelog.package} {changelog.version}, the package formbench {version}")


def command_paths(formbench):
    """Every command path of the CLI: the subcommands of `formbench --help` and theirs."""
    def subcommands(*words):
        text = run_ok([formbench, *words, "--help"]).stdout
        section = text.split("\nSubcommands:\n", 1)
        return re.findall(r"^  ([a-z][a-z0-9-]*) ", section[1], re.MULTILINE) if len(section) == 2 else []
    paths = []
    for name in subcommands():
        paths.append(name)
        paths.extend(f"{name} {sub}" for sub in subcommands(name))
    return paths


def check_man_page(root, source, formbench):
    path = os.path.join(root, MAN_PAGE)
    if not check(os.path.isfile(path), f"the package has no {MAN_PAGE}"):
        return
    check(stat.S_IMODE(os.stat(path).st_mode) == 0o644, f"{MAN_PAGE} is not mode 0644")
    # As lintian's documentation/manual check renders it: warnings on, UTF-8, 80 columns.
    env = dict(os.environ, MANWIDTH="80", LC_ALL="C.UTF-8")
    warnings = run_ok(["man", "--warnings", "-E", "UTF-8", "-l", "-Tutf8", "-Z", path], env=env)
    check(not warnings.stderr.strip(), f"groff warns on the man page: {warnings.stderr}")
    text = run_ok(["man", "-l", path], env=dict(env, MAN_KEEP_FORMATTING="", MANPAGER="cat")).stdout
    text = re.sub(r".\x08", "", text)  # overstrike bold and underline
    paths = command_paths(formbench)
    check(len(paths) >= 8, f"formbench --help lists only {paths}")
    for command in paths:
        check(re.search(rf"^   formbench {command}$", text, re.MULTILINE),
              f"the man page has no section 'formbench {command}'")
    check("COMMANDS" in text and "EXIT STATUS" in text, "the man page lacks COMMANDS or EXIT STATUS")
    with open(os.path.join(source, "apps", "formbench", "run_cli.hpp")) as f:
        codes = re.findall(r"constexpr int kExit\w+ = (\d+);", f.read())
    check(len(codes) >= 7, f"run_cli.hpp defines only the exit codes {codes}")
    exit_status = text.split("EXIT STATUS", 1)[-1].split("\nCOMMANDS", 1)[0]
    for code in codes:
        check(re.search(rf"^       {code} ", exit_status, re.MULTILINE),
              f"the man page's EXIT STATUS lacks exit code {code} (apps/formbench/run_cli.hpp)")


def main():
    args = arguments("--build", "--source", "--version", "--formbench", keep=True)
    if not require_tools():
        return

    with scratch_folder("formbench-lintian-", args.keep) as tmp:
        run_ok(["cpack", "-G", "DEB", "--config", os.path.join(args.build, "CPackConfig.cmake"),
             "-B", os.path.join(tmp, "pkg")], cwd=args.build)
        debs = glob.glob(os.path.join(tmp, "pkg", "*.deb"))
        if not check(len(debs) == 1, f"cpack wrote {debs}, expected one .deb"):
            return
        root = os.path.join(tmp, "root")
        run_ok(["dpkg-deb", "-x", debs[0], root])
        check_lintian(debs[0], broken_copy(debs[0], tmp))
        check_copyright(root, args.source)
        check_changelog(root, args.version)
        check_man_page(root, args.source, args.formbench)
        plot_common = os.path.join(root, "usr", "share", "formbench", "scripts", "plot_common.py")
        check(os.path.isfile(plot_common) and not os.stat(plot_common).st_mode & 0o111,
              "plot_common.py (a module, not a script) is missing or executable in the package")


if __name__ == "__main__":
    main()
    finish()
