#!/usr/bin/env bash
# Makes bindings/unity a complete UPM package: the C# binding sources into Runtime/Binding and the
# native library of this machine into Plugins/<platform>. Run after a build (scripts/demo.sh or test.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
package="$here/bindings/unity"
library=$(ls "$here"/build/libkinematic_joints.so.*.*.* 2>/dev/null | head -n 1 || true)
[ -n "$library" ] || { echo "build the library first (scripts/test.sh or scripts/demo.sh)"; exit 1; }
rm -rf "$package/Runtime/Binding"
mkdir -p "$package/Runtime/Binding" "$package/Plugins/Linux/x86_64"
(cd "$here/bindings/csharp/KinematicJoints" && find . -name '*.cs' -exec cp --parents {} "$package/Runtime/Binding/" \;)
cp "$library" "$package/Plugins/Linux/x86_64/libkinematic_joints.so"
echo "packed $package: $(find "$package/Runtime/Binding" -name '*.cs' | wc -l) binding sources, $(basename "$library")"
