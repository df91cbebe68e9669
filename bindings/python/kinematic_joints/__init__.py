"""kinematic-joints: exact kinematic solver for closed chains, over its C ABI (ctypes, standard library only).

The shared library is found through KINEMATIC_JOINTS_LIBRARY, then beside this package, then the
system loader. Lengths in mm, angles in degrees, quaternions (x, y, z, w).
"""
from ._native import (JOINT_PRISMATIC, JOINT_REVOLUTE, JOINT_SPHERICAL, JOINT_UNIVERSAL, WORLD, KjError, lib)
from .mechanism import AssemblyReport, BodyPose, Mechanism, SolveReport, ValidationMessage, ValidationReport, solve_batch

__version__ = lib.kj_version_string().decode()

__all__ = ["Mechanism", "KjError", "SolveReport", "AssemblyReport", "ValidationReport", "ValidationMessage", "BodyPose", "WORLD",
           "JOINT_REVOLUTE", "JOINT_PRISMATIC", "JOINT_SPHERICAL", "JOINT_UNIVERSAL", "solve_batch", "__version__"]
