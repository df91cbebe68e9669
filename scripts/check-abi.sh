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
# The last release's dump: the newest abi-N.xml recorded (N may be below KJ_ABI_VERSION until the next
# release records its own).
recorded=$(ls "$here"/tests/abi/abi-*.xml 2>/dev/null | sed 's/.*abi-\([0-9]*\)\.xml/\1/' | sort -n | tail -1)
baseline_version=${recorded:-$version}
baseline=$here/tests/abi/abi-$baseline_version.xml
dump() { abidw --exported-interfaces-only --headers-dir "$headers" --drop-private-types --no-show-locs --no-corpus-path --no-comp-dir-path "$1"; }

if [ "$mode" = --record ]; then
  dump "$library" > "$here/tests/abi/abi-$version.xml"
  echo "recorded the ABI of KJ_ABI_VERSION $version in tests/abi/abi-$version.xml"
  exit 0
fi

# abidiff's exit status is a bit set: 1 error, 2 usage error, 4 ABI change, 8 incompatible change. It
# calls a moved or retyped struct field a change (4), not incompatible: any change that is not an
# addition (abi_changes_are_additions.py) counts as incompatible here. Returns 0, 4 (additions) or 8.
compare() {
  set +e
  abidiff --no-show-locs --fail-no-debug-info "$1" "$2" > "$3" 2>&1
  local status=$?
  set -e
  if (( status & 3 )); then echo "abidiff failed:"; cat "$3"; exit 1; fi
  if (( status & 8 )); then return 8; fi
  if (( status & 4 )); then
    python3 "$here/scripts/abi_changes_are_additions.py" < "$3" >> "$3" || return 8
    # A struct that grew is a new layout: compatible, but it moves KJ_ABI_VERSION.
    if grep -q "type size changed" "$3" && [ "${4:-$version}" -le "$baseline_version" ]; then
      echo "a struct grew but KJ_ABI_VERSION is still $baseline_version: bump it" >> "$3"
      return 8
    fi
    return 4
  fi
  return 0
}

# A copy of the dump with one change made by Python's XML library: remove a call, swap two fields'
# offsets, or append a field.
edited_dump() {
  python3 - "$baseline" "$1" "$2" <<'PY'
import copy, sys, xml.etree.ElementTree as ET
tree = ET.parse(sys.argv[1])
if sys.argv[3] == "remove-call":
    for parent in tree.iter():
        for child in list(parent):
            if child.get("name") == "kj_shutdown":
                parent.remove(child)
for struct in tree.iter("class-decl"):
    if struct.get("name") != "kj_assembly_report":
        continue
    members = struct.findall("data-member")
    if sys.argv[3] == "swap-fields":
        a, b = members[2], members[3]
        offset = a.get("layout-offset-in-bits")
        a.set("layout-offset-in-bits", b.get("layout-offset-in-bits"))
        b.set("layout-offset-in-bits", offset)
    elif sys.argv[3] == "append-field":
        size = int(struct.get("size-in-bits"))
        field = copy.deepcopy(members[-1])
        field.set("layout-offset-in-bits", str(size))
        field.find("var-decl").set("name", "appended")
        struct.append(field)
        struct.set("size-in-bits", str(size + 64))
tree.write(sys.argv[2])
PY
}

report=$(mktemp)
trap 'rm -f "$report" "$report.xml"' EXIT

if [ "$mode" = --self-test ]; then
  # The gate must refuse a removed call and two swapped fields, and let an appended field pass, but
  # only with KJ_ABI_VERSION moved past the dump's.
  for edit in remove-call:8 swap-fields:8 append-field:4 append-field-unbumped:8; do
    name=${edit%%:*} want=${edit##*:}
    edited_dump "$report.xml" "${name%-unbumped}"
    header_version=$((baseline_version + 1))
    [ "$name" = "${name%-unbumped}" ] || header_version=$baseline_version
    status=0; compare "$baseline" "$report.xml" "$report" "$header_version" || status=$?
    if [ "$status" -ne "$want" ]; then echo "the ABI gate judged '$name' wrongly ($status):"; cat "$report"; exit 1; fi
    echo "ok: $name is judged $([ "$status" = 8 ] && echo incompatible || echo compatible)"
  done
  exit 0
fi

if [ ! -f "$baseline" ]; then
  echo "KJ_ABI_VERSION $version has no recorded dump: incompatible changes are allowed until its release records one"
  exit 0
fi
status=0; compare "$baseline" "$library" "$report" || status=$?
case $status in
  0) echo "ok: the ABI of KJ_ABI_VERSION $version is unchanged" ;;
  4) echo "ok: additions to the ABI of KJ_ABI_VERSION $version:"; cat "$report" ;;
  8) echo "an incompatible ABI change without a new KJ_ABI_VERSION (still $version):"; cat "$report"
     echo "restore the layout, or bump KJ_ABI_VERSION in kj.h (docs/c-api.md, ABI rules)"; exit 1 ;;
esac
