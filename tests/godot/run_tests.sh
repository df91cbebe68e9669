#!/usr/bin/env bash
# Runs the Godot addon's tests in the real engine, headless: tests/godot/project with the addon and
# the built libraries copied into WORK_DIR, then each test script under godot3-server, then the demo
# project (bindings/godot/demo) for 600 frames. A run passes when the engine exits 0, its last line
# says "0 failures" and Godot printed no script error and no leaked objects.
# Usage: run_tests.sh SOURCE_DIR WORK_DIR REFERENCE_PROGRAM (LIBRARY... | --addon ADDON_DIR)
#   LIBRARY...: the addon from the source tree with these libraries (the build's) in its Linux x86_64 bin
#   --addon ADDON_DIR: a packed addon as users get it (scripts/pack-godot.sh)
set -euo pipefail
source_dir=$1 work=$2 reference=$3
shift 3
godot=$(command -v godot3-server) || { echo "FAIL: godot3-server is not installed (scripts/install-deps.sh installs it)"; exit 1; }
project="$work/project"
rm -rf "$work"
mkdir -p "$work"
cp -r "$source_dir/tests/godot/project" "$project"
mkdir -p "$project/addons"
if [ "${1:-}" = --addon ]; then
  cp -r "$2" "$project/addons/kinematic_joints"
else
  cp -r "$source_dir/bindings/godot/addons/kinematic_joints" "$project/addons/"
  bin="$project/addons/kinematic_joints/bin/linux_x86_64"
  mkdir -p "$bin"
  cp -L "$@" "$bin/" # a soname link (libkinematic_joints.so.0) copied as the file it names
fi
cp "$source_dir/examples/mechanisms/delta19.json" "$project/"
"$reference" delta19 "$project/delta19.json" "$project/delta19_reference.bin" 1000
# Imported files (test_formats.gd) and the C library's JSON for each.
models="$source_dir/tests/models"
cp "$models/mujoco_menagerie/robotiq_2f85/2f85.xml" "$project/robotiq_2f85.xml"
cp "$models/drake/legacy_loop_joint/FourBar.urdf" "$project/drake_four_bar.urdf"
"$reference" import mjcf "$project/robotiq_2f85.xml" "$project/robotiq_2f85.expected.json"
"$reference" import urdf "$project/drake_four_bar.urdf" "$project/drake_four_bar.expected.json"

demo="$work/demo"
cp -r "$source_dir/bindings/godot/demo" "$demo"
mkdir -p "$demo/addons" "$demo/mechanisms"
cp -r "$project/addons/kinematic_joints" "$demo/addons/"
cp "$source_dir/examples/mechanisms/delta19.json" "$source_dir/tests/models/drake/legacy_loop_joint/Strandbeest.urdf" "$demo/mechanisms/"

status=0
for script in "$project"/test_*.gd "$demo/main.tscn" editor; do
  name=$(basename "$script")
  log="$work/${name%.*}.log"
  set +e
  # --fixed-fps: every physics frame is one engine iteration, with no waiting for the clock.
  if [ "$name" = editor ]; then
    # The editor itself (the server build has it), headless, with the probe plugin (addons/kj_editor_probe).
    HOME="$work" timeout 120 "$godot" -e --path "$project" -- --kj-editor-probe >"$log" 2>&1
  elif [ "$name" = main.tscn ]; then
    HOME="$work" timeout 120 "$godot" --path "$demo" --fixed-fps 60 -- --frames=600 >"$log" 2>&1
  else
    HOME="$work" timeout 120 "$godot" --path "$project" --fixed-fps 60 -s "res://$name" >"$log" 2>&1
  fi
  code=$?
  set -e
  last=$(grep -v '^\s*$' "$log" | grep -E 'failures' | tail -1 || true)
  missing=""
  expected="${script%.gd}.expected" # lines the engine's output must hold (errors the script provokes)
  if [ -f "$expected" ]; then
    while IFS= read -r line; do grep -qF -- "$line" "$log" || missing+="  missing from the output: $line"$'\n'; done <"$expected"
  fi
  if [ $code -ne 0 ] || [[ "$last" != *" 0 failures"* ]] || [ -n "$missing" ] || grep -qE 'SCRIPT ERROR|Parse Error|Failed to load|instances leaked' "$log"; then
    echo "FAIL: $name (exit $code)"
    cat "$log"
    printf '%s' "$missing"
    status=1
  else
    echo "ok: $name: $last"
  fi
done
exit $status
