#!/usr/bin/env bash
# Makes the Godot addon as users install it: bindings/godot/addons/kinematic_joints with the three
# platforms' libraries (scripts/build-plugins.sh; built here if absent) in the bin folders its
# .gdnlib names (the Linux plugins under their soname, libkinematic_joints.so.0, which the GDNative
# library needs), and the notices of what is compiled into them, in
#   build-plugin/godot/addons/kinematic_joints
#   build-plugin/kinematic_joints-godot-VERSION.zip   (addons/kinematic_joints/..., as Godot's asset library expects)
#   build-plugin/godot/demo                           (the demo project with the addon: godot3 --path ...)
# It fails if the .gdnlib names a file the addon lacks.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
plugins="$here/build-plugin"
declare -A built=(
  [linux_x86_64/libkinematic_joints.so.0]="$plugins/linux-x86_64/libkinematic_joints.so"
  [linux_x86_64/libkinematic_joints_godot.so]="$plugins/linux-x86_64/libkinematic_joints_godot.so"
  [windows_x64/kinematic_joints.dll]="$plugins/windows-x86_64/bin/kinematic_joints.dll"
  [windows_x64/kinematic_joints_godot.dll]="$plugins/windows-x86_64/bin/kinematic_joints_godot.dll"
  [linux_arm64/libkinematic_joints.so.0]="$plugins/linux-arm64/libkinematic_joints.so"
  [linux_arm64/libkinematic_joints_godot.so]="$plugins/linux-arm64/libkinematic_joints_godot.so"
)
for library in "${built[@]}"; do
  [ -f "$library" ] || { "$here/scripts/build-plugins.sh" --no-tests; break; }
done
root="$plugins/godot"
addon="$root/addons/kinematic_joints"
rm -rf "$root"
mkdir -p "$root/addons"
cp -r "$here/bindings/godot/addons/kinematic_joints" "$addon"
rm -rf "$addon/.gitignore" "$addon/bin"
declare -A strip_tool=([windows_x64]=x86_64-w64-mingw32-strip [linux_x86_64]=strip [linux_arm64]=aarch64-linux-gnu-strip)
for target in "${!built[@]}"; do
  mkdir -p "$addon/bin/$(dirname "$target")"
  "${strip_tool[$(dirname "$target")]}" --strip-unneeded -o "$addon/bin/$target" "${built[$target]}"
done
cache=${KJ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints}
"$here/scripts/third-party-notices.sh" "$cache/sources" >"$addon/Third Party Notices.md"
godot_source=$("$here/scripts/fetch-sources.sh" "$cache/sources" godot3)
{
  echo
  echo "## Godot Engine's GDNative headers (MIT)"
  echo
  echo "The addon's library is compiled against the GDNative headers of Godot 3.2.3 (Debian 12's godot3"
  echo "source package); it carries their declarations, none of Godot's code."
  echo
  sed 's/^/    /' "$godot_source/LICENSE.txt"
} >>"$addon/Third Party Notices.md"

# Every library the .gdnlib names is in the addon.
missing=$(grep -oE 'res://addons/kinematic_joints/[^"]+' "$addon/kinematic_joints.gdnlib" | sort -u |
  while read -r path; do [ -f "$root/${path#res://}" ] || echo "$path"; done)
if [ -n "$missing" ]; then echo "pack-godot: the .gdnlib names files the addon lacks: $missing" >&2; exit 1; fi

demo="$root/demo"
cp -r "$here/bindings/godot/demo" "$demo"
mkdir -p "$demo/addons" "$demo/mechanisms"
cp -r "$addon" "$demo/addons/"
cp "$here/examples/mechanisms/delta19.json" "$here/tests/models/drake/legacy_loop_joint/Strandbeest.urdf" "$demo/mechanisms/"
cp "$here/tests/models/drake/legacy_loop_joint/LICENSE.TXT" "$demo/mechanisms/Strandbeest-LICENSE.txt"

version=$(sed -n 's/^version="\(.*\)"/\1/p' "$addon/plugin.cfg")
zip="$plugins/kinematic_joints-godot-$version.zip"
python3 - "$root" "$zip" <<'PY'
import os, sys, zipfile
root, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    for folder, _, files in sorted(os.walk(os.path.join(root, "addons"))):
        for name in sorted(files):
            path = os.path.join(folder, name)
            z.write(path, os.path.relpath(path, root))
PY
echo "packed $addon: $(find "$addon/bin" -type f | wc -l) libraries for 3 platforms; $zip"
