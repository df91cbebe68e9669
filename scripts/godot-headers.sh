#!/usr/bin/env bash
# Makes the GDNative headers of Godot 3.2.3 from Debian 12's own godot3 source package, which holds
# them under modules/gdnative/include but not the generated gdnative_api_struct.gen.h: that is written
# here by the package's own generator (modules/gdnative/gdnative_builders.py) from its
# gdnative_api.json. Usage: godot-headers.sh [CACHE_DIR]; prints the include directory. Cached.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cache=${1:-${KJ_SOURCE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/kinematic-joints/sources}}
out="$cache/godot3-gdnative-include"
if [ -f "$out/.kj-generated" ]; then echo "$out"; exit 0; fi
source_dir=$("$here/scripts/fetch-sources.sh" "$cache" godot3)
rm -rf "$out"
cp -r "$source_dir/modules/gdnative/include" "$out"
python3 - "$source_dir/modules/gdnative" "$out/gdnative_api_struct.gen.h" <<'PY'
import importlib.util, json, sys, types
module_dir, header = sys.argv[1], sys.argv[2]
# The generator imports platform_methods from Godot's build scripts for its command-line entry point
# only; writing the header does not use it.
sys.modules["platform_methods"] = types.SimpleNamespace(subprocess_main=None)
spec = importlib.util.spec_from_file_location("gdnative_builders", module_dir + "/gdnative_builders.py")
builders = importlib.util.module_from_spec(spec)
spec.loader.exec_module(builders)
with open(module_dir + "/gdnative_api.json") as f:
    api = json.load(f)
with open(header, "w") as f:
    f.write(builders._build_gdnative_api_struct_header(api))
PY
touch "$out/.kj-generated"
echo "$out"
