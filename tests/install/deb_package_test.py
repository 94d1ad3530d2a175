#!/usr/bin/python3
"""Debian package test (CTest 'deb_package'): `cpack -G DEB` in the build folder, then the
package's fields, its contents and, unpacked with `dpkg-deb -x` into a scratch root, its binary
on the smoke experiment (tables equal to the committed baseline, tests/baselines/smoke) and one
of its plot scripts.

The library dependencies expected are not a list kept here: every shared library the built
binary links directly (readelf NEEDED, resolved by ldd) is looked up with `dpkg -S`, and its
package must be in Depends.
Usage: deb_package_test.py --build BUILD --source REPO --version X.Y.Z [--keep]
"""

import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, check_png, env_without_formbench, finish, run, run_ok, scratch_folder  # noqa: E402

SCRIPT_DEPENDS = ["python3", "python3-matplotlib", "python3-numpy", "python3-yaml"]
MUST_CONTAIN = ["./usr/bin/formbench", "./usr/share/formbench/configs/paper.yaml",
                "./usr/share/formbench/configs/methods/fp-aw.yaml", "./usr/share/formbench/environments/env1.yaml",
                "./usr/share/formbench/scripts/plot_tables.py", "./usr/share/formbench/scripts/sweep.sh",
                "./usr/share/formbench/scripts/slurm/submit.sh",
                "./usr/share/bash-completion/completions/formbench", "./usr/share/doc/formbench/tutorial.md",
                "./usr/share/doc/formbench/copyright", "./usr/share/doc/formbench/changelog.gz",
                "./usr/share/man/man1/formbench.1.gz"]


def linked_packages(binary):
    """Debian packages of the shared libraries the binary links directly (its NEEDED entries,
    resolved by ldd), e.g. libyaml-cpp0.7; their own dependencies come with those packages."""
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", run_ok(["readelf", "-d", binary]).stdout)
    check(needed, f"readelf found no NEEDED entries in {binary}")
    resolved = dict(re.findall(r"^\s*(\S+) => (/\S+)", run_ok(["ldd", binary]).stdout, re.MULTILINE))
    packages = {}
    for soname in needed:
        path = resolved.get(soname)
        if not check(path, f"ldd does not resolve {soname}"):
            continue
        owner = run(["dpkg", "-S", os.path.realpath(path)])
        if owner.returncode != 0:  # dpkg may know the file by its other (/lib vs /usr/lib) path
            owner = run(["dpkg", "-S", path])
        if check(owner.returncode == 0, f"no Debian package owns {path}"):
            packages[path] = owner.stdout.split(":")[0].strip()
    return packages


def main():
    args = arguments("--build", "--source", "--version", keep=True)

    with scratch_folder("formbench-deb-", args.keep) as tmp:
        cpack = run_ok(["cpack", "-G", "DEB", "--config", os.path.join(args.build, "CPackConfig.cmake"),
                     "-B", os.path.join(tmp, "pkg")], cwd=args.build)
        print(cpack.stdout, end="")
        debs = glob.glob(os.path.join(tmp, "pkg", "*.deb"))
        if not check(len(debs) == 1, f"cpack wrote {debs}, expected one .deb"):
            return
        deb = debs[0]
        check(os.path.basename(deb).startswith(f"formbench_{args.version}_"), f"package file name {deb}")

        fields = run_ok(["dpkg-deb", "-f", deb, "Package", "Version", "Depends", "Description"]).stdout
        print(fields, end="")
        check("Package: formbench\n" in fields, "Package is not formbench")
        check(f"Version: {args.version}\n" in fields, f"Version is not {args.version}")
        check("Description: " in fields and "formation" in fields, "no description")
        depends_line = next((line for line in fields.splitlines() if line.startswith("Depends:")), "")
        depends = {d.strip().split(" ")[0] for d in depends_line[len("Depends:"):].split(",")}
        linked = linked_packages(os.path.join(args.build, "apps", "formbench", "formbench"))
        check(any("ipopt" in p for p in linked.values()) and any("yaml-cpp" in p for p in linked.values()),
              f"the binary does not load Ipopt and yaml-cpp from Debian packages? {linked}")
        for lib, package in sorted(linked.items()):
            check(package in depends, f"Depends lacks {package} (owner of {lib}): {depends_line}")
        for package in SCRIPT_DEPENDS:
            check(package in depends, f"Depends lacks {package} (the figure scripts): {depends_line}")

        contents = run_ok(["dpkg-deb", "-c", deb]).stdout
        listed = {line.split()[-1] for line in contents.splitlines() if line.split()}
        for path in MUST_CONTAIN:
            check(path in listed, f"the package has no {path}")

        root = os.path.join(tmp, "root")
        run_ok(["dpkg-deb", "-x", deb, root])
        binary = os.path.join(root, "usr", "bin", "formbench")
        share = os.path.join(root, "usr", "share", "formbench")
        elsewhere = os.path.join(tmp, "elsewhere")
        os.makedirs(elsewhere)
        env = env_without_formbench()
        run_ok([binary, "run", os.path.join(share, "configs", "smoke.yaml"), "--out", "smoke", "--jobs", "2",
             "--quiet"], cwd=elsewhere, env=env)
        run_ok([binary, "compare", "smoke", os.path.join(args.source, "tests", "baselines", "smoke")],
            cwd=elsewhere, env=env)
        run_ok([os.path.join(share, "scripts", "plot_tables.py"), "smoke/tables.csv", "--out", "smoke.png"],
            cwd=elsewhere, env=env)
        check_png(os.path.join(elsewhere, "smoke.png"), "packaged plot_tables.py")


if __name__ == "__main__":
    main()
    finish()
