#!/usr/bin/env bash
# Builds the self-contained native plugins and tests each where it runs (docs/platforms.md):
#   build-plugin/linux-x86_64   natively
#   build-plugin/windows-x86_64 MinGW-w64, tests under Wine
#   build-plugin/linux-arm64    aarch64-linux-gnu, tests under qemu-user
# then checks what each library needs at run time and exports, and that the three give the same
# trajectories bit for bit. Usage: build-plugins.sh [--no-tests] [PLATFORM ...] (default: all three).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
run_tests=1
platforms=()
for arg in "$@"; do
  case "$arg" in
    --no-tests) run_tests=0 ;;
    linux-x86_64 | windows-x86_64 | linux-arm64) platforms+=("$arg") ;;
    *) echo "build-plugins.sh: unknown argument '$arg' (platforms: linux-x86_64, windows-x86_64, linux-arm64)" >&2; exit 2 ;;
  esac
done
[ ${#platforms[@]} -gt 0 ] || platforms=(linux-x86_64 windows-x86_64 linux-arm64)
jobs=$(nproc)
cache=${KJ_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints}
"$here/scripts/fetch-sources.sh" "$cache/sources" >/dev/null
godot_include=$("$here/scripts/godot-headers.sh" "$cache/sources") # the Godot addon's library is built beside each plugin
export WINEPREFIX="$cache/wine" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="

# library_of PLATFORM [NAME]: the built kinematic_joints library, or NAME's (kinematic_joints_godot).
library_of() {
  local name=${2:-kinematic_joints}
  case "$1" in
    windows-x86_64) echo "$here/build-plugin/$1/bin/$name.dll" ;;
    *) echo "$here/build-plugin/$1/lib$name.so" ;;
  esac
}

# Run-time dependencies: the C runtime and the system's own libraries only (and, for the Godot
# addon's library, the kinematic_joints library beside it); exports: kj_* (the addon's: godot_*).
check_dependencies() {
  local platform=$1 name=${2:-kinematic_joints} library ours exported
  library=$(library_of "$platform" "$name")
  [ "$name" = kinematic_joints ] && ours='^$' exported='^(kj_|KJ_0$)' || ours='^(lib)?kinematic_joints\.(dll|so\.0)$' exported='^godot_'
  case "$platform" in
    windows-x86_64)
      needed=$(x86_64-w64-mingw32-objdump -p "$library" | awk '/DLL Name:/ {print $3}')
      extra=$(echo "$needed" | grep -viE '^(kernel32|msvcrt|user32|advapi32|ws2_32|ntdll|bcrypt)\.dll$' | grep -vE "$ours" || true)
      exports=$(x86_64-w64-mingw32-objdump -p "$library" | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' | awk 'NR > 1 && NF {print $NF}')
      ;;
    *)
      needed=$(readelf -d "$library" | awk '/NEEDED/ {gsub(/[\[\]]/, "", $5); print $5}')
      extra=$(echo "$needed" | grep -vE '^(libc\.so\.6|libm\.so\.6|libpthread\.so\.0|libdl\.so\.2|ld-linux-[a-z0-9-]+\.so\.[0-9]+)$' | grep -vE "$ours" || true)
      exports=$(readelf --dyn-syms -W "$library" | awk '$5 == "GLOBAL" && $7 != "UND" {print $8}' | sed 's/@.*//')
      ;;
  esac
  local stray
  stray=$(echo "$exports" | grep -vE "$exported" || true)
  echo "$platform: $name: $(stat -L -c %s "$library") bytes, needs: $(echo $needed), exports: $(echo "$exports" | grep -cE '^(kj|godot)_') calls"
  if [ -n "$extra" ]; then echo "$platform: $name needs libraries a user's machine lacks: $extra" >&2; exit 1; fi
  if [ -n "$stray" ]; then echo "$platform: $name exports more than it should: $stray" >&2; exit 1; fi
}

for platform in "${platforms[@]}"; do
  echo "== plugin $platform"
  toolchain=()
  case "$platform" in
    windows-x86_64) toolchain=(-DCMAKE_TOOLCHAIN_FILE="$here/cmake/toolchains/windows-x86_64-mingw.cmake") ;;
    linux-arm64) toolchain=(-DCMAKE_TOOLCHAIN_FILE="$here/cmake/toolchains/linux-arm64-gnu.cmake") ;;
  esac
  build="$here/build-plugin/$platform"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKJ_PLUGIN=ON -DKJ_SOURCE_CACHE="$cache/sources" -DKJ_GODOT_INCLUDE="$godot_include" \
    -DKJ_BUILD_TESTS=$([ $run_tests = 1 ] && echo ON || echo OFF) -DKJ_BUILD_TOOLS=OFF -DKJ_BUILD_BENCH=OFF "${toolchain[@]}" >/dev/null
  if [ $run_tests = 1 ]; then
    # The plugin's own test set: the tests that run on every platform (tests/CMakeLists.txt).
    cmake --build "$build" -j "$jobs" --target kinematic_joints kj_api_tests kj_core_tests kj_abi_test kj_dlopen_test kj_trajectory_hashes \
      kinematic_joints_godot kj_godot_load_test
    # Wine makes its prefix on first use; tests started side by side into a missing prefix race its
    # wineserver's startup (one saw "chdir to /tmp/wine-...: No such file" and failed). Made here once.
    if [ "$platform" = windows-x86_64 ]; then
      /usr/lib/wine/wine64 wineboot --init >/dev/null 2>&1
      /usr/lib/wine/wineserver -w
      # One wineserver for every test, running before they start: tests started side by side would
      # each start one, and a test that connects while another's server starts or exits has its
      # connection reset (seen once under load: "wine client error:0: recvmsg: Connection reset by
      # peer"). It exits by itself 60 s after the last test.
      /usr/lib/wine/wineserver -p60
    fi
    ctest --test-dir "$build" --output-on-failure -j "$jobs" -L platform
  else
    cmake --build "$build" -j "$jobs" --target kinematic_joints kinematic_joints_godot
  fi
  check_dependencies "$platform"
  check_dependencies "$platform" kinematic_joints_godot
done

if [ $run_tests = 1 ] && [ ${#platforms[@]} -eq 3 ]; then
  echo "== the same trajectories on the three platforms"
  bash "$here/tests/platforms/compare_trajectories.sh" "$here/build-plugin"
fi
