#!/usr/bin/env bash
# The kj command on the shipped files: validate and sweep work on each, the fourbar sweep follows
# Freudenstein, a round trip through convert is the identity, and the exit codes tell failures apart.
set -euo pipefail
kj=$1 examples=$2 checker=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

expect_exit() {  # CODE COMMAND...
  local want=$1; shift
  set +e; "$@" >"$work/out" 2>"$work/err"; local got=$?; set -e
  if [ "$got" != "$want" ]; then echo "FAIL: exit $got (want $want): $*"; cat "$work/err"; exit 1; fi
}

for file in "$examples"/*.json; do
  "$kj" validate "$file" >/dev/null
  "$kj" validate --json "$file" | /usr/bin/python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["errors"] == 0 and r["mobility"] >= 1, r'
  "$kj" convert "$file" "$work/copy.json"
  cmp "$file" "$work/copy.json"
done
"$kj" sweep "$examples/fourbar.json" --drive ground_crank=60:420:2 --csv >"$work/fourbar.csv"
/usr/bin/python3 "$checker" "$work/fourbar.csv"
"$kj" sweep "$examples/gripper.json" --drive plunger_slide=30:10:0.5 --json | /usr/bin/python3 -c '
import json, math, sys
for line in sys.stdin:
    r = json.loads(line)
    assert r["report"]["converged"], r
    z, left, right = r["drive"], r["joint_values"][5], r["joint_values"][6]
    assert abs((right - left) - 2 * math.sqrt(50**2 - z**2)) < 1e-9, r  # jaw opening w = 2 sqrt(50^2 - z^2)
'
"$kj" sweep "$examples/delta19.json" --drive motor_0=0:30:5 >/dev/null

echo '{"joints": [{"type": "hinge"}]}' >"$work/bad.json"
expect_exit 3 "$kj" validate "$work/bad.json"
grep -q "/joints/0/type" "$work/err"
expect_exit 3 "$kj" validate "$work/missing.json"
expect_exit 2 "$kj" frobnicate
expect_exit 2 "$kj" solve "$examples/fourbar.json" --drive no_such_joint=3
expect_exit 2 "$kj" sweep "$examples/fourbar.json" --drive ground_crank=1:2:0
# The gripper pushed past its toggle (z = 0 at most 50 below the start): closest pose, exit 4.
expect_exit 4 "$kj" solve "$examples/gripper.json" --drive plunger_slide=90
echo "kj: all checks passed"
