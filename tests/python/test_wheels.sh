#!/usr/bin/env bash
# The wheels of scripts/pack-python.sh as users get them: every wheel's tag checked against the
# library inside it (and the check seen to refuse a wheel tagged older than its library, and one
# carrying the system build, which needs Debian's libraries); the Linux x86_64 wheel pip-installed
# into a fresh virtual environment, where the Python binding's whole test suite runs against the
# installed package and its library (NumPy and pytest from the system, nothing from an index).
# Usage: test_wheels.sh SOURCE WHEEL_DIR SYSTEM_BUILD
set -euo pipefail
source=$(realpath "$1") wheels=$(realpath "$2") system_build=$(realpath "$3")
python=/usr/bin/python3
check="$python $source/tests/python/check_wheel.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset KINEMATIC_JOINTS_LIBRARY PYTHONPATH
fail() { echo "FAIL: $*"; exit 1; }

mapfile -t all < <(ls "$wheels"/kinematic_joints-*.whl)
[ ${#all[@]} = 3 ] || fail "expected three wheels in $wheels, found ${#all[@]}"
$check "${all[@]}"
x86_64=$(ls "$wheels"/kinematic_joints-*-py3-none-manylinux_*_x86_64.whl)

# The check refuses what it should: a wheel that claims an older glibc than its library needs, and
# one that carries a library needing more than the C runtime.
stage="$work/stage"
mkdir -p "$stage" && (cd "$stage" && $python -m zipfile -e "$x86_64" .)
rebuild() { # platform tag, library to carry (with the good wheel's notices, so that only the tag or library is wrong)
  rm -rf "$work/bad"
  "$source/scripts/make-wheel.sh" --tag "$1" "$work/bad" "$2" libkinematic_joints.so.0 "$stage/kinematic_joints/THIRD_PARTY_NOTICES.md"
}
older=$(rebuild manylinux_2_17_x86_64 "$stage/kinematic_joints/libkinematic_joints.so.0")
if message=$($check "$older" 2>&1); then fail "a wheel tagged manylinux_2_17 passed: $message"; fi
grep -q "needs manylinux_2_" <<<"$message" || fail "the check said: $message"
system=$(rebuild manylinux_2_36_x86_64 "$system_build/libkinematic_joints.so")
if message=$($check "$system" 2>&1); then fail "a wheel with the system build passed: $message"; fi
grep -q "needs libraries outside the C runtime" <<<"$message" || fail "the check said: $message"

# The x86_64 wheel in a fresh environment; the tests run from outside the tree's package.
$python -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install --quiet --no-index "$x86_64"
cd "$work"
KJ_TEST_INSTALLED_PACKAGE=1 "$work/venv/bin/python" -m pytest -q -p no:cacheprovider "$source/bindings/python/tests"
echo "ok: three wheels' tags fit their libraries; $(basename "$x86_64") passes the Python tests in a fresh venv"
