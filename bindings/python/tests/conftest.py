import os
import sys

# Run against the package in this tree; the library comes from KINEMATIC_JOINTS_LIBRARY (set by ctest).
sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
