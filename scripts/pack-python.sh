#!/usr/bin/env bash
# The Python wheels that run on any machine of their platform, one per self-contained plugin
# (scripts/build-plugins.sh; built here if absent), in build-plugin/python/:
#   kinematic_joints-VERSION-py3-none-manylinux_2_G_x86_64.whl   (Linux x86_64)
#   kinematic_joints-VERSION-py3-none-manylinux_2_G_aarch64.whl  (Linux arm64)
#   kinematic_joints-VERSION-py3-none-win_amd64.whl              (Windows x64)
# The binding is ctypes, so a wheel fits any Python 3 (py3-none); each carries its platform's plugin,
# which needs nothing but the C runtime, and the notices of what is compiled into it. G is the newest
# glibc symbol version the Linux library asks for (docs/bindings.md): tests/python/check_wheel.py checks
# every wheel's tag against its library.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
plugins="$here/build-plugin"
python=/usr/bin/python3
declare -A library=(
  [linux-x86_64]="$plugins/linux-x86_64/libkinematic_joints.so"
  [linux-arm64]="$plugins/linux-arm64/libkinematic_joints.so"
  [windows-x86_64]="$plugins/windows-x86_64/bin/kinematic_joints.dll"
)
for file in "${library[@]}"; do
  [ -f "$file" ] || { "$here/scripts/build-plugins.sh" --no-tests; break; }
done
declare -A packaged_name=([linux-x86_64]=libkinematic_joints.so.0 [linux-arm64]=libkinematic_joints.so.0 [windows-x86_64]=kinematic_joints.dll)
declare -A strip_tool=([linux-x86_64]=strip [linux-arm64]=aarch64-linux-gnu-strip [windows-x86_64]=x86_64-w64-mingw32-strip)

out="$plugins/python"
rm -rf "$out"
mkdir -p "$out"
cache=${KJ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints}
notices_dir=$(mktemp -d)
trap 'rm -rf "$notices_dir"' EXIT
notices="$notices_dir/THIRD_PARTY_NOTICES.md"
"$here/scripts/third-party-notices.sh" "$cache/sources" >"$notices"

for platform in linux-x86_64 linux-arm64 windows-x86_64; do
  tag=$("$python" "$here/tests/python/check_wheel.py" --platform-tag "${library[$platform]}")
  "$here/scripts/make-wheel.sh" --tag "$tag" --strip "${strip_tool[$platform]}" "$out" "${library[$platform]}" "${packaged_name[$platform]}" \
    "$notices" >/dev/null
done
ls "$out"/*.whl | while read -r wheel; do echo "packed $(basename "$wheel"): $(stat -c %s "$wheel") bytes"; done
