#!/usr/bin/env bash
# The ABI gate: compares LIBRARY (a build with debug information) with the dump of the last release
# in tests/abi/abi-N.xml, N being KJ_ABI_VERSION. An incompatible change fails unless KJ_ABI_VERSION
# moved; compatible additions pass. At a release, `scripts/check-abi.sh LIBRARY --record` writes the dump.
#   scripts/check-abi.sh LIBRARY [--record | --self-test]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
library=${1:?usage: scripts/check-abi.sh LIBRARY [--record | --self-test]}
mode=${2:-}
headers=$here/include/kinematic_joints
version=$(awk '$1 == "#define" && $2 == "KJ_ABI_VERSION" { print $3 }' "$headers/kj.h")
baseline=$here/tests/abi/abi-$version.xml
dump() { abidw --headers-dir "$headers" --no-corpus-path --no-comp-dir-path "$1"; }

if [ "$mode" = --record ]; then
  dump "$library" > "$baseline"
  echo "recorded the ABI of KJ_ABI_VERSION $version in ${baseline#$here/}"
  exit 0
fi

# abidiff's exit status is a bit set: 1 error, 2 usage error, 4 ABI change, 8 incompatible ABI change.
compare() {
  set +e
  abidiff --headers-dir2 "$headers" "$1" "$2" > "$3" 2>&1
  local status=$?
  set -e
  if (( status & 3 )); then echo "abidiff failed:"; cat "$3"; exit 1; fi
  return $(( status & 8 ? 8 : status & 4 ? 4 : 0 ))
}

report=$(mktemp)
trap 'rm -f "$report" "$report.xml"' EXIT

if [ "$mode" = --self-test ]; then
  # The gate must see a removed call as incompatible: the baseline against itself without kj_shutdown.
  grep -v "'kj_shutdown'" "$baseline" > "$report.xml"
  status=0; compare "$baseline" "$report.xml" "$report" || status=$?
  if [ "$status" -ne 8 ]; then echo "the ABI gate did not flag a removed call as incompatible:"; cat "$report"; exit 1; fi
  echo "ok: a removed call is flagged as an incompatible change"
  exit 0
fi

if [ ! -f "$baseline" ]; then
  echo "KJ_ABI_VERSION $version has no recorded dump: incompatible changes are allowed until its release records one"
  exit 0
fi
status=0; compare "$baseline" "$library" "$report" || status=$?
case $status in
  0) echo "ok: the ABI of KJ_ABI_VERSION $version is unchanged" ;;
  4) echo "ok: compatible additions to the ABI of KJ_ABI_VERSION $version:"; cat "$report" ;;
  8) echo "an incompatible ABI change without a new KJ_ABI_VERSION (still $version):"; cat "$report"
     echo "restore the layout, or bump KJ_ABI_VERSION in kj.h (docs/c-api.md, ABI rules)"; exit 1 ;;
esac
