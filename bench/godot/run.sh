#!/usr/bin/env bash
# The Godot addon's per-frame cost (bench_frames.gd) in godot3-server, with kj_bench's delta19 and
# batch figures measured in the same run. Usage: bench/godot/run.sh [BUILD_DIR] (default build, made
# by scripts/test.sh with the addon's library). Never run it beside a fuzz campaign.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
work="$build/godot-bench"
rm -rf "$work"
mkdir -p "$work/addons"
cp -r "$here/bindings/godot/addons/kinematic_joints" "$work/addons/"
mkdir -p "$work/addons/kinematic_joints/bin/linux_x86_64"
cp -L "$build/libkinematic_joints_godot.so" "$build/libkinematic_joints.so.0" "$work/addons/kinematic_joints/bin/linux_x86_64/"
cp "$here/examples/mechanisms/delta19.json" "$here/bench/godot/bench_frames.gd" "$work/"
printf 'config_version=4\n\n[application]\n\nconfig/name="kinematic-joints bench"\n' >"$work/project.godot"
echo "machine: $(nproc) cores, $(uname -m), $(date -u +%Y-%m-%d)"
echo "| case | median us per frame in Godot | median us in the library's solves | |"
echo "| --- | ---: | ---: | --- |"
HOME="$work" godot3-server --path "$work" -s res://bench_frames.gd 2>&1 | grep -E '^\||FAIL'
if [ -x "$build/bench/kj_bench" ]; then
  echo "kj_bench, the same machine, right after:"
  "$build/bench/kj_bench" | grep -E 'delta19_forward|batch100_delta19'
fi
