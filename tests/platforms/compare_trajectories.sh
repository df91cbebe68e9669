#!/usr/bin/env bash
# The same trajectories give the same bits on Linux x86_64, Windows x64 (under Wine) and Linux arm64
# (under qemu): runs each plugin build's kj_trajectory_hashes and compares every line with the native one.
# Usage: compare_trajectories.sh PLUGIN_BUILDS_DIR (scripts/build-plugins.sh's build-plugin/).
set -euo pipefail
builds=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$builds/linux-x86_64/tests/kj_trajectory_hashes" >"$out/linux-x86_64"
wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
"$wine" "$builds/windows-x86_64/bin/kj_trajectory_hashes.exe" | tr -d '\r' >"$out/windows-x86_64"
qemu-aarch64 -L /usr/aarch64-linux-gnu "$builds/linux-arm64/tests/kj_trajectory_hashes" >"$out/linux-arm64"
status=0
for platform in windows-x86_64 linux-arm64; do
  if ! diff -u "$out/linux-x86_64" "$out/$platform" >"$out/diff"; then
    echo "$platform differs from linux-x86_64:"
    cat "$out/diff"
    status=1
  fi
done
[ $status = 0 ] && echo "$(wc -l <"$out/linux-x86_64") trajectories, the same bits on linux-x86_64, windows-x86_64 and linux-arm64:" &&
  awk '{print "  " $1 ": " $3 " steps, poses " $11}' "$out/linux-x86_64"
exit $status
