#!/usr/bin/env bash
# The kj command on the shipped files: validate and sweep work on each, the fourbar sweep follows
# Freudenstein, a round trip through convert is the identity, and the exit codes tell failures apart.
set -euo pipefail
kj=$1 examples=$2 checker=$3 models=$4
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
"$kj" sweep "$examples/fourbar.json" --drive ground_crank=60:420:2 --csv --velocities >"$work/fourbar.csv"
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

# Third-party models: each validates, converts to JSON that validates the same, and sweeps its driver.
sweep_model() {  # FILE DRIVE
  "$kj" validate --json "$1" 2>/dev/null >"$work/direct.json"
  "$kj" convert --lossy "$1" "$work/converted.json" 2>/dev/null
  "$kj" validate --json "$work/converted.json" >"$work/converted_report.json"
  /usr/bin/python3 - "$work/direct.json" "$work/converted_report.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for key in ("bodies", "joints", "loops", "mobility", "redundant_constraints"):
    assert a[key] == b[key], (key, a[key], b[key])
PY
  cp "$work/converted.json" "$work/model_$(basename "$1").json"
  "$kj" sweep "$1" --drive "$2" --csv 2>/dev/null >"$work/sweep.csv"
  test "$(grep -c ',1,' "$work/sweep.csv")" -ge 5
}
sweep_model "$models/mujoco_menagerie/ufactory_xarm7_hand/hand.xml" left_driver_joint=0:40:5
sweep_model "$models/mujoco_menagerie/robotiq_2f85/2f85.xml" right_driver_joint=0:20:4
"$kj" validate "$models/mujoco_menagerie/agility_cassie/cassie.xml" >/dev/null 2>&1  # qpos0 has its feet outside their ranges
# Cassie from its home keyframe (off its loops by up to 1.9 mm): a solve projects it, then the knee sweeps.
"$kj" solve "$models/mujoco_menagerie/agility_cassie/cassie.xml" --keyframe home >/dev/null 2>&1
"$kj" sweep "$models/mujoco_menagerie/agility_cassie/cassie.xml" --keyframe home --drive left-knee=-90:-100:-2 --csv 2>/dev/null >"$work/cassie.csv"
test "$(grep -c ',1,' "$work/cassie.csv")" -eq 6
expect_exit 2 "$kj" validate "$examples/fourbar.json" --keyframe home
sweep_model "$models/drake/legacy_loop_joint/FourBar.urdf" joint_0=17:150:5
if "$kj" validate "$models/drake/four_bar/four_bar.sdf" >/dev/null 2>&1; then
  sweep_model "$models/drake/four_bar/four_bar.sdf" joint_WA=0:0:1 || true  # open loop at zero: validate and convert only
  "$kj" validate "$models/example_robot_data/cassie_description/cassie_v2.sdf" >"$work/cassie_v2.txt"
  # The file's zero pose puts its four tarsus and foot joints outside their limits: said, not silent.
  test "$(grep -c "outside its limits -140.002 .. -35.002 deg" "$work/cassie_v2.txt")" -eq 4
  # Solving it says why the first solve fails and which of the four assembly brought inside their
  # limits, each alone, and which it found no pose for (its right plantar loop starts at a dead point).
  expect_exit 4 "$kj" solve "$models/example_robot_data/cassie_description/cassie_v2.sdf"
  grep -q "the first solve could not hold the file's pose: 4 joints start outside their limits; assembling" "$work/err"
  grep -q "(the loops close where they are, with joints outside their limits)" "$work/err"
  grep -q "assembly incomplete: 1 of 2 groups closed" "$work/err"  # the pelvis floats: each leg is a group
  grep -Eq "found no closed pose with these inside their limits, each tried alone \([0-9]+ starts\): right-tarsus-crank-joint \(at 0 deg, limits -140.002 .. -35.002 deg\), right-foot-op" "$work/err"
  grep -q "with each of these alone inside its limits, the loops close: left-tarsus-crank-joint, left-foot-op" "$work/err"
  # On a terminal (script gives the command one) the four trial assemblies are announced first.
  script -qec "$kj solve $models/example_robot_data/cassie_description/cassie_v2.sdf" /dev/null >"$work/tty.txt" || true
  grep -q "4 joints start outside their limits; assembling once for each of them alone ..." "$work/tty.txt"
  ! grep -q "assembling once for each" "$work/err"  # not when stderr is a file
fi
"$kj" validate "$models/drake/legacy_loop_joint/Strandbeest.urdf" >/dev/null
# The Strandbeest is open at zero: the first solve fails, kj assembles it on the branch inside the
# limits and walks two crank turns (the file's 12-digit pi allows 1e-8 mm, not 1e-10). Every step
# converges and each full turn brings every joint back, so it stayed on one branch.
# At the default tolerance the message says why it does not converge, and what to pass.
expect_exit 4 "$kj" sweep "$models/drake/legacy_loop_joint/Strandbeest.urdf" --drive joint_crossbar_crank=0:6:3 --csv
grep -q "closed every group, but not within the tolerance: 12 of 12 groups closed" "$work/err"
grep -Eq "the file's loops close only to [0-9.]+e-10 mm, above the tolerance of 1e-10 mm: .*; --tolerance 1e-09 accepts it" "$work/err"
"$kj" sweep "$models/drake/legacy_loop_joint/Strandbeest.urdf" --drive joint_crossbar_crank=0:720:3 --tolerance 1e-8 --csv \
  >"$work/strandbeest.csv" 2>"$work/strandbeest.err"
grep -q "assembly closed the loops: 12 of 12 groups" "$work/strandbeest.err"
/usr/bin/python3 - "$work/strandbeest.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 241 and all(r["converged"] == "1" for r in rows), [r["step"] for r in rows if r["converged"] != "1"]
names = [k for k in rows[0] if k not in ("step", "drive", "clamped_to", "converged", "iterations", "constraint_singularity") and "_error_" not in k]
for turn in (120, 240):
    for n in names:
        gap = math.remainder(float(rows[turn][n]) - float(rows[0][n]), 360.0)
        assert abs(gap) < 1e-6, (turn, n, gap)
PY

/usr/bin/python3 "$(dirname "$checker")/check_schema.py" "$(dirname "$examples")/../docs/kinematic-joints.schema.json" "$examples"/*.json "$work"/model_*.json

echo '{"joints": [{"type": "hinge"}]}' >"$work/bad.json"
expect_exit 3 "$kj" validate "$work/bad.json"
grep -q "/joints/0/type" "$work/err"
expect_exit 3 "$kj" validate "$work/missing.json"
# A configuration error: the four-bar with its coupler pinned too is anchored to two static bases.
/usr/bin/python3 -c '
import json, sys
m = json.load(open(sys.argv[1]))
next(b for b in m["bodies"] if b["name"] == "coupler")["fixed"] = True
json.dump(m, open(sys.argv[2], "w"))' "$examples/fourbar.json" "$work/two_bases.json"
expect_exit 3 "$kj" validate "$work/two_bases.json"
grep -q "error .*static bases" "$work/out"
expect_exit 2 "$kj" frobnicate
expect_exit 2 "$kj" solve "$examples/fourbar.json" --drive no_such_joint=3
expect_exit 2 "$kj" sweep "$examples/fourbar.json" --drive ground_crank=1:2:0
# The gripper pushed past its toggle (z = 0 at most 50 below the start): closest pose, exit 4.
expect_exit 4 "$kj" solve "$examples/gripper.json" --drive plunger_slide=90
# Long commands show progress on a terminal only: a sweep's bar, an explicit assembly's notice.
script -qec "$kj sweep $examples/fourbar.json --drive ground_crank=0:360:1 --csv" /dev/null | tr '\r' '\n' >"$work/tty.txt"
grep -q "\] 361/361" "$work/tty.txt"
script -qec "$kj solve $examples/fourbar.json --assemble" /dev/null >"$work/tty.txt"
grep -q "^kj: assembling ..." "$work/tty.txt"
"$kj" sweep "$examples/fourbar.json" --drive ground_crank=0:360:1 --csv 2>"$work/err" >/dev/null
test ! -s "$work/err"
# Residuals in their own units: the four-bar's rocker driven past its folded extreme (146.44 deg by
# the law of cosines) misses by degrees while its joints hold; no angle is printed as millimetres.
expect_exit 4 "$kj" solve "$examples/fourbar.json" --undrive ground_crank --drive rocker_ground=160
grep -Eq "^unreachable: largest errors: joints [0-9.e-]+ mm, [0-9.e-]+ deg; drives 0 mm, 13.6 deg;" "$work/out"
# convert writes JSON only, and drops nothing silently: the 2F-85's driver coupling is carried, a
# <weld> it cannot carry is named, and only --lossy writes the file without it.
expect_exit 2 "$kj" convert "$examples/fourbar.json" "$work/fourbar.urdf"
grep -q "OUT must end in .json, not .urdf" "$work/err"
test ! -e "$work/fourbar.urdf"
expect_exit 0 "$kj" convert "$models/mujoco_menagerie/robotiq_2f85/2f85.xml" "$work/2f85.json"
/usr/bin/python3 -c '
import json, sys
c = json.load(open(sys.argv[1]))["couplings"]
assert c == [{"type": "linear", "joint_a": "left_driver_joint", "joint_b": "right_driver_joint", "ratio": 1.0}], c
' "$work/2f85.json"
cat >"$work/welded.xml" <<'XML'
<mujoco><worldbody><body name="a"><joint name="p"/></body><body name="b"><joint name="q"/></body></worldbody>
<equality><weld body1="a" body2="b"/></equality></mujoco>
XML
expect_exit 3 "$kj" convert "$work/welded.xml" "$work/welded.json"
grep -q "weld" "$work/err" && grep -q -- "--lossy writes it anyway" "$work/err"
test ! -e "$work/welded.json"
expect_exit 0 "$kj" convert --lossy "$work/welded.xml" "$work/welded.json"
grep -q "written without it (--lossy)" "$work/err"

# A drive beyond its limits is marked as clamped in every output, never shown as met.
"$kj" solve "$examples/delta19.json" --drive motor_0=90 >"$work/clamped.txt"
grep -Eq "^motor_0 +revolute +75\.0+  driven, clamped to 75 \(asked 90\)" "$work/clamped.txt"
"$kj" solve "$examples/delta19.json" --drive motor_0=90 --json | /usr/bin/python3 -c '
import json, sys
j = {x["name"]: x for x in json.load(sys.stdin)["joints"]}
assert j["motor_0"]["clamped_to"] == 75 and j["motor_0"]["drive_request"] == 90, j["motor_0"]
assert "clamped_to" not in j["motor_1"], j["motor_1"]
'
"$kj" sweep "$examples/delta19.json" --drive motor_0=65:85:5 --csv >"$work/clamped.csv" 2>"$work/clamped.err"
/usr/bin/python3 - "$work/clamped.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["clamped_to"] for r in rows] == ["", "", "", "motor_0=75", "motor_0=75"], [r["clamped_to"] for r in rows]
assert all(abs(float(r["motor_0"]) - min(float(r["drive"]), 75.0)) < 1e-9 for r in rows), rows
PY
grep -q "in 2 of 5 steps a drive lay beyond its joint's limits and was clamped" "$work/clamped.err"
"$kj" sweep "$examples/delta19.json" --drive motor_0=70:80:10 2>/dev/null | grep -q "clamped: motor_0=75"

# Several drives swept together (and one held), a file drive cleared, poses and one JSON document.
"$kj" sweep "$examples/delta19.json" --drive motor_0=0:20:5 --drive motor_1=0:-20:5 --drive tcp_rot=10 --csv >"$work/two.csv"
/usr/bin/python3 - "$work/two.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 5 and all(r["converged"] == "1" for r in rows), rows
for r in rows:
    assert abs(float(r["motor_0"]) - float(r["drive"])) < 1e-9 and abs(float(r["motor_1"]) - float(r["drive:motor_1"])) < 1e-9, r
    assert abs(float(r["tcp_rot"]) - 10.0) < 1e-9, r
assert [float(r["drive:motor_1"]) for r in rows] == [0, -5, -10, -15, -20]
PY
expect_exit 2 "$kj" sweep "$examples/delta19.json" --drive motor_0=0:20:5 --drive motor_1=0:10:5
grep -q "takes 5 steps and --drive motor_1 3; drives swept together need the same number" "$work/err"
expect_exit 4 "$kj" sweep "$examples/fourbar.json" --drive rocker_ground=92:100:2
"$kj" sweep "$examples/fourbar.json" --undrive ground_crank --drive rocker_ground=92:100:2 --bodies --json >"$work/undriven.jsonl"
/usr/bin/python3 - "$work/undriven.jsonl" <<'PY'
import json, sys
steps = [json.loads(line) for line in open(sys.argv[1])]
assert len(steps) == 5 and all(s["report"]["converged"] for s in steps), steps
assert [round(s["joint_values"][3], 9) for s in steps] == [92, 94, 96, 98, 100], [s["joint_values"][3] for s in steps]
assert len({round(s["joint_values"][0], 6) for s in steps}) == 5, "the crank, no longer driven, follows the rocker"
assert [b["name"] for b in steps[0]["bodies"]] == ["frame", "crank", "coupler", "rocker"], steps[0]["bodies"]
PY
"$kj" sweep "$examples/fourbar.json" --drive ground_crank=60:80:10 --json-document | /usr/bin/python3 -c '
import json, sys
doc = json.load(sys.stdin)
assert [s["drive"] for s in doc["steps"]] == [60, 70, 80] and all(s["report"]["converged"] for s in doc["steps"]), doc
'
"$kj" sweep "$examples/fourbar.json" --drive ground_crank=60:80:10 --joints --bodies | grep -Eq "^ +rocker_ground +[0-9.]+$"

# Conflicting drives are named as such, and lead into no assembly search.
expect_exit 4 "$kj" solve "$examples/fourbar.json" --drive rocker_ground=60
grep -q "kj: 2 drives on a mechanism of mobility 1: 'ground_crank' and 'rocker_ground'; they conflict" "$work/err"
! grep -q "assembl" "$work/err"

# First contact: the version, a misspelt command, option or joint name, and kj info.
"$kj" --version | grep -Eq '^kj [0-9]+\.[0-9]+\.[0-9]+ \(kinematic-joints library [0-9.]+, ABI [0-9]+\)$'
expect_exit 2 "$kj" solv "$examples/fourbar.json"
grep -q "'solv' is not a kj command; did you mean 'solve'?" "$work/err"
expect_exit 2 "$kj" solve "$examples/fourbar.json" --drve ground_crank=3
grep -q "no option '--drve'; did you mean '--drive'?" "$work/err"
expect_exit 2 "$kj" sweep "$examples/fourbar.json" --drive ground_crank=0:10:5 --tolerence=1e-8
grep -q "no option '--tolerence'; did you mean '--tolerance'?" "$work/err"
expect_exit 2 "$kj" solve "$examples/fourbar.json" --drive grond_crank=3
grep -q "no joint is named 'grond_crank'; did you mean 'ground_crank'? (the joints: ground_crank, crank_coupler, coupler_rocker and rocker_ground)" "$work/err"
"$kj" info "$examples/fourbar.json" >"$work/info.txt"
grep -q "4 bodies, 4 joints" "$work/info.txt"
grep -Eq "^ +0  ground_crank +revolute +frame -> crank: 1 coordinate, driven at 60 deg$" "$work/info.txt"
"$kj" info "$examples/delta19.json" >"$work/info.txt"
grep -Eq "motor_1 +revolute +base -> arm_1: 1 coordinate, limits -45 \.\. 75 deg, driven at 0 deg$" "$work/info.txt"
grep -Eq "lower_0_a +spherical +rod_0_a -> platform: 3 coordinates$" "$work/info.txt"
# A joint with several coordinates is driven by NAME.COORDINATE: a sleeve on a shaft, its slide
# driven to 12 mm rises 12 mm; the joint named alone, or an unknown coordinate, lists its coordinates.
cat >"$work/sleeve.json" <<'JSON'
{"bodies": [{"name": "sleeve"}],
 "joints": [{"name": "shaft", "type": "cylindrical", "body_b": "sleeve", "axis_a": [0, 0, 1], "limits": {"slide": [-20, 20]}}]}
JSON
"$kj" solve "$work/sleeve.json" --drive shaft.slide=12 --drive shaft.angle=30 --json | /usr/bin/python3 -c '
import json, sys
r = json.load(sys.stdin)
assert r["report"]["converged"], r
assert abs(r["bodies"][0]["position"][2] - 12.0) < 1e-9, r
'
expect_exit 2 "$kj" solve "$work/sleeve.json" --drive shaft=5
grep -q "joint 'shaft' has several coordinates; name one: shaft.angle or shaft.slide" "$work/err"
expect_exit 2 "$kj" solve "$work/sleeve.json" --drive shaft.spin=5
grep -q "joint 'shaft' has no coordinate 'spin': shaft.angle or shaft.slide" "$work/err"
"$kj" sweep "$work/sleeve.json" --drive shaft.slide=0:30:10 --csv >"$work/sleeve.csv"
grep -q "shaft.slide=20" "$work/sleeve.csv"  # 30 mm is clamped to the slide's 20 mm limit
"$kj" info "$work/sleeve.json" >"$work/info.txt"
grep -Eq "shaft +cylindrical +world -> sleeve: 2 coordinates, slide limits -20 \.\. 20 mm$" "$work/info.txt"
# Every message gives a joint's value in its own unit, as the library's joint table says: a bead on
# a wire (point on line) held by a string at the one point outside the wire's limits, in mm.
cat >"$work/bead.json" <<'JSON'
{"bodies": [{"name": "bead", "position": [20, 0, 0]}],
 "joints": [{"name": "wire", "type": "point_on_line", "body_b": "bead", "axis_a": [1, 0, 0], "limits": [-5, 5], "value_at_assembly": 20},
            {"name": "string", "type": "distance", "body_b": "bead", "anchor_a": [20, 10, 0]}]}
JSON
"$kj" solve --assemble "$work/bead.json" >/dev/null 2>"$work/err" || true
grep -q "wire (at 20 mm, limits -5 .. 5 mm)" "$work/err" || { echo "FAIL: a slide's limits in mm:"; cat "$work/err"; exit 1; }
"$kj" info "$work/bead.json" >"$work/info.txt"
grep -Eq "wire +point_on_line +world -> bead: 4 coordinates, limits -5 \.\. 5 mm$" "$work/info.txt"
echo "kj: all checks passed"
