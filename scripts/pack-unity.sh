#!/usr/bin/env bash
# Makes bindings/unity a complete UPM package: the C# binding sources into Runtime/Binding, the three
# self-contained native plugins (scripts/build-plugins.sh; built here if absent) into
#   Plugins/Windows/x86_64/kinematic_joints.dll
#   Plugins/Linux/x86_64/libkinematic_joints.so
#   Plugins/Linux/arm64/libkinematic_joints.so
# the notices of what is compiled into them (Third Party Notices.md), and a .meta file beside every
# file and folder, the plugins' setting their platform and CPU.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
package="$here/bindings/unity"
plugins="$here/build-plugin"
declare -A built=(
  [Windows/x86_64/kinematic_joints.dll]="$plugins/windows-x86_64/bin/kinematic_joints.dll"
  [Linux/x86_64/libkinematic_joints.so]="$plugins/linux-x86_64/libkinematic_joints.so"
  [Linux/arm64/libkinematic_joints.so]="$plugins/linux-arm64/libkinematic_joints.so"
)
for library in "${built[@]}"; do
  [ -f "$library" ] || { "$here/scripts/build-plugins.sh" --no-tests; break; }
done
rm -rf "$package/Runtime/Binding" "$package/Plugins/Windows" "$package/Plugins/Linux" "$package/Third Party Notices.md"
find "$package" -name '*.meta' -delete
mkdir -p "$package/Runtime/Binding"
(cd "$here/bindings/csharp/KinematicJoints" && find . -name '*.cs' -exec cp --parents {} "$package/Runtime/Binding/" \;)
# Shipped without the static symbol table (the exported kj_* calls stay): about a fifth of the Linux
# libraries and half of the DLL. The builds keep theirs, for debugging.
declare -A strip_tool=([Windows/x86_64]=x86_64-w64-mingw32-strip [Linux/x86_64]=strip [Linux/arm64]=aarch64-linux-gnu-strip)
for target in "${!built[@]}"; do
  mkdir -p "$package/Plugins/$(dirname "$target")"
  "${strip_tool[$(dirname "$target")]}" --strip-unneeded -o "$package/Plugins/$target" "${built[$target]}"
done
cache=${KJ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints}
"$here/scripts/third-party-notices.sh" "$cache/sources" >"$package/Third Party Notices.md"
python3 "$here/scripts/unity_meta.py" "$package" >/dev/null
echo "packed $package: $(find "$package/Runtime/Binding" -name '*.cs' | wc -l) binding sources, 3 plugins, $(find "$package" -name '*.meta' | wc -l) .meta files"

# The tarball Unity's Package Manager installs ("Add package from tarball"): the package under package/.
version=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['version'])" "$package/package.json")
mkdir -p "$here/build-plugin"
tarball="$here/build-plugin/com.kinematicjoints.solver-$version.tgz"
tar -czf "$tarball" -C "$here/bindings" --exclude='Tests~' --transform 's,^unity,package,' unity
echo "tarball: $tarball ($(stat -c %s "$tarball") bytes)"
