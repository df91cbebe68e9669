#!/usr/bin/env bash
# Builds everything and runs the whole test suite twice, a release build (with the Godot addon, run in
# the engine) and ASan + UBSan, between them the native plugins for three platforms with their tests
# (scripts/build-plugins.sh) and the Unity package, Godot addon and Python wheels made from them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
jobs=$(nproc)

echo "== release build and tests (with the Godot addon's library, its tests run in godot3-server)"
godot_include=$("$here/scripts/godot-headers.sh")
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKJ_BUILD_TESTS=ON -DKJ_GODOT_INCLUDE="$godot_include" >/dev/null
cmake --build "$here/build" -j "$jobs"
ctest --test-dir "$here/build" --output-on-failure -j "$jobs"

echo "== the shared library exports only kj_*"
extra=$(nm -D --defined-only "$here/build/libkinematic_joints.so" | awk '{print $NF}' | grep -vE '^(kj_|KJ_0$)' || true)
if [ -n "$extra" ]; then echo "unexpected exports: $extra"; exit 1; fi
echo "ok"

echo "== the self-contained native plugins: Linux x86_64, Windows x64 (under Wine), Linux arm64 (under qemu)"
"$here/scripts/build-plugins.sh"
echo "== the Unity package with the three plugins"
"$here/scripts/pack-unity.sh"
python3 "$here/tests/unity/check_package.py" "$here/bindings/unity"
bash "$here/tests/unity/load_packed_plugins.sh" "$here"

echo "== the Godot addon with the three plugins, run in godot3-server as packed"
"$here/scripts/pack-godot.sh"
bash "$here/tests/godot/run_tests.sh" "$here" "$here/build-plugin/godot-tests" "$here/build/bindings/godot/kj_godot_reference" \
  --addon "$here/build-plugin/godot/addons/kinematic_joints"

echo "== the Python wheels with the three plugins, the x86_64 one tested in a fresh venv"
"$here/scripts/pack-python.sh"
bash "$here/tests/python/test_wheels.sh" "$here" "$here/build-plugin/python" "$here/build"

echo "== sanitizer build (ASan + UBSan) and tests"
cmake -S "$here" -B "$here/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKJ_SANITIZE=ON -DKJ_BUILD_TESTS=ON >/dev/null
cmake --build "$here/build-asan" -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$here/build-asan" --output-on-failure -j "$jobs"

echo "== ThreadSanitizer: engine threads on distinct mechanisms beside a batch"
cmake -S "$here" -B "$here/build-tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKJ_SANITIZE_THREAD=ON \
  -DKJ_BUILD_BENCH=OFF -DKJ_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$here/build-tsan" -j "$jobs" --target kj_threads_test
TSAN_OPTIONS=halt_on_error=1 "$here/build-tsan/tests/kj_threads_test"
