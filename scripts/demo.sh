#!/usr/bin/env bash
# Builds the library and runs the main job: delta19's validation and 1000 forward steps.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKJ_BUILD_TESTS=OFF >/dev/null
cmake --build "$here/build" --target kj_demo
"$here/build/examples/kj_demo" 1000
