#!/usr/bin/env bash
# A longer differential run on random closed chains than the test command's: seeds FIRST:END
# (default 0:2000), against the minimal-coordinate reference. Prints mechanisms, steps and disagreements.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-0:2000}
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKJ_BUILD_TESTS=ON >/dev/null
cmake --build "$here/build" --target kj_random_mechanisms
"$here/build/tests/kj_random_mechanisms" --seeds "$seeds" --known "$here/tests/random/known_findings.txt" --verbose
