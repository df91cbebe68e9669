#!/usr/bin/env bash
# The plugins as the Unity package ships them (stripped by scripts/pack-unity.sh) still load and work:
# each platform's loader harness (dlopen, or LoadLibrary under Wine, or under qemu) resolves every call
# of kj.h in the packed file and runs its four-bar; and the C# binding's tests load the packed Linux
# x86_64 plugin by its DllImport name. Usage: load_packed_plugins.sh REPOSITORY
set -euo pipefail
here=$1
package="$here/bindings/unity/Plugins"
header="$here/include/kinematic_joints/kj.h"
builds="$here/build-plugin"
cache=${KJ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints}
export WINEPREFIX="$cache/wine" WINEDEBUG=-all
wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
status=0
load() { # label, loader command...
  local label=$1 out
  shift
  if out=$("$@" 2>&1); then echo "$label: $(echo "$out" | tr -d '\r' | tail -n 1)"; else echo "$label failed:"; echo "$out"; status=1; fi
}
load "Linux x86_64" "$builds/linux-x86_64/tests/kj_dlopen_test" "$package/Linux/x86_64/libkinematic_joints.so" "$header"
load "Windows x64" "$wine" "$builds/windows-x86_64/bin/kj_dlopen_test.exe" "$package/Windows/x86_64/kinematic_joints.dll" "$header"
load "Linux arm64" qemu-aarch64 -L /usr/aarch64-linux-gnu "$builds/linux-arm64/tests/kj_dlopen_test" "$package/Linux/arm64/libkinematic_joints.so" "$header"
# C#'s DllImport("kinematic_joints") against the packed Linux x86_64 plugin, as Mono (Unity's Linux
# Editor runtime) resolves it: the binding's own tests, when the release build has built them.
csharp="$here/build/tests/csharp"
if command -v mono >/dev/null && [ -f "$csharp/KinematicJointsTests.exe" ]; then
  load "C# on Linux x86_64" env LD_LIBRARY_PATH="$package/Linux/x86_64" MONO_PATH="$csharp" \
    mono "$csharp/KinematicJointsTests.exe" "$here/build/tests/abi_layout.txt"
fi
exit $status
