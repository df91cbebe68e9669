#!/usr/bin/env bash
# The README's path to a first result: install the library, then build the README's own C program
# against the installed copy with pkg-config and with find_package, and run both.
set -euo pipefail
build=$1 program=$2 expected=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
pc=$(find "$work/prefix" -name kinematic_joints.pc -print -quit)
export PKG_CONFIG_PATH=$(dirname "$pc")
libdir=$(pkg-config --variable=libdir kinematic_joints)
# A static link takes Libs.private: each library there is one the shared library links, itself or
# through another it links (SuiteSparseQR, GPL, only in a build that opted in to it).
needed=$(ldd "$libdir/libkinematic_joints.so" | sed -n 's/^[[:space:]]*lib\([^.]*\)\.so.*/\1/p')
for lib in $(pkg-config --libs-only-l --static kinematic_joints | tr ' ' '\n' | sed -n 's/^-l//p'); do
  [ "$lib" = kinematic_joints ] && continue
  echo "$needed" | grep -qx "$lib" || { echo "kinematic_joints.pc: Libs.private lists -l$lib, which the library does not link"; exit 1; }
done
cc -std=c99 -Wall -Werror "$program" $(pkg-config --cflags --libs kinematic_joints) -Wl,-rpath,"$libdir" -o "$work/first"
out=$("$work/first")
[ "$out" = "$expected" ] || { echo "pkg-config build printed: $out"; exit 1; }
cmake -S "$(dirname "$0")/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DFIRST_SOURCE="$program" >/dev/null
cmake --build "$work/consumer" >/dev/null
out=$("$work/consumer/first")
[ "$out" = "$expected" ] || { echo "find_package build printed: $out"; exit 1; }
echo "ok: $out (pkg-config and find_package)"
