#!/usr/bin/env bash
# The Python package as a new user gets it: the wheel the build makes, pip-installed into a fresh
# virtual environment (no PYTHONPATH, no KINEMATIC_JOINTS_LIBRARY), runs the first example and reads
# like an API reference; a source install without a library says what to do; `cmake --install`
# installs a package that finds its library from its own place.
set -euo pipefail
build=$1 source=$2 expected=$3
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset KINEMATIC_JOINTS_LIBRARY PYTHONPATH
fail() { echo "FAIL: $*"; exit 1; }

cmake --build "$build" --target python_wheel >/dev/null
wheel=$(ls "$build"/python/dist/kinematic_joints-*.whl)
case "$wheel" in *-linux_*.whl) ;; *) fail "the wheel carries a native library but is not tagged for a platform: $wheel" ;; esac

# Offline: NumPy comes from the system's packages (--system-site-packages), nothing from an index.
$python -m venv --system-site-packages "$work/venv"
venv_python="$work/venv/bin/python"
"$venv_python" -m pip install --quiet --no-index "$wheel"
cd "$work"
out=$("$venv_python" "$source/examples/python/first.py")
[ "$out" = "$expected" ] || fail "the wheel's first example printed: $out"
"$venv_python" - "$source" <<'PY'
import importlib.metadata, inspect, os, pydoc, sys
import numpy
import kinematic_joints as kj

# The library is the one inside the installed package, found with no environment variable.
assert os.path.dirname(kj.lib._name).startswith(sys.prefix), kj.lib._name
meta = importlib.metadata.metadata("kinematic-joints")
assert meta["Version"] == kj.__version__, (meta["Version"], kj.__version__)
assert any(r.startswith("numpy") for r in importlib.metadata.requires("kinematic-joints")), "numpy is not a declared dependency"

# Every public method and property has a docstring, and help() shows them.
for name, member in inspect.getmembers(kj.Mechanism):
    if name.startswith("_"):
        continue
    doc = inspect.getdoc(member)
    assert doc and len(doc) > 10, f"Mechanism.{name} has no docstring"
text = pydoc.render_doc(kj.Mechanism, renderer=pydoc.plaintext)
assert "Moves every passive body" in text and "body_poses" in text

# Bulk calls return NumPy arrays of fixed shapes, whatever else is installed.
m = kj.Mechanism.from_file(os.path.join(sys.argv[1], "examples/mechanisms/fourbar.json"))
m.solve()
assert isinstance(m.body_poses(), numpy.ndarray) and m.body_poses().shape == (m.body_count, 7)
assert isinstance(m.joint_values(), numpy.ndarray) and m.joint_values().shape == (m.joint_count,)
assert isinstance(m.joint_coordinates(0), numpy.ndarray)
print("ok: wheel", kj.__version__)
PY

"$venv_python" -m kinematic_joints plot "$source/examples/mechanisms/slidercrank.json" --drive ground_crank=0:360:30 >"$work/plot.txt"
grep -q "wrote slidercrank.png: 13 solved poses (0 not converged), views xy" "$work/plot.txt" || fail "plot said: $(cat "$work/plot.txt")"

# A source install carries no library: importing it says where the library would come from.
$python -m venv --system-site-packages "$work/source-venv"
cp -r "$source/bindings/python" "$work/source"  # pip builds in the directory it is given: not in the tree
"$work/source-venv/bin/python" -m pip install --quiet --no-index --no-build-isolation "$work/source"
set +e
message=$(cd "$work" && "$work/source-venv/bin/python" -c "import kinematic_joints" 2>&1)
set -e
grep -q "the native library (libkinematic_joints) is neither inside the package nor installed" <<<"$message" ||
  fail "a source install without a library said: $message"

# cmake --install puts the package beside the library; it finds the library from its own place.
cmake --install "$build" --prefix "$work/prefix" >/dev/null
package=$(find "$work/prefix" -name _install_location.py -print -quit)
[ -n "$package" ] || fail "cmake --install installed no Python package"
out=$(PYTHONPATH=$(dirname "$(dirname "$package")") $python "$source/examples/python/first.py")
[ "$out" = "$expected" ] || fail "the cmake-installed package printed: $out"
echo "ok: $out (wheel in a fresh venv, cmake --install)"
