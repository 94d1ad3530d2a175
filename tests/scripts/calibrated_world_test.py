#!/usr/bin/python3
"""The calibrated world's files are what results/calibration/round2/choice.json says (CTest
'calibrated_world'), so they cannot drift from the shipped method files or from the choice:
  - configs/methods/calibrated/X.yaml is configs/methods/X.yaml with the choice's overrides
    (FS's and AF's own keys; the Lyapunov controller's keys for FP-AW, FP and FS alike) and nothing else;
  - configs/study/calibrated-{paper,evaluation}.yaml are configs/study/{paper,evaluation}.yaml with
    the calibrated scenes, the calibrated method files, the choice's experiment keys, a name and an output;
  - environments/calibrated/*.yaml regenerate byte for byte from the choice's generator flags.
Usage: calibrated_world_test.py --formbench FORMBENCH --source REPO
"""

import copy
import json
import os
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, exit_code, fail  # noqa: E402

REPORTED = [(f"cenv{k}", 3100 + k, f"Calibrated-world environment {k} (reported)") for k in range(1, 5)]
EVALUATION = [(f"ceval{k:02d}", 3200 + k, f"Calibrated-world evaluation environment {k}: never used for the calibration")
              for k in range(1, 21)]


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def set_key(tree, dotted, value):
    *parents, leaf = dotted.split(".")
    for p in parents:
        tree = tree.setdefault(p, {})
    tree[leaf] = yaml.safe_load(value)


def main():
    args = arguments("--formbench", "--source")
    root = args.source
    choice = load(os.path.join(root, "results/calibration/round2/choice.json"))

    # Method files: the shipped ones plus the choice's keys.
    own = {"FS": [], "AF": []}
    for key in choice["method_overrides"]:
        method, rest = key[len("methods."):].split(".", 1)
        own[method].append(rest)
    shared = [k for k in own["FS"] if k.startswith("controller.")]  # the Lyapunov controller: every method that has it
    for file, keys in (("fp-aw.yaml", shared), ("fp.yaml", shared), ("fs.yaml", own["FS"]), ("af.yaml", own["AF"])):
        expected = copy.deepcopy(load(os.path.join(root, "configs/methods", file)))
        for k in keys:
            set_key(expected, *k.split("=", 1))
        actual = load(os.path.join(root, "configs/methods/calibrated", file))
        if actual != expected:
            fail(f"configs/methods/calibrated/{file} is not configs/methods/{file} with {keys}:\n"
                 f"  expected {json.dumps(expected, sort_keys=True)}\n  actual   {json.dumps(actual, sort_keys=True)}")

    # Study configs: today's report sets with the calibrated world.
    methods = [f"../methods/calibrated/{m}.yaml" for m in ("fp-aw", "fp", "fs", "af")]
    for name, base, scenes in (("calibrated-paper", "paper", REPORTED), ("calibrated-evaluation", "evaluation", EVALUATION)):
        expected = copy.deepcopy(load(os.path.join(root, "configs/study", base + ".yaml")))
        expected.update(name=f"study-{name}", output=f"../../results/study/{name}", methods=methods,
                        environments=[f"../../environments/calibrated/{s}.yaml" for s, _, _ in scenes])
        for k in choice["experiment_overrides"]:
            set_key(expected, *k.split("=", 1))
        actual = load(os.path.join(root, "configs/study", name + ".yaml"))
        if actual != expected:
            fail(f"configs/study/{name}.yaml differs from configs/study/{base}.yaml with the calibrated world:\n"
                 f"  expected {json.dumps(expected, sort_keys=True)}\n  actual   {json.dumps(actual, sort_keys=True)}")

    # Scenes: regenerated from the choice's generator flags.
    flags = [str(x) for k, v in sorted(choice["generator_flags"].items()) for x in (k, v)]
    committed = sorted(os.listdir(os.path.join(root, "environments/calibrated")))
    if committed != sorted(f"{s}.yaml" for s, _, _ in REPORTED + EVALUATION):
        fail(f"environments/calibrated/ holds {committed}")
    with tempfile.TemporaryDirectory(prefix="formbench-calibrated-test-") as tmp:
        for scene, seed, description in REPORTED + EVALUATION:
            out = os.path.join(tmp, scene + ".yaml")
            subprocess.run([args.formbench, "env", "generate", "--seed", str(seed), "--name", scene, "--description",
                            description + " (docs/calibration.md)", "--out", out] + flags,
                           check=True, capture_output=True)
            with open(out) as a, open(os.path.join(root, "environments/calibrated", scene + ".yaml")) as b:
                if a.read() != b.read():
                    fail(f"environments/calibrated/{scene}.yaml is not seed {seed} with {' '.join(flags)}")
    return exit_code("calibrated_world_test: ok")


if __name__ == "__main__":
    sys.exit(main())
