#!/usr/bin/env bash
# One Python wheel of the binding carrying one native library: the package from bindings/python
# staged with LIBRARY inside it as AS_NAME (and each EXTRA file beside it), built by pip without an
# index into OUT_DIR. Every wheel the project makes comes through here: the system
# build's (cmake target python_wheel), the plugins' (scripts/pack-python.sh) and the ones
# tests/python/test_wheels.sh makes to see its check refuse them.
# Usage: make-wheel.sh [--tag PLATFORM_TAG] [--strip TOOL] OUT_DIR LIBRARY AS_NAME [EXTRA...]
#   --tag: the wheel's platform tag (default: this machine's, as setup.py's bdist_wheel names it);
#   --strip: a strip program that copies the library without what linking no longer needs.
# Prints the wheel's path.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
tag="" strip_tool=""
while [ $# -gt 0 ]; do
  case $1 in
    --tag) tag=$2; shift 2 ;;
    --strip) strip_tool=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 3 ] || { echo "usage: make-wheel.sh [--tag TAG] [--strip TOOL] OUT_DIR LIBRARY AS_NAME [EXTRA...]" >&2; exit 2; }
out=$1 library=$2 as_name=$3
shift 3
python=/usr/bin/python3
[ -x "$python" ] || python=python3
source="$here/bindings/python"

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
cp "$source/pyproject.toml" "$source/setup.py" "$source/README.md" "$stage/"
cp -r "$source/kinematic_joints" "$stage/"
rm -rf "$stage/kinematic_joints/__pycache__"
if [ -n "$strip_tool" ]; then
  "$strip_tool" --strip-unneeded -o "$stage/kinematic_joints/$as_name" "$library"
else
  cp "$library" "$stage/kinematic_joints/$as_name"
fi
for extra in "$@"; do cp "$extra" "$stage/kinematic_joints/"; done

mkdir -p "$out" "$stage/dist"
KJ_WHEEL_PLATFORM=$tag "$python" -m pip wheel --quiet --no-build-isolation --no-deps --no-index --wheel-dir "$stage/dist" "$stage" >&2
wheel=$(ls "$stage"/dist/kinematic_joints-*.whl)
mv -f "$wheel" "$out/"
echo "$(cd "$out" && pwd)/$(basename "$wheel")"
