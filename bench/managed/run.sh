#!/usr/bin/env bash
# Managed callers beside the native library, in one run: delta19 stepped along the trajectory of
# trajectory.h, and 100 of them a frame (drives set, one kj_solve_batch, every pose read), natively
# (kj_managed_native), through the C# binding under Mono and through the Python binding; then
# the garbage of 1000 Unity frames of SceneSolver over 100 mechanisms. Each program runs twice, in
# turn (native, C#, Python, native, C#, Python), so that the machine's drift falls on all three.
# Usage: bench/managed/run.sh BUILD_DIR (a release build with tests: build/)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$here/build}")
delta="$here/examples/mechanisms/delta19.json"
cmake --build "$build" --target kj_managed_native kj_csharp >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mcs -langversion:7 -warnaserror -nologo -r:"$build/tests/csharp/KinematicJoints.dll" -out:"$work/ManagedBench.exe" "$here/bench/managed/ManagedBench.cs"
export LD_LIBRARY_PATH="$build" MONO_PATH="$build/tests/csharp" KINEMATIC_JOINTS_LIBRARY="$build/libkinematic_joints.so" PYTHONPATH="$here/bindings/python"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; $(date -u '+%Y-%m-%d %H:%M UTC'); commit $(git -C "$here" rev-parse --short HEAD)"
for round in 1 2; do
  "$build/bench/kj_managed_native" "$delta"
  mono "$work/ManagedBench.exe" "$delta"
  /usr/bin/python3 "$here/bench/managed/managed_bench.py" "$delta"
done | tee "$work/lines"
echo
echo "| case | native median us | C# | C# - native | Python | Python - native |"
echo "| --- | ---: | ---: | ---: | ---: | ---: |"
awk '$2 != "garbage" { sum[$1 " " $2] += $3; n[$1 " " $2]++; cases[$2] = 1 }
     END { for (c in cases) {
             nat = sum["native " c] / n["native " c]; cs = sum["csharp " c] / n["csharp " c]; py = sum["python " c] / n["python " c];
             printf "| %s | %.2f | %.2f | %+.2f | %.2f | %+.2f |\n", c, nat, cs, cs - nat, py, py - nat } }' "$work/lines" | sort
echo "(each figure the mean of the two rounds' medians)"
grep "garbage" "$work/lines" | awk '{ printf "C# garbage over 1000 SceneSolver frames of 100 mechanisms: %s bytes, %s collections\n", $3, $4 }' | sort -u
