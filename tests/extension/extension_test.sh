#!/usr/bin/env bash
# A test-only true cost (spread) and method kind (follow) run through `formbench run`: the
# extended binary tabulates them; the shipped binary knows neither.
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
sed -i 's/follow.yaml, //' "$tmp/exp.yaml"
set +e
"$shipped" run "$tmp/exp.yaml" --quiet 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 2 ]] && grep -q "unknown true cost 'spread'" "$tmp/err" || fail "shipped binary accepted spread (exit $code)"
echo "extension test passed"
