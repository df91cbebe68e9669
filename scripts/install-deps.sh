#!/usr/bin/env bash
# Installs the Debian packages of dependencies.txt that are missing (as root, Debian 12).
# With no argument: the unmarked lines (build, demo, tests). With GROUP (e.g. fuzz): also "GROUP: package" lines.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
group=${1:-}
mapfile -t packages < <(grep -vE '^\s*(#|$)' "$here/dependencies.txt" | awk -v g="$group" '
  /^[a-z]+:/ { sub(/:$/, "", $1); if ($1 == g) print $2; next } { print $1 }')
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
