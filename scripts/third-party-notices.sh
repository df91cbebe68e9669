#!/usr/bin/env bash
# The notices a distributed plugin must carry for what is compiled into it (docs/licensing.md): the
# licence texts of SuiteSparse's AMD, COLAMD, CHOLMOD and SuiteSparse_config and of tinyxml2 from the
# source packages the plugins are built from, and those of Eigen, nlohmann-json and MinGW-w64's
# runtime (winpthreads, in the Windows plugin) from their Debian packages. Usage: third-party-notices.sh SOURCE_CACHE
set -euo pipefail
sources=$1
ss="$sources/suitesparse-5.12.0+dfsg"
section() { # title, file
  printf '\n## %s\n\n```\n' "$1"
  cat "$2"
  printf '```\n'
}
cat <<'HEAD'
# Third-party notices

The native plugins of kinematic-joints (Apache-2.0) carry, compiled in, the parts of these projects
listed below, under their own licences. CHOLMOD is LGPL-2.1+: its source, and the build that compiles
it in (scripts/fetch-sources.sh and cmake/Bundled.cmake of kinematic-joints), are public, so that a
user can rebuild the plugin with a changed CHOLMOD. libstdc++ and libgcc are linked statically under
the GCC Runtime Library Exception, which asks for no notice.
HEAD
section "SuiteSparse AMD 2.4 (BSD-3-Clause)" "$ss/AMD/Doc/License.txt"
section "SuiteSparse COLAMD 2.9 (BSD-3-Clause)" "$ss/COLAMD/Doc/License.txt"
section "SuiteSparse_config 5.12 (no licensing restrictions, as its README says)" <(grep -A1 '^License:' "$ss/SuiteSparse_config/README.txt")
section "SuiteSparse CHOLMOD 3.0, Core and Cholesky modules (LGPL-2.1+)" "$ss/CHOLMOD/Doc/License.txt"
section "GNU Lesser General Public License 2.1 (CHOLMOD)" "$ss/CHOLMOD/Core/lesser.txt"
section "tinyxml2 9.0 (Zlib)" "$sources/tinyxml2-9.0.0+dfsg/LICENSE.txt"
section "Eigen 3.4 (MPL-2.0; Debian's copyright file)" /usr/share/doc/libeigen3-dev/copyright
section "nlohmann-json 3.11 (MIT; Debian's copyright file)" /usr/share/doc/nlohmann-json3-dev/copyright
section "MinGW-w64 runtime and winpthreads, Windows plugin only (Debian's copyright file)" /usr/share/doc/mingw-w64-x86-64-dev/copyright
