#!/usr/bin/env bash
# A test-only true cost (spread), method kind (follow) and basis function (centroid), registered
# from a library (src/, CMakeLists.txt), run through `formbench run` and `formbench trial`: the
# extended binary tabulates them and plans with the basis; the shipped binary knows none of them.
set -euo pipefail
extended=$1 shipped=$2 root=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$tmp/follow.yaml" <<YAML
name: Follow
kind: follow
follow: {speed_fraction: 0.5}
YAML
cat > "$tmp/exp.yaml" <<YAML
name: extension
seed: 3
steps: 120
trials: 2
environments: [$root/environments/env1.yaml]
methods: [follow.yaml, $root/configs/methods/fs.yaml]
true_costs: [protection, spread]
output: out
YAML

"$extended" run "$tmp/exp.yaml" --jobs 2 --quiet || fail "extended run failed"
grep -q '^spread,env1,Follow,' "$tmp/out/tables.csv" || fail "no spread row for Follow in tables.csv"
grep -q '^spread,env1,FS,' "$tmp/out/tables.csv" || fail "no spread row for FS in tables.csv"
grep -q '"spread"' "$tmp/out/runs/env1__Follow__all__t0.json" || fail "run record has no spread mean"
python3 - "$tmp/out/runs/env1__Follow__all__t1.json" <<'PY' || fail "Follow record is not what the method did"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["status"] == "ok", r
assert r["method_summary"] == {"steps": 120}, r["method_summary"]
assert r["means"]["spread"] > 0, r["means"]
PY
# A planner whose surrogate has the new basis function beside a built-in one.
cat > "$tmp/centroid.yaml" <<YAML
name: Centroid
kind: fp
planner:
  basis: [{name: proximity}, {name: centroid}]
  adam: {learning_rate: 0.005, iterations: 20}
static_weights: {weights: [0.5, 0.5]}
YAML
"$extended" trial --env "$root/environments/env1.yaml" --method "$tmp/centroid.yaml" --steps 40 > "$tmp/centroid.json" \
  || fail "a trial planning with the centroid basis failed"
python3 - "$tmp/centroid.json" <<'PY' || fail "the centroid trial is not what was asked"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["status"] == "ok", r
assert r["method"] == "Centroid", r
PY

"$extended" trial --env "$root/environments/env1.yaml" --method "$tmp/follow.yaml" --steps 50 \
  --trace "$tmp/trace.csv" --brief | grep -q 'spread' || fail "brief report lacks spread"
head -1 "$tmp/trace.csv" | grep -q ',speed_fraction,protection,protection_raw,obstacle,violation,obstacle_within_radius,obstacle_nearest,spread$' \
  || fail "trace columns: $(head -1 "$tmp/trace.csv")"

# The shipped binary has neither: both are refused as input errors.
set +e
"$shipped" trial --env "$root/environments/env1.yaml" --method "$tmp/follow.yaml" --steps 5 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 2 ]] && grep -q "kind" "$tmp/err" || fail "shipped binary accepted kind follow (exit $code)"
set +e
"$shipped" trial --env "$root/environments/env1.yaml" --method "$tmp/centroid.yaml" --steps 5 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 2 ]] && grep -q "centroid" "$tmp/err" || fail "shipped binary accepted basis centroid (exit $code: $(cat "$tmp/err"))"
sed -i 's/follow.yaml, //' "$tmp/exp.yaml"
set +e
"$shipped" run "$tmp/exp.yaml" --quiet 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 2 ]] && grep -q "unknown true cost 'spread'" "$tmp/err" || fail "shipped binary accepted spread (exit $code)"
"$extended" completion bash > "$tmp/completion"
grep -q '^_formbench_basis_functions=".* centroid"$' "$tmp/completion" \
  || fail "the extended binary's completion does not list the centroid basis"
echo "extension test passed"
