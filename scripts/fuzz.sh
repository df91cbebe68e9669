#!/usr/bin/env bash
# A fuzz campaign: scripts/fuzz.sh TARGET RUNS [libFuzzer options...]
#   TARGET: api_sequence, json, mjcf, urdf or sdformat; RUNS: executions (libFuzzer -runs).
# Builds the libFuzzer programs with clang in the campaign build (build-fuzz-campaign/: -O3, UBSan
# trapping, no ASan, libFuzzer's plain schedule: docs/reliability.md says why), or with KJ_FUZZ_ASAN=1
# under ASan + UBSan in build-fuzz/; seeds a working corpus from tests/fuzz/corpus,
# tests/fuzz/regressions and (file targets) the example files and tests/models, and runs until RUNS
# executions or a finding. Findings land in BUILD/findings/TARGET/; copy each into
# tests/fuzz/regressions/TARGET/ with its fix (the test command replays them under ASan + UBSan).
# KJ_FUZZ_MERGE=1 afterwards minimises the working corpus into tests/fuzz/corpus/TARGET (only inputs
# that add coverage, at most 4 KB each). The last line gives the piece's totals for the table.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: scripts/fuzz.sh TARGET RUNS [libFuzzer options]}
runs=${2:?usage: scripts/fuzz.sh TARGET RUNS [libFuzzer options]}
shift 2
"$here/scripts/install-deps.sh" fuzz

if [ "${KJ_FUZZ_ASAN:-0}" = 1 ]; then
  build=$here/build-fuzz
  configuration=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
  schedule=()
else
  build=$here/build-fuzz-campaign
  configuration=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O3 -g -DNDEBUG"
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O3 -g -DNDEBUG" -DKJ_FUZZ_CAMPAIGN=ON)
  schedule=(-entropic=0)
fi
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja "${configuration[@]}" -DKJ_BUILD_FUZZERS=ON \
  -DKJ_BUILD_TESTS=ON -DKJ_BUILD_BENCH=OFF -DKJ_BUILD_EXAMPLES=OFF -DKJ_BUILD_TOOLS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "kj_fuzz_$target"

work=$build/corpus/$target
findings=$build/findings/$target
mkdir -p "$work" "$findings" "$build/logs"
seeds=("$here/tests/fuzz/corpus/$target")
[ -d "$here/tests/fuzz/regressions/$target" ] && seeds+=("$here/tests/fuzz/regressions/$target")
case $target in
  json) seeds+=("$here/examples/mechanisms"); dict=json ;;
  mjcf) mapfile -t -O ${#seeds[@]} seeds < <(find "$here/tests/models" -name '*.xml' -printf '%h\n' | sort -u); dict=mjcf ;;
  urdf) mapfile -t -O ${#seeds[@]} seeds < <(find "$here/tests/models" -name '*.urdf' -printf '%h\n' | sort -u); dict=urdf ;;
  sdformat) mapfile -t -O ${#seeds[@]} seeds < <(find "$here/tests/models" -name '*.sdf' -printf '%h\n' | sort -u); dict=sdformat ;;
  api_sequence) dict= ;;
  *) echo "unknown target $target"; exit 2 ;;
esac
options=("${schedule[@]}" -runs="$runs" -detect_leaks=0 -timeout=20 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/")
[ -n "$dict" ] && options+=(-dict="$here/tests/fuzz/dict/$dict.dict")
[ "$target" = api_sequence ] && options+=(-max_len=512)

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
log=$build/logs/$target-$(date +%Y%m%d-%H%M%S).log
echo "campaign: $target, $runs executions; log $log"
start=$(date +%s)
commit=$(git -C "$here" rev-parse --short HEAD)
set +e
"$build/tests/fuzz/kj_fuzz_$target" "${options[@]}" "$@" "$work" "${seeds[@]}" 2>&1 | tee "$log" | grep -E '^#[0-9]+.*(pulse|DONE)|ERROR|invariant|SUMMARY|stat::'
status=${PIPESTATUS[0]}
set -e
seconds=$(( $(date +%s) - start ))
echo "exit $status after $seconds s; findings: $(find "$findings" -type f | wc -l) in $findings"
# The piece's row: inputs, seconds, coverage (edges, features), working corpus, commit, build. A piece
# stopped by hand (SIGINT) has no final statistics: its last status line stands for them.
last=$(grep -E '^#[0-9]+[[:space:]]' "$log" | tail -1 || true)
inputs=$(grep -oE 'number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "$last" | grep -oE '^#[0-9]+' | tr -d '#')
echo "piece: target=$target inputs=$inputs seconds=$seconds cov=$(echo "$last" | grep -oE 'cov: [0-9]+' | grep -oE '[0-9]+')" \
  "ft=$(echo "$last" | grep -oE 'ft: [0-9]+' | grep -oE '[0-9]+') corpus=$(ls "$work" | wc -l) commit=$commit build=$(basename "$build")"
if [ "${KJ_FUZZ_MERGE:-0}" = 1 ]; then
  minimised=$(mktemp -d)
  "$build/tests/fuzz/kj_fuzz_$target" -merge=1 -max_len=4096 "$minimised" "$work" >/dev/null 2>&1
  rm -rf "$here/tests/fuzz/corpus/$target" && mv "$minimised" "$here/tests/fuzz/corpus/$target"
  echo "corpus: $(ls "$here/tests/fuzz/corpus/$target" | wc -l) inputs in tests/fuzz/corpus/$target"
fi
exit "$status"
