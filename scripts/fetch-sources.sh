#!/usr/bin/env bash
# Downloads and unpacks Debian 12's own source packages of the dependencies a self-contained or
# cross-compiled library carries inside it (SuiteSparse, tinyxml2), and the Godot 3 engine's source
# for its GDNative headers, pinned to the versions Debian 12 ships, through a private apt
# configuration: the machine's apt setup is neither read nor changed.
# Usage: fetch-sources.sh [CACHE_DIR [PACKAGE...]]: the bundled dependencies (suitesparse tinyxml2)
# unless PACKAGEs name others of the pinned list; prints nothing on success but the unpacked directories.
# A second run with the same cache downloads nothing.
set -euo pipefail
cache=${1:-${KJ_SOURCE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints/sources}}
# name=version of each package; the directory dpkg-source unpacks it into; the source package's
# name where it differs from the name asked for (godot3's source package is godot).
pinned=("suitesparse=1:5.12.0+dfsg-2 suitesparse-5.12.0+dfsg" "tinyxml2=9.0.0+dfsg-3.1 tinyxml2-9.0.0+dfsg"
  "godot3=3.2.3-stable-1 godot3-3.2.3-stable godot")
wanted=("${@:2}")
[ ${#wanted[@]} -gt 0 ] || wanted=(suitesparse tinyxml2)
for name in "${wanted[@]}"; do
  [[ " ${pinned[*]} " == *" $name="* ]] || { echo "fetch-sources: $name is not pinned here" >&2; exit 1; }
done

mkdir -p "$cache/apt/lists/partial" "$cache/apt/archives/partial" "$cache/apt/sources.list.d" "$cache/apt/preferences.d"
cat >"$cache/apt/sources.list" <<LIST
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main
LIST
cat >"$cache/apt/apt.conf" <<CONF
Dir::State "$cache/apt";
Dir::State::Lists "$cache/apt/lists";
Dir::State::status "/var/lib/dpkg/status";
Dir::Cache "$cache/apt";
Dir::Cache::archives "$cache/apt/archives";
Dir::Etc::SourceList "$cache/apt/sources.list";
Dir::Etc::SourceParts "$cache/apt/sources.list.d";
Dir::Etc::Preferences "$cache/apt/preferences";
Dir::Etc::PreferencesParts "$cache/apt/preferences.d";
APT::Sandbox::User "root";
CONF
export APT_CONFIG="$cache/apt/apt.conf"

for entry in "${pinned[@]}"; do
  read -r spec dir source <<<"$entry"
  [[ " ${wanted[*]} " == *" ${spec%%=*} "* ]] || continue
  if [ -f "$cache/$dir/.kj-unpacked" ]; then echo "$cache/$dir"; continue; fi
  if ! ls "$cache/apt/lists/"*Sources* >/dev/null 2>&1; then apt-get -qq update >&2; fi
  rm -rf "${cache:?}/$dir"
  version=${spec#*=}
  dsc="${source:-${spec%%=*}}_${version#*:}.dsc" # file names carry no epoch
  # apt checks the files against the signed index, so dpkg-source need not check the .dsc again.
  (cd "$cache" && apt-get -qq source --download-only "$spec" >&2 && dpkg-source -x --no-check "$dsc" "$dir" >/dev/null) 2>&1 |
    grep -v 'unsandboxed' >&2 || true
  [ -d "$cache/$dir" ] || { echo "fetch-sources: could not unpack $spec" >&2; exit 1; }
  touch "$cache/$dir/.kj-unpacked"
  echo "$cache/$dir"
done
