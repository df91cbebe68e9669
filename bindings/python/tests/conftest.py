import os
import sys

if os.environ.get("KJ_TEST_INSTALLED_PACKAGE"):
    # Run against the package pip installed (tests/python/test_wheels.sh): it and the library it
    # loads must be the environment's own, not this tree's.
    import kinematic_joints

    for path in (kinematic_joints.__file__, kinematic_joints.lib._name):
        assert os.path.realpath(path).startswith(os.path.realpath(sys.prefix)), f"{path} is not inside {sys.prefix}"
else:
    # Run against the package in this tree; the library comes from KINEMATIC_JOINTS_LIBRARY (set by ctest).
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
